# libFuzzer targets, one per parser of untrusted input (clang only: ci/fuzz configures a
# build-fuzz folder with SW_FUZZ=ON, where everything is also built with ASan and UBSan).
# Each target accepts any bytes: a parsed value or the parser's own error, nothing else.
add_custom_target(sw_fuzz_targets)

function(sw_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;INCLUDES;DEFINITIONS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE sw_warnings ${ARG_LIBRARIES})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINITIONS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(sw_fuzz_targets fuzz_${name})
endfunction()

find_package(nlohmann_json CONFIG REQUIRED)
sw_fuzz_target(gltf SOURCES fuzz_gltf.cpp LIBRARIES sw_scene DEFINITIONS SW_FUZZ_EXTENSION=".gltf")
sw_fuzz_target(glb SOURCES fuzz_gltf.cpp LIBRARIES sw_scene DEFINITIONS SW_FUZZ_EXTENSION=".glb")
sw_fuzz_target(level SOURCES fuzz_level.cpp LIBRARIES sw_game_level)
sw_fuzz_target(spirv SOURCES fuzz_spirv.cpp LIBRARIES sw_tiers)
sw_fuzz_target(replay SOURCES fuzz_replay.cpp LIBRARIES sw_game_sim)
sw_fuzz_target(weapons SOURCES fuzz_weapons.cpp LIBRARIES sw_game_sim)
# The three parsers below live in libraries that need Vulkan; their files stand alone.
sw_fuzz_target(cube_lut SOURCES fuzz_cube_lut.cpp ${SW_SOURCE_ROOT}/renderer/passes/post/cube_lut.cpp
  INCLUDES ${SW_SOURCE_ROOT}/renderer)
sw_fuzz_target(effect SOURCES fuzz_effect.cpp ${SW_SOURCE_ROOT}/renderer/sims/particle_effect.cpp
  INCLUDES ${SW_SOURCE_ROOT}/renderer/sims ${SW_SOURCE_ROOT}/shaders LIBRARIES nlohmann_json::nlohmann_json glm::glm)
sw_fuzz_target(settings SOURCES fuzz_settings.cpp ${SW_SOURCE_ROOT}/game/settings/settings.cpp
  ${SW_SOURCE_ROOT}/game/settings/key_names.cpp
  INCLUDES ${SW_SOURCE_ROOT}/game/settings ${SW_SOURCE_ROOT}/renderer/passes/post ${SW_SOURCE_ROOT}/renderer/render
  LIBRARIES nlohmann_json::nlohmann_json)
