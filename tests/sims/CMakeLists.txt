add_executable(sw_sims_tests blood_cpu_test.cpp blood_gpu_test.cpp blood_gpu_guards_test.cpp blood_seam_test.cpp)
target_link_libraries(sw_sims_tests PRIVATE sw_sims GTest::gtest_main)
sw_discover_tests(sw_sims_tests sims)

# swbench's quick run, with validation on: every line must be a JSON object with the
# documented keys and sane values (exact mass for fixed point, nothing negative).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME sims.swbench_blood_quick_json
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_swbench_json.py $<TARGET_FILE:swbench>)
set_tests_properties(sims.swbench_blood_quick_json PROPERTIES ENVIRONMENT "${SW_TEST_ENV}" TIMEOUT 120)

# The GPU particle pool, its effect files and swbench particles (docs/sims.md, "Particles").
add_executable(sw_particle_tests particle_pool_test.cpp particle_effect_test.cpp particle_pass_test.cpp particle_sort_test.cpp)
target_compile_definitions(sw_particle_tests PRIVATE SW_TEST_SOURCE_ROOT="${SW_SOURCE_ROOT}")
target_link_libraries(sw_particle_tests PRIVATE sw_sims sw_renderer GTest::gtest_main)
sw_discover_tests(sw_particle_tests sims)
add_test(NAME sims.swbench_particles_quick_json
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/particle_check_swbench_json.py $<TARGET_FILE:swbench>)
set_tests_properties(sims.swbench_particles_quick_json PROPERTIES ENVIRONMENT "${SW_TEST_ENV}" TIMEOUT 120)
add_test(NAME sims.swbench_sort_quick_json
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sort_check_swbench_json.py $<TARGET_FILE:swbench>)
set_tests_properties(sims.swbench_sort_quick_json PROPERTIES ENVIRONMENT "${SW_TEST_ENV}" TIMEOUT 120)
