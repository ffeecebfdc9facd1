add_executable(sw_vk_tests backend_test.cpp pass_summary_test.cpp pool_children_test.cpp)
target_link_libraries(sw_vk_tests PRIVATE sw_vk GTest::gtest_main)
sw_discover_tests(sw_vk_tests vk)
