# Drivers measuring linecrew::dds: message latency between processes on loopback, planner CPU
# with a 50-UAV fleet (figures in benchmarks/README.md).
file(GLOB LINECREW_DDS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS LINECREW_DDS_BENCH_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE linecrew_dds)
  target_compile_definitions(${name} PRIVATE
    LINECREW_CLI_PATH="$<$<TARGET_EXISTS:linecrew_cli>:$<TARGET_FILE:linecrew_cli>>")
  if(TARGET linecrew_cli)
    add_dependencies(${name} linecrew_cli)
  endif()
  linecrew_set_warnings(${name})
endforeach()
