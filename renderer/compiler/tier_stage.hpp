#pragma once
// The compiler's stage and the analyzer's stage name the same thing; tiers/ must not
// depend on the compiler, so the code that uses both (renderer, tierc) translates here.
#include "shader_compiler.hpp"
#include "sw/tiers/tier.hpp"

namespace sw::shader {

tiers::Stage toTierStage(Stage stage);
Stage toCompilerStage(tiers::Stage stage);

} // namespace sw::shader
