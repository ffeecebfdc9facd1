add_executable(sw_compiler_tests compiler_test.cpp)
target_link_libraries(sw_compiler_tests PRIVATE sw_shader_compiler GTest::gtest_main)
string(REPLACE ";" "\\;" SW_COMPILER_TEST_ENV "${SW_TEST_ENV}")
gtest_discover_tests(sw_compiler_tests TEST_PREFIX "compiler." PROPERTIES ENVIRONMENT "${SW_COMPILER_TEST_ENV}")
