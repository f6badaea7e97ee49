# Tests of linecrew::dds. Unit tests (conversions, IDL ⇄ .msg agreement, transports, nodes over
# the in-memory transport, a loopback DDS round trip) carry the label dds_unit and run with the
# whole suite; the multi-process integration tests (real processes, real links, faults) carry
# the label dds and run only when LINECREW_DDS_TESTS=1 (`.ci/run` sets it: ctest -L dds).
file(GLOB dds_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(linecrew_tests_dds ${dds_unit_sources})
target_link_libraries(linecrew_tests_dds PRIVATE linecrew_dds GTest::gtest GTest::gtest_main)
target_include_directories(linecrew_tests_dds PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(linecrew_tests_dds PRIVATE LINECREW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
linecrew_set_warnings(linecrew_tests_dds)
linecrew_precompile(linecrew_tests_dds GTEST)
gtest_discover_tests(linecrew_tests_dds DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "dds_unit" TIMEOUT 120)

file(GLOB dds_integration_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp)
add_executable(linecrew_tests_dds_integration ${dds_integration_sources})
target_link_libraries(linecrew_tests_dds_integration PRIVATE linecrew_dds GTest::gtest GTest::gtest_main)
target_include_directories(linecrew_tests_dds_integration PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(linecrew_tests_dds_integration PRIVATE
  LINECREW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LINECREW_CLI_PATH="$<$<TARGET_EXISTS:linecrew_cli>:$<TARGET_FILE:linecrew_cli>>")
linecrew_set_warnings(linecrew_tests_dds_integration)
linecrew_precompile(linecrew_tests_dds_integration GTEST)
if(TARGET linecrew_cli)
  add_dependencies(linecrew_tests_dds_integration linecrew_cli)
endif()
# One at a time (they time real processes on a shared machine), each bounded.
gtest_discover_tests(linecrew_tests_dds_integration DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "dds" TIMEOUT 200 RUN_SERIAL TRUE)

# GCC 12 warns falsely inside std::regex under the sanitizers (maybe-uninitialized in
# std::function); the IDL/.msg parser test and two fault tests use std::regex.
if(LINECREW_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/unit/idl_msg_agreement_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/links_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/faults_test.cpp
    PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
