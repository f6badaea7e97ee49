# linecrew::dds — linecrew's messages over Eclipse Cyclone DDS (C API), ROS 2-compatible types
# and topics, the transports and the planner and agent nodes. Built only when Cyclone DDS is
# found; the core library knows nothing of it.
enable_language(C)

set(LINECREW_DDS_GENERATED_ROOT ${PROJECT_BINARY_DIR}/generated/dds)
add_subdirectory(${PROJECT_SOURCE_DIR}/idl ${LINECREW_DDS_GENERATED_ROOT}/linecrew/dds)
get_target_property(LINECREW_DDS_WIRE_SOURCES linecrew_msgs_idl INTERFACE_SOURCES)
# Generated code is Cyclone's, not ours: no project warnings on it.
set_source_files_properties(${LINECREW_DDS_WIRE_SOURCES} PROPERTIES GENERATED TRUE COMPILE_OPTIONS "-w")

file(GLOB LINECREW_DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(linecrew_dds ${LINECREW_DDS_SOURCES} ${LINECREW_DDS_WIRE_SOURCES})
add_library(linecrew::dds ALIAS linecrew_dds)
add_dependencies(linecrew_dds linecrew_msgs_idl_generate)
set_target_properties(linecrew_dds PROPERTIES EXPORT_NAME dds
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(linecrew_dds PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(linecrew_dds SYSTEM PUBLIC $<BUILD_INTERFACE:${LINECREW_DDS_GENERATED_ROOT}>)
target_link_libraries(linecrew_dds PUBLIC linecrew CycloneDDS::ddsc)
target_compile_features(linecrew_dds PUBLIC cxx_std_20)
linecrew_set_warnings(linecrew_dds)
linecrew_precompile(linecrew_dds)

install(TARGETS linecrew_dds EXPORT linecrewDdsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${LINECREW_DDS_GENERATED_ROOT}/linecrew/dds/linecrew_msgs.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/linecrew/dds)
install(FILES ${PROJECT_SOURCE_DIR}/idl/linecrew_msgs.idl DESTINATION ${CMAKE_INSTALL_DATADIR}/linecrew/idl)
install(EXPORT linecrewDdsTargets NAMESPACE linecrew:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/linecrew)
