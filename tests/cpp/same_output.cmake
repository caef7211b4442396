# cmake -DA=prog_a -DB=prog_b [-DENV_B=NAME=value] -P same_output.cmake: fails unless both
# programs succeed and print the same output (B run with the environment variable ENV_B set).
# Used by cross_build_bits and cross_cpu_libm_bits.
set(cmd_A ${A})
if(ENV_B)
  set(cmd_B ${CMAKE_COMMAND} -E env ${ENV_B} ${B})
else()
  set(cmd_B ${B})
endif()
foreach(prog A B)
  execute_process(COMMAND ${cmd_${prog}} OUTPUT_VARIABLE out_${prog} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${cmd_${prog}} failed (${rc})")
  endif()
  message(STATUS "${cmd_${prog}}:\n${out_${prog}}")
endforeach()
if(NOT out_A STREQUAL out_B)
  message(FATAL_ERROR "the two runs differ in their results")
endif()
