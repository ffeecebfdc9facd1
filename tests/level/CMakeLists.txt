# Tests of the glTF level (sw_game_level) and the shipped level, its demo, its validator
# run and its generator. No GPU: the level is loaded as CPU data and played through World.
find_package(nlohmann_json CONFIG REQUIRED) # the malformed-level tests write glTF documents
set(SW_LEVEL_TEST_FILES
  SW_WEAPONS_JSON="${SW_SOURCE_ROOT}/assets/data/weapons.json"
  SW_PRISON_SHIP_GLTF="${SW_SOURCE_ROOT}/assets/levels/prison_ship.gltf"
  SW_PRISON_SHIP_DEMO="${SW_SOURCE_ROOT}/assets/demos/prison_ship.replay")

add_executable(sw_game_level_tests
  shipped_level_test.cpp
  malformed_level_test.cpp
  level_demo_test.cpp)
target_link_libraries(sw_game_level_tests PRIVATE sw_game_level sw_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sw_game_level_tests PRIVATE ${SW_LEVEL_TEST_FILES})
# Sanitized: the level loader reads untrusted files (ci/test).
sw_discover_tests(sw_game_level_tests level PROPERTIES LABELS sanitized)
add_dependencies(sw_sanitized_tests sw_game_level_tests)

# A helper for writing demos (tools/level/make_demo.py): prints a replay's playthrough.
add_executable(sw_level_replay_trace replay_trace_main.cpp)
target_link_libraries(sw_level_replay_trace PRIVATE sw_game_level sw_warnings)
target_compile_definitions(sw_level_replay_trace PRIVATE ${SW_LEVEL_TEST_FILES})

add_test(NAME level.gltf_validator COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_gltf_validator.sh ${SW_SOURCE_ROOT})
set_tests_properties(level.gltf_validator PROPERTIES SKIP_RETURN_CODE 77)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME level.blood_atlas_gutter
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blood_atlas_gutter_test.py ${SW_SOURCE_ROOT})
  # The generators' normal maps (tools/common/gltf_writer.py) follow glTF's +Y-up convention.
  add_test(NAME level.normal_map_convention
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/normal_convention_test.py ${SW_SOURCE_ROOT})
  foreach(check IN ITEMS "generator_reproducible;level/make_level.py;assets/levels/prison_ship.gltf"
                         "demo_script_reproducible;level/make_demo.py;assets/demos/prison_ship.replay"
                         "prisoner_reproducible;characters/make_characters.py;assets/characters/prisoner.gltf"
                         "guard_reproducible;characters/make_characters.py;assets/characters/guard.gltf"
                         "courtyard_reproducible;scenes/make_courtyard.py;assets/scenes/courtyard.gltf"
                         "ramp_figures_reproducible;scenes/make_ramp_figures.py;assets/scenes/ramp_figures.gltf"
                         "blood_wall_reproducible;scenes/make_blood_wall.py;assets/scenes/blood_wall.gltf"
                         "blood_crate_reproducible;scenes/make_blood_crate.py;assets/scenes/blood_crate.gltf"
                         "sway_banners_reproducible;scenes/make_sway_banners.py;assets/scenes/sway_banners.gltf"
                         "warm_lut_reproducible;luts/make_luts.py;assets/luts/warm_contrast.cube"
                         "identity_lut_reproducible;luts/make_luts.py;assets/luts/identity.cube")
    list(GET check 0 name)
    list(GET check 1 script)
    list(GET check 2 committed)
    get_filename_component(committed_name ${committed} NAME)
    add_test(NAME level.${name}
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${SW_SOURCE_ROOT}/tools/${script}
                     -DCOMMITTED=${SW_SOURCE_ROOT}/${committed} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated_${committed_name}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_file.cmake)
  endforeach()
endif()

# Blender's round trip of the shipped level (tools/level/blender_roundtrip.py): the
# re-export loads into the same level (sw_level_summary) and validates with 0 errors.
add_executable(sw_level_summary level_summary_main.cpp)
target_link_libraries(sw_level_summary PRIVATE sw_game_level sw_warnings)
add_test(NAME level.blender_roundtrip
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_roundtrip.sh ${SW_SOURCE_ROOT}
                 $<TARGET_FILE:sw_level_summary> ${CMAKE_CURRENT_BINARY_DIR}/blender_roundtrip)
set_tests_properties(level.blender_roundtrip PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
