add_executable(sw_vk_tests backend_test.cpp)
target_link_libraries(sw_vk_tests PRIVATE sw_vk GTest::gtest_main)
string(REPLACE ";" "\\;" SW_VK_TEST_ENV "${SW_TEST_ENV}")
gtest_discover_tests(sw_vk_tests TEST_PREFIX "vk." PROPERTIES ENVIRONMENT "${SW_VK_TEST_ENV}")
