# A tiny external project: proves find_package(linecrew COMPONENTS dds) works from an install
# prefix (the dds stage of .ci/run builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(linecrew_dds_consumer LANGUAGES CXX)
find_package(linecrew 0.1 CONFIG REQUIRED COMPONENTS dds)
add_executable(linecrew_dds_consumer main.cpp)
target_link_libraries(linecrew_dds_consumer PRIVATE linecrew::dds)
