#pragma once
// The compiler's stage and the analyzer's stage name the same thing; tiers/ must not
// depend on the compiler, so tierc translates.
#include "shader_compiler.hpp"
#include "sw/tiers/tier.hpp"

namespace sw::tierc {

tiers::Stage toTierStage(shader::Stage stage);
shader::Stage toCompilerStage(tiers::Stage stage);

} // namespace sw::tierc
