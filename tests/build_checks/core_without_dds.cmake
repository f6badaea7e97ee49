# The core library and the CLI's other commands must build where Cyclone DDS is missing: no file
# outside include/linecrew/dds, src/dds and src/cli/dds_* may include a Cyclone DDS or
# linecrew::dds header. (linecrew_cli_without_dds checks the link: it is built without
# linecrew::dds.) Run by CTest: cmake -DSOURCE_DIR=<repository> -P core_without_dds.cmake
file(GLOB_RECURSE files ${SOURCE_DIR}/include/*.hpp ${SOURCE_DIR}/src/*.hpp ${SOURCE_DIR}/src/*.cpp)
set(offenders "")
foreach(file IN LISTS files)
  file(RELATIVE_PATH relative ${SOURCE_DIR} ${file})
  if(relative MATCHES "^(include/linecrew/dds/|src/dds/|src/cli/dds_)")
    continue()
  endif()
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](dds/|linecrew/dds/|linecrew_msgs)")
  if(lines)
    list(APPEND offenders "${relative}: ${lines}")
  endif()
endforeach()
if(offenders)
  list(JOIN offenders "\n" text)
  message(FATAL_ERROR "files outside the dds parts include DDS headers:\n${text}")
endif()
list(LENGTH files count)
message(STATUS "${count} files checked, none includes a DDS header")
