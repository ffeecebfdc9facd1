#pragma once
// The simulations' compute shaders, compiled from shaders/sims through the SPIR-V cache.
// They are not held to a shading tier: the tier changes how a result is drawn, never the physics.
#include "shader_compiler.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sw::sims {

// $SW_SOURCE_ROOT/shaders, else the source tree's, baked in at build time.
std::filesystem::path shaderRoot();

// `file` relative to shaders/sims, e.g. "blood_flux.comp", through the SPIR-V cache in
// `cacheDirectory` (the context's, so --cache-dir holds these too; empty: the default one).
std::vector<uint32_t> compileSimsShader(const std::filesystem::path& cacheDirectory, const std::string& file,
                                        const std::vector<shader::Define>& defines);

} // namespace sw::sims
