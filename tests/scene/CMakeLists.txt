# Tests of the glTF scene loader (sw_scene). The samples live in shared/ beside the
# repository clone, here and in CI.
add_executable(sw_scene_tests
  gltf_test_support.cpp
  sample_models_test.cpp
  malformed_corpus_test.cpp
  glb_loading_test.cpp
  vertex_generation_test.cpp
  scene_features_test.cpp
  skin_animation_test.cpp
  real_world_gltf_test.cpp
  encoded_gltf_test.cpp
  gltf_doc_test.cpp)
find_program(SW_GLTFPACK gltfpack REQUIRED) # Debian's gltfpack (ci/packages.txt)
find_package(meshoptimizer CONFIG REQUIRED) # the tests compress with its encoder
find_package(draco CONFIG REQUIRED)         # ... with Draco's, and with libwebp's (PkgConfig::SW_WEBP)
# glTF-Transform, pinned in tools/level/package.json (ci/setup installs it)
set(SW_GLTF_TRANSFORM ${PROJECT_SOURCE_DIR}/tools/level/node_modules/.bin/gltf-transform)
target_link_libraries(sw_scene_tests PRIVATE sw_scene sw_warnings GTest::gtest_main ${SW_STB_LIBRARY}
  meshoptimizer::meshoptimizer TinyGLTF::TinyGLTF draco::draco_static PkgConfig::SW_WEBP)
target_compile_definitions(sw_scene_tests PRIVATE
  SW_GLTF_SAMPLES_DIR="${SW_SHARED_ROOT}/assets/gltf-samples"
  SW_LEVEL_GLTF="${PROJECT_SOURCE_DIR}/assets/levels/prison_ship.gltf"
  SW_GLTFPACK="${SW_GLTFPACK}"
  SW_GLTF_TRANSFORM="${SW_GLTF_TRANSFORM}"
  SW_SCENE_TEST_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs"
  SW_SOURCE_ROOT_DIR="${PROJECT_SOURCE_DIR}"
  SW_GLTF_DOC="${PROJECT_SOURCE_DIR}/docs/gltf.md")

# Sanitized: the corpus and random mutations run again under ASan + UBSan (ci/test).
sw_discover_tests(sw_scene_tests scene
  NO_PRETTY_VALUES # the parameterised tests name their cases; the values would be noise
  PROPERTIES LABELS sanitized)
add_dependencies(sw_sanitized_tests sw_scene_tests gltf-check)
