# tierc: checks shaders against the capability tiers (docs/tiers.md).
find_package(CLI11 CONFIG REQUIRED)         # Debian: libcli11-dev
find_package(nlohmann_json CONFIG REQUIRED) # Debian: nlohmann-json3-dev

# Everything but main(), so the unit tests can reach the variants file parser.
add_library(sw_tierc_core STATIC
  shader_check.cpp
  json_report.cpp
  variants_file.cpp
  report_table.cpp)
target_include_directories(sw_tierc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sw_tierc_core PUBLIC sw_tiers sw_shader_compiler sw_tier_stage nlohmann_json::nlohmann_json sw_warnings)

add_executable(tierc main.cpp)
target_link_libraries(tierc PRIVATE sw_tierc_core CLI11::CLI11 sw_warnings)
