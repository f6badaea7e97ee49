# Benchmarks of linecrew::dds (latency on loopback, planner CPU with many agents).
file(GLOB LINECREW_DDS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS LINECREW_DDS_BENCH_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE linecrew_dds benchmark::benchmark)
  linecrew_set_warnings(${name})
endforeach()
