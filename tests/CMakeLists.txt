find_package(GTest REQUIRED)
find_package(tinyxml2 REQUIRED)  # the viz tests parse SVG with it; the library has its own BT XML reader
include(GoogleTest)

# Test files compile one by one even in a unity build (CMAKE_UNITY_BUILD, CI's sanitizer stage):
# files of one area each have their own local helpers, often with the same names.
set(CMAKE_UNITY_BUILD OFF)

# One test executable per area folder (tests/model, tests/bt, ...): each area builds and runs alone.
file(GLOB LINECREW_TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS LINECREW_TEST_AREAS)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} OR area STREQUAL "package" OR area STREQUAL "fuzz" OR area STREQUAL "support" OR area STREQUAL "data")
    continue()
  endif()
  if(area STREQUAL "dds")  # needs linecrew::dds: tests/dds/CMakeLists.txt
    continue()
  endif()
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT area_sources)
    continue()
  endif()
  set(target linecrew_tests_${area})
  add_executable(${target} ${area_sources})
  target_link_libraries(${target} PRIVATE linecrew GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    LINECREW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LINECREW_CLI_PATH="$<$<TARGET_EXISTS:linecrew_cli>:$<TARGET_FILE:linecrew_cli>>")
  linecrew_set_warnings(${target})
  # One precompiled header for every area: same flags, definitions and include directories.
  if(NOT linecrew_test_pch_owner)
    set(linecrew_test_pch_owner ${target})
    linecrew_precompile(${target} GTEST)
  else()
    linecrew_precompile(${target} REUSE_FROM ${linecrew_test_pch_owner})
  endif()
  if(TARGET linecrew_cli)
    add_dependencies(${target} linecrew_cli)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${area}")
endforeach()

# Example files against the JSON schemas, when python3-jsonschema is available.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema" RESULT_VARIABLE linecrew_no_jsonschema
                  OUTPUT_QUIET ERROR_QUIET)
  if(linecrew_no_jsonschema EQUAL 0)
    add_test(NAME io_schemas_validate_examples
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/io/validate_with_jsonschema.py ${PROJECT_SOURCE_DIR})
    set_tests_properties(io_schemas_validate_examples PROPERTIES LABELS io)
  endif()
endif()
if(TARGET linecrew_tests_viz)
  target_link_libraries(linecrew_tests_viz PRIVATE tinyxml2::tinyxml2)
endif()
if(TARGET linecrew_dds)
  add_subdirectory(dds)
endif()

# Builds without Cyclone DDS (label build): no core file includes a DDS header, and the tool
# as it is built without Cyclone DDS (app.cpp without LINECREW_DDS, linked without
# linecrew::dds) names the node commands as missing from the build.
add_test(NAME build_core_without_dds
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_checks/core_without_dds.cmake)
set_tests_properties(build_core_without_dds PROPERTIES LABELS build)
if(TARGET linecrew_dds AND LINECREW_BUILD_CLI)
  add_executable(linecrew_cli_without_dds ${PROJECT_SOURCE_DIR}/src/cli/main.cpp ${PROJECT_SOURCE_DIR}/src/cli/app.cpp)
  target_link_libraries(linecrew_cli_without_dds PRIVATE linecrew_cli_commands)
  linecrew_set_warnings(linecrew_cli_without_dds)
  set(linecrew_cli_no_dds $<TARGET_FILE:linecrew_cli_without_dds>)
elseif(LINECREW_BUILD_CLI)
  set(linecrew_cli_no_dds $<TARGET_FILE:linecrew_cli>)  # this build has no Cyclone DDS
endif()
if(LINECREW_BUILD_CLI)
  add_test(NAME build_cli_without_dds
           COMMAND ${CMAKE_COMMAND} -DCLI=${linecrew_cli_no_dds} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_checks/cli_without_dds.cmake)
  set_tests_properties(build_cli_without_dds PROPERTIES LABELS build)
endif()

# The replay page in headless Chromium (label "browser"; skipped, saying why, without node or
# Debian's chromium). Screenshots and generated pages go to build/browser/.
if(LINECREW_BUILD_CLI AND LINECREW_BUILD_EXAMPLES)
  add_test(NAME browser_viewer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_browser_tests.sh
                   $<TARGET_FILE:linecrew_cli> $<TARGET_FILE:powerline_mission> ${PROJECT_BINARY_DIR}/browser)
  set_tests_properties(browser_viewer PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
