#pragma once
// `swbench particles`: the particle pool's cost, its error against the analytic path,
// its frame-rate spread under drag, and its share of the device's copy bandwidth.
#include <cstdint>
#include <string>
#include <vector>

namespace sw::vk { class Context; }

namespace sw::bench {

struct ParticleSetting {
    uint32_t count = 10000;  // particles alive during the timed steps (one burst)
    uint32_t emitters = 1;   // > 1: the live-emitter scene instead of one burst
};

struct ParticleResult {
    uint32_t alive = 0;           // particles alive during the timed steps
    uint32_t steps = 0;           // timed steps at 60 Hz
    double msPerStep = 0.0;
    double analyticErrorMm = 0.0; // max over particles after 1.5 s; NaN for the emitter scene
    double dragRelSpread = 0.0;   // max over particles of the 30/60/144 Hz spread over the distance travelled
    double bandwidthFraction = 0.0;
    double copyGBs = 0.0;         // the device copy bandwidth this run measured
};

std::vector<ParticleSetting> particleSettings(bool quick);
ParticleResult runParticleSetting(vk::Context& context, const ParticleSetting& setting);
std::string particleJson(const ParticleSetting& setting, const ParticleResult& result);
std::string particleTableHeader();
std::string particleTableRow(const ParticleSetting& setting, const ParticleResult& result);

} // namespace sw::bench
