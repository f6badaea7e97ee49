# The C types of the wire types, generated at build time by Cyclone DDS's idlc (through the
# package's idlc_generate). Added by src/dds/CMakeLists.txt with this folder's binary directory
# set to <build>/generated/linecrew/dds, so the header is included as
# "linecrew/dds/linecrew_msgs.h" both in the build tree and once installed.
idlc_generate(TARGET linecrew_msgs_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/linecrew_msgs.idl
              DEFAULT_EXTENSIBILITY final)
