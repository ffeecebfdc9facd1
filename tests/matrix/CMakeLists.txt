# The tier matrix as CI runs it (ci/tier-matrix): goldens, zero validation messages, a
# clean tierc report.
add_test(NAME matrix.tier-matrix
         COMMAND bash ${SW_SOURCE_ROOT}/ci/tier-matrix --out ${CMAKE_BINARY_DIR}/tier-matrix)
set_tests_properties(matrix.tier-matrix PROPERTIES ENVIRONMENT "${SW_TEST_ENV};SW_BUILD=${CMAKE_BINARY_DIR}" TIMEOUT 600)

# The scene list's errors name the file and line.
add_test(NAME matrix.bad-scene-list
         COMMAND $<TARGET_FILE:tier-matrix> --out ${CMAKE_BINARY_DIR}/tier-matrix-bad
                 --scenes ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes.txt)
set_tests_properties(matrix.bad-scene-list PROPERTIES ENVIRONMENT "${SW_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "bad_scenes.txt:2: expected 'NAME PATH")
add_test(NAME matrix.bad-scene-option
         COMMAND $<TARGET_FILE:tier-matrix> --out ${CMAKE_BINARY_DIR}/tier-matrix-bad
                 --scenes ${CMAKE_CURRENT_SOURCE_DIR}/bad_option.txt)
set_tests_properties(matrix.bad-scene-option PROPERTIES ENVIRONMENT "${SW_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "bad_option.txt:2: unknown option 'shiny'")
