cmake_minimum_required(VERSION 3.25)
project(linecrew VERSION 0.1.0 DESCRIPTION "Mission planning and execution for UAV teams supporting power-line crews" LANGUAGES CXX)

option(LINECREW_BUILD_TESTS "Build the unit tests" ON)
option(LINECREW_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(LINECREW_BUILD_EXAMPLES "Build the examples" ON)
option(LINECREW_BUILD_CLI "Build the linecrew command-line tool" ON)
option(LINECREW_WERROR "Treat warnings as errors" OFF)
option(LINECREW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LINECREW_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(LINECREW_DDS "Build linecrew::dds (planner and agent nodes over Cyclone DDS) when Cyclone DDS is found" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(cmake/LinecrewWarnings.cmake)
include(cmake/LinecrewPrecompiledHeaders.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)

if(LINECREW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# The library: every .cpp under src/ except the command-line front end.
file(GLOB_RECURSE LINECREW_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER LINECREW_SOURCES EXCLUDE REGEX "/src/cli/")
list(FILTER LINECREW_SOURCES EXCLUDE REGEX "/src/dds/")  # the optional linecrew::dds target

# The default mission tree is compiled into the library so agents work without an install path.
set(LINECREW_MISSION_TREE ${PROJECT_SOURCE_DIR}/share/linecrew/trees/mission.xml)
set(LINECREW_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
if(EXISTS ${LINECREW_MISSION_TREE})
  file(READ ${LINECREW_MISSION_TREE} LINECREW_MISSION_TREE_XML)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LINECREW_MISSION_TREE})
else()
  set(LINECREW_MISSION_TREE_XML "")
endif()
configure_file(cmake/mission_tree.cpp.in ${LINECREW_GENERATED_DIR}/mission_tree.cpp @ONLY)
list(APPEND LINECREW_SOURCES ${LINECREW_GENERATED_DIR}/mission_tree.cpp)
# The replay page's script, styles and template (src/viz/viewer/), compiled in likewise.
include(cmake/LinecrewViewerAssets.cmake)

add_library(linecrew ${LINECREW_SOURCES})
add_library(linecrew::linecrew ALIAS linecrew)
target_include_directories(linecrew PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(linecrew PUBLIC cxx_std_20)
target_link_libraries(linecrew PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
linecrew_set_warnings(linecrew)
linecrew_precompile(linecrew)
set_target_properties(linecrew PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# ---------------------------------------------------------------------------
# linecrew::dds: the messages over Cyclone DDS and the node front ends (src/dds/CMakeLists.txt).
if(LINECREW_DDS)
  find_package(CycloneDDS QUIET)
  if(CycloneDDS_FOUND)
    add_subdirectory(src/dds)
  else()
    message(STATUS "linecrew: Cyclone DDS not found; linecrew::dds and the node commands are not built")
  endif()
endif()

# ---------------------------------------------------------------------------
# The subcommands are static libraries, so the fuzz target for option parsing
# (tests/fuzz/fuzz_cli.cpp) builds the same app as the tool:
# - linecrew_cli_commands: every subcommand that exists with or without Cyclone DDS;
# - linecrew_cli_core: the application (app.cpp, which registers the node commands only with
#   LINECREW_DDS) and the node commands (src/cli/dds_*.cpp) when linecrew::dds is built.
# Only app.cpp differs between the two configurations, so tests/CMakeLists.txt also builds the
# tool as it is without Cyclone DDS (linecrew_cli_without_dds) from the same objects.
if(LINECREW_BUILD_CLI OR LINECREW_FUZZ)
  find_package(CLI11 REQUIRED)
  file(GLOB LINECREW_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
  list(FILTER LINECREW_CLI_SOURCES EXCLUDE REGEX "/src/cli/(main|app)\\.cpp$")
  list(FILTER LINECREW_CLI_SOURCES EXCLUDE REGEX "/src/cli/dds_[^/]*$")
  add_library(linecrew_cli_commands STATIC ${LINECREW_CLI_SOURCES})
  target_include_directories(linecrew_cli_commands PUBLIC ${PROJECT_SOURCE_DIR}/src/cli)
  target_link_libraries(linecrew_cli_commands PUBLIC linecrew CLI11::CLI11)
  linecrew_set_warnings(linecrew_cli_commands)
  linecrew_precompile(linecrew_cli_commands CLI11)

  set(LINECREW_CLI_APP_SOURCES ${PROJECT_SOURCE_DIR}/src/cli/app.cpp)
  if(TARGET linecrew_dds)
    file(GLOB LINECREW_CLI_DDS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/dds_*.cpp)
    list(APPEND LINECREW_CLI_APP_SOURCES ${LINECREW_CLI_DDS_SOURCES})
  endif()
  add_library(linecrew_cli_core STATIC ${LINECREW_CLI_APP_SOURCES})
  target_link_libraries(linecrew_cli_core PUBLIC linecrew_cli_commands)
  if(TARGET linecrew_dds)
    target_link_libraries(linecrew_cli_core PUBLIC linecrew_dds)
    target_compile_definitions(linecrew_cli_core PRIVATE LINECREW_DDS)
  endif()
  linecrew_set_warnings(linecrew_cli_core)
  linecrew_precompile(linecrew_cli_core CLI11)
endif()
if(LINECREW_BUILD_CLI)
  add_executable(linecrew_cli ${PROJECT_SOURCE_DIR}/src/cli/main.cpp)
  set_target_properties(linecrew_cli PROPERTIES OUTPUT_NAME linecrew)
  target_link_libraries(linecrew_cli PRIVATE linecrew_cli_core)
  linecrew_set_warnings(linecrew_cli)
  install(TARGETS linecrew_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(LINECREW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LINECREW_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(LINECREW_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(LINECREW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---------------------------------------------------------------------------
# Installation and the CMake package.
include(CMakePackageConfigHelpers)
set(LINECREW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/linecrew)
install(TARGETS linecrew EXPORT linecrewTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/linecrew DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/linecrew/schemas)
if(EXISTS ${PROJECT_SOURCE_DIR}/share/linecrew/trees)
  install(DIRECTORY share/linecrew/trees DESTINATION ${CMAKE_INSTALL_DATADIR}/linecrew)
endif()
install(EXPORT linecrewTargets NAMESPACE linecrew:: DESTINATION ${LINECREW_CMAKE_DIR})
configure_package_config_file(cmake/linecrewConfig.cmake.in
  ${PROJECT_BINARY_DIR}/linecrewConfig.cmake INSTALL_DESTINATION ${LINECREW_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/linecrewConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/linecrewConfig.cmake ${PROJECT_BINARY_DIR}/linecrewConfigVersion.cmake
  DESTINATION ${LINECREW_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/linecrew)
