# sw_game_sim: the deterministic game core (fixed-step simulation, no rendering).
# Standard library, glm and nlohmann json only: no Vulkan, no GLFW, no renderer, so the
# simulation runs the same in tests, in headless replays and in the windowed game.
find_package(nlohmann_json CONFIG REQUIRED)

add_library(sw_game_sim STATIC
  rng.cpp             # Pcg32: the only source of randomness in the simulation
  state_hasher.cpp    # FNV-1a over a canonical byte stream (floats by bit pattern)
  fixed_step.cpp      # FixedStepClock: real frame time -> steps to run + render alpha
  input.cpp           # InputFrame buttons, their names, press edges
  replay_file.cpp     # the text replay format: header + run-length input lines
  replay_recorder.cpp # a replay written while it is played, flushed every second
  aabb.cpp            # Aabb and ray-vs-box (slab test)
  collision.cpp       # axis-separated swept-box movement against level solids
  level.cpp           # Level queries: line of sight, ray vs level, ground probes
  test_level.cpp      # the built-in test level and its scripted playthrough
  weapon_table.cpp    # assets/data/weapons.json -> WeaponTable, with field-named errors
  arsenal.cpp         # magazines, reserves, fire cooldown, reloads (shared by player and enemies)
  hitscan.cpp         # pellets: spread from the RNG, nearest hit among level and targets
  player.cpp          # player movement: run, jump (variable, coyote, buffer), crouch
  enemy_ai.cpp        # perception and tactic decisions as pure functions
  enemy.cpp           # enemy step: patrol, engage, cover, shoot, hit reactions
  world.cpp           # World::step: the order of one simulation step, pickups, respawn
  world_hash.cpp      # World::stateHash: what state is hashed, in which order
)
target_include_directories(sw_game_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sw_game_sim
  PUBLIC sw_warnings glm::glm
  PRIVATE nlohmann_json::nlohmann_json)
# Fused multiply-add would change float results between builds (and between machines
# with and without FMA); contraction off keeps a replay's state hash the same.
target_compile_options(sw_game_sim PRIVATE -ffp-contract=off)
