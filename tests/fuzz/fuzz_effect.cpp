// The particle effect files (assets/effects/*.json).
#include "fuzz_parser.hpp"
#include "particle_effect.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    return sw::fuzz::parsedOrRefused<sw::sims::EffectError>(
        data, size, [](std::string_view text) { (void)sw::sims::parseParticleEffect(std::string(text), "fuzz.json"); });
}
