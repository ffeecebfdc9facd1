# sw_game_level: glTF level files (docs/level-format.md) -> sw::game::Level, camera zones
# and particle emitters. Kept apart from sw_game_sim so the game core stays free of the
# glTF loader; tools and tests that only simulate do not need this library.
find_package(nlohmann_json CONFIG REQUIRED)

add_library(sw_game_level STATIC
  level_file.cpp      # loadLevel: load the glTF, walk the default scene, cameraZoneAt
  level_entities.cpp  # one node's collision or entity -> Level fields; whole-level checks
  node_extras.cpp     # typed, checked reads of a node's extras, errors naming file and node
)
target_include_directories(sw_game_level PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..) # "level/level_file.hpp"
target_link_libraries(sw_game_level
  PUBLIC sw_game_sim sw_scene sw_warnings
  PRIVATE nlohmann_json::nlohmann_json)
