# A minimal external project using an installed linecrew:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/linecrew/is/installed && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(linecrew_consumer_example LANGUAGES CXX)

find_package(linecrew CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE linecrew::linecrew)
