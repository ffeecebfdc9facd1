# CTests level.generator_reproducible and level.demo_script_reproducible: running a
# generator again gives the committed file byte for byte, so the asset matches its source
# and the generator has no hidden randomness.
#   cmake -DPYTHON=python3 -DSCRIPT=tools/level/make_level.py -DCOMMITTED=assets/... -DOUT=tmp -P this
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${OUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${SCRIPT} failed (${status})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${COMMITTED} RESULT_VARIABLE different)
if(NOT different EQUAL 0)
  message(FATAL_ERROR "${OUT} differs from ${COMMITTED}: run python3 ${SCRIPT} and commit the result")
endif()
message(STATUS "${SCRIPT} reproduces ${COMMITTED}")
