# Tests of the tier analyzer (sw_tiers) and tierc. Every test name starts with "tiers."
# so `ctest -R tiers` selects them.
add_executable(sw_tiers_tests
  glsl_fixture.cpp
  sanity_cases_test.cpp
  rule_edges_test.cpp
  slot_costs_test.cpp
  malformed_spirv_test.cpp
  tier_names_test.cpp
  report_format_test.cpp
  variants_file_test.cpp
  real_world_spirv_test.cpp)
find_program(SW_SPIRV_VAL spirv-val REQUIRED) # Debian: spirv-tools
target_link_libraries(sw_tiers_tests PRIVATE sw_tiers sw_tierc_core sw_shader_compiler GTest::gtest_main sw_warnings)
target_compile_definitions(sw_tiers_tests PRIVATE SW_TIERS_TEST_SHADERS="${SW_SOURCE_ROOT}/shaders/tests/tiers"
  SW_SPIRV_VAL="${SW_SPIRV_VAL}")
# Sanitized: the malformed and fuzzed SPIR-V cases (and the rest) run again under
# ASan + UBSan (ci/test).
sw_discover_tests(sw_tiers_tests tiers PROPERTIES LABELS sanitized)
add_dependencies(sw_sanitized_tests sw_tiers_tests tierc)

# tierc end to end: exit status, JSON keys, and every listed variant fits.
set(tierc_expect ${CMAKE_CURRENT_SOURCE_DIR}/tierc_expect.cmake)
set(tier_shaders ${SW_SOURCE_ROOT}/shaders/tests/tiers)
function(tierc_test name expected_exit)
  cmake_parse_arguments(ARG "" "MATCH" "ARGS;JSON_KEYS" ${ARGN})
  # Lists travel as space- and comma-separated strings: a ';' would split the command.
  string(JOIN " " arguments ${ARG_ARGS})
  string(REPLACE ";" "," keys "${ARG_JSON_KEYS}")
  add_test(NAME tiers.tierc.${name}
    COMMAND ${CMAKE_COMMAND} -DTIERC=$<TARGET_FILE:tierc> "-DARGS=${arguments}" -DEXPECTED_EXIT=${expected_exit}
            "-DMATCH=${ARG_MATCH}" "-DJSON_KEYS=${keys}" -P ${tierc_expect})
  set_tests_properties(tiers.tierc.${name} PROPERTIES ENVIRONMENT "${SW_TEST_ENV}" LABELS sanitized)
endfunction()

tierc_test(exit_fits 0 ARGS check --tier ps2.0 ${tier_shaders}/falloff.frag
  MATCH "approximately 9 instruction slots used \\(1 texture, 8 arithmetic\\)")
tierc_test(exit_exceeds 1 ARGS check --tier ps1.1 ${tier_shaders}/falloff.frag
  MATCH "falloff.frag:15 \\[ps1.1\\] normalize")
tierc_test(exit_exceeds_budget 1 ARGS check --tier ps1.1 ${tier_shaders}/mad_chain.frag -D EXTRA_MAD
  MATCH "\\[ps1.1\\] 9 arithmetic slots, at most 8")
tierc_test(exit_compile_error 2 ARGS check --tier ps2.0 ${tier_shaders}/broken.frag
  MATCH "broken.frag:[0-9]+:")
tierc_test(exit_missing_file 2 ARGS check --tier ps2.0 ${tier_shaders}/no_such_shader.frag
  MATCH "no_such_shader.frag: cannot open")
tierc_test(exit_bad_tier 2 ARGS check --tier ps4.0 ${tier_shaders}/falloff.frag MATCH "unknown tier 'ps4.0'")
tierc_test(exit_bad_stage_extension 2 ARGS check --tier ps2.0 ${tier_shaders}/README.txt
  MATCH "cannot tell the shader stage")
tierc_test(exit_bad_usage 2 ARGS check ${tier_shaders}/falloff.frag MATCH "--tier")
tierc_test(exit_no_command 2 ARGS "" MATCH "subcommand")
tierc_test(vertex_model 0 ARGS check --tier ps2.0 ${tier_shaders}/falloff.vert MATCH "\\[vs2.0\\]")
tierc_test(json_keys 0 ARGS check --tier ps2.0 --json ${tier_shaders}/falloff.frag
  JSON_KEYS "tier;stage;arithmetic_slots;texture_slots;total_slots;dependent_depth;flow_control;interpolants;constants;samplers;verdict;violations")
tierc_test(json_exceeds 1 ARGS check --tier ps1.1 --json ${tier_shaders}/falloff.frag
  MATCH "\"rule\": \"function normalize\"")
tierc_test(report_variants 0 ARGS report --root ${SW_SOURCE_ROOT} MATCH "all fit their tiers")
tierc_test(report_exceeds 1 ARGS report --root ${SW_SOURCE_ROOT} --variants ${tier_shaders}/over_budget_variants.txt
  MATCH "shaders/tests/tiers/mad_chain.frag:19 \\[ps1.1\\] 9 arithmetic slots, at most 8")
tierc_test(report_bad_variants_file 2 ARGS report --root ${SW_SOURCE_ROOT} --variants ${tier_shaders}/README.txt
  MATCH "README.txt:1: ")
