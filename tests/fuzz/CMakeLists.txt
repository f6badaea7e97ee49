# libFuzzer targets: one executable per tests/fuzz/fuzz_*.cpp, linked to linecrew.
# Configure with clang:  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DLINECREW_FUZZ=ON
# Run one for 60 s:      cmake --build build-fuzz --target run_fuzz_bt_xml
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LINECREW_FUZZ needs clang (CC=clang CXX=clang++)")
endif()

set(LINECREW_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
# The library is instrumented; everything linking it needs the sanitizer runtimes.
target_compile_options(linecrew PRIVATE ${LINECREW_FUZZ_FLAGS})
target_link_options(linecrew INTERFACE -fsanitize=address,undefined)

set(LINECREW_FUZZ_SECONDS 60 CACHE STRING "Duration of each run_fuzz_* target, in seconds")

# The CLI's subcommands (fuzz_cli parses options with the tool's own app).
foreach(cli_target IN ITEMS linecrew_cli_commands linecrew_cli_core)
  if(TARGET ${cli_target})
    target_compile_options(${cli_target} PRIVATE ${LINECREW_FUZZ_FLAGS})
  endif()
endforeach()

file(GLOB LINECREW_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS LINECREW_FUZZ_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" corpus_name ${name})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE linecrew)
  if(name STREQUAL "fuzz_cli")
    target_link_libraries(${name} PRIVATE linecrew_cli_core)
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  # New inputs go to the build tree; the seed corpus in the source tree is read only.
  set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${corpus_name})
  add_custom_target(run_${name}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${work_corpus}
    COMMAND ${name} -max_total_time=${LINECREW_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            ${work_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus_name}
    DEPENDS ${name}
    USES_TERMINAL
    COMMENT "Fuzzing ${name} for ${LINECREW_FUZZ_SECONDS} s")
endforeach()
