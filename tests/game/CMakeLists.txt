# Tests of the deterministic game core (sw_game_sim): no GPU, no window, no files
# beyond assets/data/weapons.json and what the tests write to a temporary directory.
find_package(nlohmann_json CONFIG REQUIRED) # the weapon-table tests edit the shipped JSON
add_executable(sw_game_sim_tests
  rng_and_clock_test.cpp
  movement_test.cpp
  collision_test.cpp
  weapons_test.cpp
  weapon_table_test.cpp
  pickups_test.cpp
  enemy_ai_test.cpp
  replay_file_test.cpp
  replay_recorder_test.cpp
  determinism_test.cpp)
target_link_libraries(sw_game_sim_tests PRIVATE sw_game_sim sw_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sw_game_sim_tests PRIVATE
  SW_WEAPONS_JSON="${SW_SOURCE_ROOT}/assets/data/weapons.json"
  SW_TEST_LEVEL_DEMO="${SW_SOURCE_ROOT}/assets/data/demos/test_level.replay")

# Sanitized: the replay and weapon-table parsers read untrusted files (ci/test).
sw_discover_tests(sw_game_sim_tests game PROPERTIES LABELS sanitized)
add_dependencies(sw_sanitized_tests sw_game_sim_tests)
