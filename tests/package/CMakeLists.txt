# A tiny external project: proves find_package(linecrew) works from an install prefix.
cmake_minimum_required(VERSION 3.25)
project(linecrew_consumer LANGUAGES CXX)
find_package(linecrew 0.1 CONFIG REQUIRED)
add_executable(linecrew_consumer main.cpp)
target_link_libraries(linecrew_consumer PRIVATE linecrew::linecrew)
