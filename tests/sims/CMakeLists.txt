add_executable(sw_sims_tests blood_cpu_test.cpp blood_gpu_test.cpp blood_gpu_guards_test.cpp)
target_link_libraries(sw_sims_tests PRIVATE sw_sims GTest::gtest_main)
sw_discover_tests(sw_sims_tests sims)

# swbench's quick run, with validation on: every line must be a JSON object with the
# documented keys and sane values (exact mass for fixed point, nothing negative).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME sims.swbench_blood_quick_json
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_swbench_json.py $<TARGET_FILE:swbench>)
set_tests_properties(sims.swbench_blood_quick_json PROPERTIES ENVIRONMENT "${SW_TEST_ENV}" TIMEOUT 120)
