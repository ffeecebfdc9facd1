find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs with a private XDG_RUNTIME_DIR (the Vulkan loader wants one), its own
# shader cache, and the validation layer on (SW_VALIDATION=1): any message fails the test.
set(SW_TEST_ENV "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;SW_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache;SW_SOURCE_ROOT=${SW_SOURCE_ROOT};SW_VALIDATION=1")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# gtest_discover_tests with the test environment. Its PROPERTIES cannot carry a list
# (CMake 3.25 keeps only the first entry, "\;" or not), so a script that ctest runs
# once the discovered names are known sets ENVIRONMENT on each. Extra arguments go to
# gtest_discover_tests.
function(sw_discover_tests target prefix)
  gtest_discover_tests(${target} TEST_PREFIX "${prefix}." DISCOVERY_TIMEOUT 60 ${ARGN})
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_environment.cmake)
  file(WRITE ${script}
    "foreach(test_name IN LISTS ${target}_TESTS)\n"
    "  set_tests_properties(\"\${test_name}\" PROPERTIES ENVIRONMENT [==[${SW_TEST_ENV}]==])\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# The ASan + UBSan build (ci/test) builds only what this target gathers: the parsers of untrusted input.
add_custom_target(sw_sanitized_tests)

# Every test folder, unless -DSW_TEST_AREAS="render;cli" asks for a subset while working.
if(NOT DEFINED SW_TEST_AREAS)
  set(SW_TEST_AREAS compiler tiers scene vk graph render cli matrix sims game level frontend play)
endif()
foreach(area IN LISTS SW_TEST_AREAS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Every program that links the glTF loader links Debian's tinygltf, not libdraco's copy
# (renderer/scene/CMakeLists.txt says why).
set(sw_loader_programs)
foreach(program sweetwater gltf-check image-compare swbench sw_scene_tests sw_render_tests sw_vk_tests
                sw_graph_tests sw_sims_tests sw_particle_tests sw_game_level_tests sw_level_summary
                sw_level_replay_trace sw_game_sim_tests sw_frontend_tests sw_play_tests)
  if(TARGET ${program})
    list(APPEND sw_loader_programs $<TARGET_FILE:${program}>)
  endif()
endforeach()
add_test(NAME build.one-tinygltf COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/scene/one_tinygltf.sh ${sw_loader_programs})
