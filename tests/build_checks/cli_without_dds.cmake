# The tool as it is built without Cyclone DDS: each node command must be named as missing from
# this build (exit 2, "built without Cyclone DDS"), and the other commands must still work.
# Run by CTest: cmake -DCLI=<linecrew_cli_without_dds> -P cli_without_dds.cmake
foreach(command IN ITEMS launch planner-node agent-node crew fleet)
  execute_process(COMMAND ${CLI} ${command} scenario.json
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 2)
    message(FATAL_ERROR "'${command}' without Cyclone DDS: exit ${code}, expected 2\n${err}")
  endif()
  if(NOT err MATCHES "\"${command}\" is not in this build: linecrew was built without Cyclone DDS")
    message(FATAL_ERROR "'${command}' without Cyclone DDS: the error does not say why:\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${CLI} --help RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "simulate" OR out MATCHES "planner-node")
  message(FATAL_ERROR "--help without Cyclone DDS (exit ${code}) should list simulate and no node command:\n${out}${err}")
endif()
