#include "particle_bench.hpp"

#include "json_line.hpp"
#include "particle_copy_bandwidth.hpp"

#include "particle_emitters.hpp"
#include "particle_motion.hpp"
#include "particle_pool.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace sw::bench {

using namespace sims;

namespace {

// The path the accuracy figures are taken on: the spec's 1.5 s, 60 Hz timing rate, and
// the rates whose spread the drag figure reports.
constexpr double kSeconds = 1.5;
constexpr double kTimedHz = 60.0;
constexpr double kSpreadHz[] = {30.0, 60.0, 144.0};
// The spread's physics does not depend on the pool size: it is measured on at most this many.
constexpr uint32_t kSpreadSample = 65536;
// Bytes the simulate pass moves per alive particle: the particle read and written, and
// its entries in this step's and the next step's alive list.
constexpr double kBytesPerParticle = 2.0 * sizeof(gpu::Particle) + 2.0 * sizeof(uint32_t);
// The live-emitter scene: warm-up until births and deaths balance, then the timed steps.
constexpr uint32_t kSceneWarmupSteps = 120;
constexpr uint32_t kSceneTimedSteps = 120;
constexpr double kScenePerSecond = 100.0;
constexpr float kSceneLifetimeMax = 2.0f;

gpu::ParticleEmitter sprayEmitter(std::array<float, 3> origin, uint32_t seed) {
    gpu::ParticleEmitter e = basicEmitter(origin, 8.0f, 1000.0f, seed);
    e.speedMin = 4.0f;
    e.coneCos = 0.5f; // 60 degree half angle: every particle on its own path
    e.dirX = 0.3f;
    e.accelY = -9.81f;
    e.drag = 0.5f;
    return e;
}

EmitterSchedule burst(const gpu::ParticleEmitter& emitter, uint32_t count) {
    return [emitter, count](uint32_t step) {
        gpu::ParticleEmitter e = emitter;
        e.requested = step == 0 ? count : 0;
        return std::vector<gpu::ParticleEmitter>{e};
    };
}

EmitterSchedule none(const gpu::ParticleEmitter& emitter) { return burst(emitter, 0); }

Vec3d positionOf(const gpu::Particle& p) { return {double{p.px}, double{p.py}, double{p.pz}}; }
Vec3d velocityOf(const gpu::Particle& p) { return {double{p.vx}, double{p.vy}, double{p.vz}}; }
double distance(const Vec3d& a, const Vec3d& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

std::unordered_map<uint32_t, gpu::Particle> byEmitId(const std::vector<gpu::Particle>& particles) {
    std::unordered_map<uint32_t, gpu::Particle> map;
    for (const auto& p : particles) map.emplace(p.emitId, p);
    return map;
}

double bandwidthFraction(double alive, double msPerStep, double copyBytesPerSecond) {
    return alive * kBytesPerParticle / (msPerStep * 1e-3) / copyBytesPerSecond;
}

// Max over particles of the largest distance between the rates' end points, over the distance travelled.
double dragSpread(vk::Context& context, uint32_t count) {
    const gpu::ParticleEmitter emitter = sprayEmitter({0, 1, 0}, 21);
    std::vector<std::unordered_map<uint32_t, gpu::Particle>> ends;
    for (double hz : kSpreadHz) {
        GpuParticles pool(context, count);
        pool.advance(static_cast<uint32_t>(std::lround(kSeconds * hz)), static_cast<float>(1.0 / hz), burst(emitter, count));
        ends.push_back(byEmitId(pool.aliveParticles()));
    }
    const Vec3d origin{double{emitter.originX}, double{emitter.originY}, double{emitter.originZ}};
    double spread = 0.0;
    for (const auto& [id, reference] : ends[1]) {
        const double travelled = distance(origin, positionOf(reference));
        for (const auto& end : ends) {
            const auto it = end.find(id);
            if (it == end.end()) return std::numeric_limits<double>::quiet_NaN(); // a particle lost: no figure
            spread = std::max(spread, distance(positionOf(it->second), positionOf(reference)) / travelled);
        }
    }
    return spread;
}

ParticleResult runBurst(vk::Context& context, const ParticleSetting& setting, double copyRate) {
    ParticleResult result;
    const gpu::ParticleEmitter emitter = sprayEmitter({0, 1, 0}, 17);
    GpuParticles pool(context, setting.count);
    const auto dt = static_cast<float>(1.0 / kTimedHz);
    pool.advance(1, dt, burst(emitter, setting.count));
    const auto starts = pool.aliveParticles();
    result.alive = static_cast<uint32_t>(starts.size());
    result.steps = static_cast<uint32_t>(std::lround(kSeconds * kTimedHz));
    const ParticleRun run = pool.advance(result.steps, dt, none(emitter));
    result.msPerStep = run.gpuMilliseconds / result.steps;

    const auto ends = byEmitId(pool.aliveParticles());
    const Vec3d gravity{double{emitter.accelX}, double{emitter.accelY}, double{emitter.accelZ}};
    double worst = ends.size() == starts.size() ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    for (const auto& start : starts) {
        const MotionState expected = analyticMotion({positionOf(start), velocityOf(start)}, gravity, emitter.drag,
                                                    kSeconds);
        const auto it = ends.find(start.emitId);
        if (it != ends.end()) worst = std::max(worst, distance(expected.position, positionOf(it->second)));
    }
    result.analyticErrorMm = worst * 1e3;
    result.dragRelSpread = dragSpread(context, std::min(setting.count, kSpreadSample));
    result.bandwidthFraction = bandwidthFraction(result.alive, result.msPerStep, copyRate);
    return result;
}

// `setting.emitters` emitters on a grid, each a steady spray bouncing on a floor.
ParticleResult runEmitterScene(vk::Context& context, const ParticleSetting& setting, double copyRate) {
    ParticleResult result;
    GpuParticles pool(context, setting.count);
    gpu::ParticleBox floor{};
    floor.minX = floor.minZ = -100.0f;
    floor.minY = -1.0f;
    floor.maxX = floor.maxZ = 100.0f;
    floor.surface = -1;
    pool.setBoxes({floor});
    std::vector<gpu::ParticleEmitter> emitters;
    std::vector<EmissionClock> clocks;
    const auto side = static_cast<uint32_t>(std::ceil(std::sqrt(setting.emitters)));
    for (uint32_t i = 0; i < setting.emitters; ++i) {
        gpu::ParticleEmitter e = sprayEmitter({2.0f * static_cast<float>(i % side), 1.0f, 2.0f * static_cast<float>(i / side)}, i);
        e.lifetimeMin = 0.5f * kSceneLifetimeMax;
        e.lifetimeMax = kSceneLifetimeMax;
        e.flags = SW_PARTICLE_COLLIDE;
        e.restitution = 0.4f;
        emitters.push_back(e);
        clocks.emplace_back(kScenePerSecond);
    }
    const double dt = 1.0 / kTimedHz;
    const EmitterSchedule schedule = [&](uint32_t) {
        std::vector<gpu::ParticleEmitter> table = emitters;
        for (size_t i = 0; i < table.size(); ++i) table[i].requested = clocks[i].take(dt);
        return table;
    };
    pool.advance(kSceneWarmupSteps, static_cast<float>(dt), schedule);
    const uint32_t aliveBefore = pool.counters().alive[pool.currentList()];
    const ParticleRun run = pool.advance(kSceneTimedSteps, static_cast<float>(dt), schedule);
    const uint32_t aliveAfter = pool.counters().alive[pool.currentList()];
    result.alive = (aliveBefore + aliveAfter) / 2;
    result.steps = kSceneTimedSteps;
    result.msPerStep = run.gpuMilliseconds / kSceneTimedSteps;
    result.analyticErrorMm = std::numeric_limits<double>::quiet_NaN(); // bounces: no analytic path
    result.dragRelSpread = std::numeric_limits<double>::quiet_NaN();
    result.bandwidthFraction = bandwidthFraction(result.alive, result.msPerStep, copyRate);
    return result;
}

} // namespace

std::vector<ParticleSetting> particleSettings(bool quick) {
    if (quick) return {{10000, 1}, {65536, 150}};
    return {{10000, 1}, {100000, 1}, {300000, 1}, {1000000, 1}, {65536, 150}};
}

ParticleResult runParticleSetting(vk::Context& context, const ParticleSetting& setting) {
    // The yardstick copies as many bytes as the simulate pass moves (at least 16 MiB, so
    // the timestamps resolve it), measured in the same run.
    const auto bytes = std::max<uint64_t>(uint64_t{16} << 20, static_cast<uint64_t>(setting.count * kBytesPerParticle / 2));
    const double copyRate = copyBytesPerSecond(context, bytes);
    ParticleResult result = setting.emitters > 1 ? runEmitterScene(context, setting, copyRate)
                                                 : runBurst(context, setting, copyRate);
    result.copyGBs = copyRate * 1e-9;
    return result;
}

std::string particleJson(const ParticleSetting& setting, const ParticleResult& result) {
    JsonLine line;
    line.add("count", static_cast<long long>(result.alive))
        .add("emitters", static_cast<long long>(setting.emitters))
        .add("steps", static_cast<long long>(result.steps))
        .add("ms_per_step", result.msPerStep)
        .add("analytic_error_mm", result.analyticErrorMm)
        .add("drag_rel_spread", result.dragRelSpread)
        .add("bandwidth_fraction", result.bandwidthFraction)
        .add("copy_gb_per_s", result.copyGBs);
    return line.str();
}

std::string particleTableHeader() {
    return "count     emitters  ms/step    analytic err (mm)  drag spread  bandwidth  copy GB/s";
}

std::string particleTableRow(const ParticleSetting& setting, const ParticleResult& result) {
    char text[200];
    std::snprintf(text, sizeof text, "%-9u %-9u %-10.4f %-18.3g %-12.3g %-10.3f %.2f", result.alive, setting.emitters,
                  result.msPerStep, result.analyticErrorMm, result.dragRelSpread, result.bandwidthFraction,
                  result.copyGBs);
    return text;
}

} // namespace sw::bench
