# ctest: without gnuplot in PATH the example must fail with a message naming gnuplot and
# leave no file behind. Arguments: -DPROGRAM=... -DEXAMPLE=... -DOUT=...
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent ${PROGRAM} ${EXAMPLE} ${OUT}
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(status EQUAL 0)
  message(FATAL_ERROR "succeeded without gnuplot:\n${out}")
endif()
if(NOT err MATCHES "gnuplot")
  message(FATAL_ERROR "the error does not name gnuplot: ${err}")
endif()
file(GLOB_RECURSE left LIST_DIRECTORIES true ${OUT}/*)
if(left)
  message(FATAL_ERROR "files left behind: ${left}")
endif()
message(STATUS "failed as expected: ${err}")
