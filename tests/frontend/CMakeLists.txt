# The game's front end without a GPU: settings, bindings and the gamepad mapping, the
# HUD and the pause menu, the overlay's font and quad lists.
add_executable(sw_frontend_tests settings_test.cpp pause_menu_test.cpp input_mapping_test.cpp hud_test.cpp
  animation_test.cpp audio_test.cpp ../../game/play/character_presenter.cpp)
target_link_libraries(sw_frontend_tests PRIVATE sw_game_frontend glfw sw_warnings GTest::gtest_main)
target_compile_definitions(sw_frontend_tests PRIVATE SW_WEAPONS_JSON="${SW_SOURCE_ROOT}/assets/data/weapons.json"
  SW_SOURCE_DIR="${SW_SOURCE_ROOT}")
# Sanitized: the settings parser reads a file the player may have edited by hand.
sw_discover_tests(sw_frontend_tests frontend PROPERTIES LABELS sanitized)
add_dependencies(sw_sanitized_tests sw_frontend_tests)
