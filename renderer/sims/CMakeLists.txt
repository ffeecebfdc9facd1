# The simulations: the blood field on the GPU and its CPU models (reference and mirrors).
add_library(sw_sims STATIC
  blood_params.cpp blood_scheme.cpp seam_table.cpp field_stats.cpp sims_shaders.cpp blood_gpu.cpp
  particle_pool.cpp particle_emitters.cpp particle_effect.cpp particle_effect_file.cpp)
# "sims/sims_shared.h" is shared with the shaders, so the include root is shaders/.
target_include_directories(sw_sims PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${SW_SOURCE_ROOT}/shaders)
target_compile_definitions(sw_sims PRIVATE SW_DEFAULT_SOURCE_ROOT="${SW_SOURCE_ROOT}")
# The CPU mirrors of the shaders must round as the shaders do: no fused multiply-add.
target_compile_options(sw_sims PRIVATE -ffp-contract=off)
find_package(nlohmann_json CONFIG REQUIRED)
target_link_libraries(sw_sims PUBLIC sw_vk sw_shader_compiler sw_warnings PRIVATE nlohmann_json::nlohmann_json)
