# Precompiled third-party headers for the targets with many translation units.
#
# nlohmann/json, Eigen, GoogleTest and CLI11 come to about 200 000 preprocessed lines that every
# file parsed again: 6 to 7 s of a test file's 10 to 17 s at -O3 on the 2-core CI machine. A
# precompiled header saves the parsing, not the template instantiation: the GCC Release build
# takes 17 % less CPU with it. Only third-party and standard headers are precompiled, never
# linecrew's own, so a file that forgets one of its own includes still fails to compile; the
# consumer package tests compile the installed headers without them. Turn this off to check a
# file's includes, or for a compiler cache that does not take precompiled headers.
option(LINECREW_PRECOMPILED_HEADERS "Precompile the third-party headers of the larger targets" ON)

# What every linecrew file sees anyway: model/geometry.hpp includes Eigen, and the I/O, mission
# and viewer headers nlohmann/json.
set(LINECREW_PCH_CORE <string> <vector> <map> <optional> <memory> <algorithm> <functional>
    <Eigen/Core> <nlohmann/json.hpp>)

# linecrew_precompile(TARGET [GTEST] [CLI11] [REUSE_FROM OTHER])
#   GTEST / CLI11 add <gtest/gtest.h> / <CLI/CLI.hpp>. REUSE_FROM shares OTHER's precompiled
#   header: the test executables of tests/CMakeLists.txt (one per area folder) all have the same
#   flags, so one is compiled for all of them instead of one each.
function(linecrew_precompile target)
  if(NOT LINECREW_PRECOMPILED_HEADERS)
    return()
  endif()
  cmake_parse_arguments(arg "GTEST;CLI11" "REUSE_FROM" "" ${ARGN})
  if(arg_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${arg_REUSE_FROM})
    return()
  endif()
  set(headers ${LINECREW_PCH_CORE})
  if(arg_GTEST)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  if(arg_CLI11)
    list(APPEND headers <CLI/CLI.hpp>)
  endif()
  # C++ only: linecrew::dds also compiles Cyclone's generated C. The closing bracket of each
  # name is $<ANGLE-R>, or it would end the generator expression.
  list(TRANSFORM headers REPLACE ">$" "$<ANGLE-R>")
  list(TRANSFORM headers PREPEND "$<$<COMPILE_LANGUAGE:CXX>:")
  list(TRANSFORM headers APPEND ">")
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
