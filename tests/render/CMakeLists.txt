add_executable(sw_render_tests golden_render_test.cpp variant_key_test.cpp lighting_tables_test.cpp
  overlay_pass_test.cpp shadow_cache_test.cpp light_sets_test.cpp blood_film_test.cpp blood_seams_test.cpp)
target_link_libraries(sw_render_tests PRIVATE sw_renderer GTest::gtest_main)
target_compile_definitions(sw_render_tests PRIVATE
  SW_SOURCE_DIR="${SW_SOURCE_ROOT}"
  SW_SHARED_DIR="${SW_SHARED_ROOT}"
  SW_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
sw_discover_tests(sw_render_tests render)
