# Tests of the glTF scene loader (sw_scene). The samples live in shared/ beside the
# repository clone, here and in CI.
add_executable(sw_scene_tests
  gltf_test_support.cpp
  sample_models_test.cpp
  malformed_corpus_test.cpp
  glb_loading_test.cpp
  vertex_generation_test.cpp
  scene_features_test.cpp)
target_link_libraries(sw_scene_tests PRIVATE sw_scene sw_warnings GTest::gtest_main ${SW_STB_LIBRARY})
target_compile_definitions(sw_scene_tests PRIVATE
  SW_GLTF_SAMPLES_DIR="${CMAKE_SOURCE_DIR}/../shared/assets/gltf-samples")

gtest_discover_tests(sw_scene_tests
  TEST_PREFIX "scene."
  NO_PRETTY_VALUES) # the parameterised tests name their cases; the values would be noise

# SW_TEST_ENV is a list, and gtest_discover_tests' PROPERTIES cannot carry one: with
# or without "\;" escaping, CMake 3.25 keeps only its first entry. So the environment
# is set by a script ctest runs after the discovered tests are known.
set(SW_SCENE_TEST_ENV_SCRIPT ${CMAKE_CURRENT_BINARY_DIR}/sw_scene_tests_environment.cmake)
file(WRITE ${SW_SCENE_TEST_ENV_SCRIPT}
  "foreach(test_name IN LISTS sw_scene_tests_TESTS)\n"
  "  set_tests_properties(\"\${test_name}\" PROPERTIES ENVIRONMENT [==[${SW_TEST_ENV}]==])\n"
  "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${SW_SCENE_TEST_ENV_SCRIPT})
