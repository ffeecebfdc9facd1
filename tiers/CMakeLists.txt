# sw_tiers: the SPIR-V shader capability-tier analyzer. Reads SPIR-V words only; it
# knows nothing of Vulkan or glslang (the developers' guide).
find_path(SW_SPIRV_HEADERS_DIR spirv/unified1/spirv.hpp REQUIRED) # Debian: spirv-headers

# Opcode and GLSL.std.450 names for messages ("OpBitFieldInsert has no slot cost"),
# generated from the same headers the analyzer is compiled against.
set(SW_TIERS_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${SW_TIERS_GENERATED_DIR}/spirv_names.inc
  COMMAND ${CMAKE_COMMAND}
          -DSPIRV_HPP=${SW_SPIRV_HEADERS_DIR}/spirv/unified1/spirv.hpp
          -DGLSL_STD_450_H=${SW_SPIRV_HEADERS_DIR}/spirv/unified1/GLSL.std.450.h
          -DOUTPUT=${SW_TIERS_GENERATED_DIR}/spirv_names.inc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateSpirvNames.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateSpirvNames.cmake
          ${SW_SPIRV_HEADERS_DIR}/spirv/unified1/spirv.hpp
          ${SW_SPIRV_HEADERS_DIR}/spirv/unified1/GLSL.std.450.h
  COMMENT "Generating SPIR-V opcode names for sw_tiers")

# Each core instruction's operand layout (which operands are ids, which literals or enums),
# from the grammar of the same SPIRV-Headers.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(SW_SPIRV_GRAMMAR ${SW_SPIRV_HEADERS_DIR}/spirv/unified1/spirv.core.grammar.json)
add_custom_command(
  OUTPUT ${SW_TIERS_GENERATED_DIR}/spirv_operands.inc
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_spirv_operands.py
          ${SW_SPIRV_GRAMMAR} ${SW_TIERS_GENERATED_DIR}/spirv_operands.inc
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_spirv_operands.py ${SW_SPIRV_GRAMMAR}
  COMMENT "Generating SPIR-V operand layouts for sw_tiers")

add_library(sw_tiers STATIC
  src/tier.cpp
  src/limits.cpp
  src/slot_costs.cpp
  src/spirv_names.cpp
  src/spirv_module.cpp
  src/spirv_operands.cpp
  src/spirv_grammar.cpp
  src/value_flow.cpp
  src/control_flow.cpp
  src/resource_usage.cpp
  src/temporaries.cpp
  src/analyzer.cpp
  src/report_format.cpp
  ${SW_TIERS_GENERATED_DIR}/spirv_names.inc
  ${SW_TIERS_GENERATED_DIR}/spirv_operands.inc)
target_include_directories(sw_tiers
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${SW_SPIRV_HEADERS_DIR} ${SW_TIERS_GENERATED_DIR})
target_link_libraries(sw_tiers PUBLIC sw_warnings)
