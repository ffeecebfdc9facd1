add_executable(sw_graph_tests graph_plan_test.cpp graph_record_test.cpp)
target_link_libraries(sw_graph_tests PRIVATE sw_graph GTest::gtest_main)
sw_discover_tests(sw_graph_tests graph)
