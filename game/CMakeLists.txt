find_package(CLI11 CONFIG REQUIRED)
add_subdirectory(sim) # sw_game_sim: the deterministic game core (no Vulkan)
add_subdirectory(level) # sw_game_level: glTF level files -> Level, camera zones, emitters
add_executable(sweetwater main.cpp cli/view_command.cpp cli/tier_selection.cpp cli/play_command.cpp
  play/playable_level.cpp play/level_scene.cpp play/headless_play.cpp play/windowed_play.cpp)
target_include_directories(sweetwater PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json CONFIG REQUIRED)
target_link_libraries(sweetwater PRIVATE sw_renderer sw_game_level sw_game_sim CLI11::CLI11 nlohmann_json::nlohmann_json glfw sw_warnings)
