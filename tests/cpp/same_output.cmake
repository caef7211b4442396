# cmake -DA=prog_a -DB=prog_b -P same_output.cmake: fails unless both programs succeed and print
# the same output (cross_build_bits).
foreach(prog A B)
  execute_process(COMMAND ${${prog}} OUTPUT_VARIABLE out_${prog} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${prog}} failed (${rc})")
  endif()
  message(STATUS "${${prog}}:\n${out_${prog}}")
endforeach()
if(NOT out_A STREQUAL out_B)
  message(FATAL_ERROR "the builds differ in their results")
endif()
