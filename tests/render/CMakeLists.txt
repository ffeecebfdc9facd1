add_executable(sw_render_tests golden_render_test.cpp image_compare.cpp)
target_link_libraries(sw_render_tests PRIVATE sw_renderer GTest::gtest_main)
target_compile_definitions(sw_render_tests PRIVATE
  SW_SOURCE_DIR="${SW_SOURCE_ROOT}"
  SW_SHARED_DIR="${SW_SHARED_ROOT}"
  SW_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
string(REPLACE ";" "\\;" SW_RENDER_TEST_ENV "${SW_TEST_ENV}")
gtest_discover_tests(sw_render_tests TEST_PREFIX "render." PROPERTIES ENVIRONMENT "${SW_RENDER_TEST_ENV}" DISCOVERY_TIMEOUT 60)
