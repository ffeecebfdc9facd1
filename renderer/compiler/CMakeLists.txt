add_library(sw_shader_compiler STATIC shader_compiler.cpp spirv_cache.cpp)
target_include_directories(sw_shader_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sw_shader_compiler
  PUBLIC sw_warnings
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt)
# Debian's glslang is built without RTTI, so UBSan's vptr check (which needs glslang's
# typeinfo) cannot link; the other ASan/UBSan checks stay on.
if(SW_SANITIZE)
  target_compile_options(sw_shader_compiler PRIVATE -fno-sanitize=vptr)
endif()

# Translation between the compiler's and the analyzer's stage, for the code that uses both.
add_library(sw_tier_stage STATIC tier_stage.cpp)
target_link_libraries(sw_tier_stage PUBLIC sw_shader_compiler sw_tiers)
