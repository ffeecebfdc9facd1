// The particle pool on the device: exact motion, frame-rate-free drag, emission capped
// by the dead list, consistent counters, collisions and determinism.
#include "particle_gpu_fixture.hpp"

#include "commands.hpp"
#include "particle_motion.hpp"
#include "blood_gpu.hpp"
#include "fixed_point.hpp"

#include <cmath>
#include <cstring>
#include <set>

namespace sw::sims::testing {
namespace {

constexpr double kGravity = -9.81;

// Thrown at (6, 8, 0) m/s: no cone, so every particle starts with the same velocity.
gpu::ParticleEmitter thrownEmitter(float drag) {
    gpu::ParticleEmitter e = basicEmitter({0.0f, 1.0f, 0.0f}, 10.0f, 100.0f, 7);
    e.dirX = 0.6f;
    e.dirY = 0.8f;
    e.accelY = static_cast<float>(kGravity);
    e.drag = drag;
    return e;
}

// The float start the shader computes: normalize(dir) * speed, then the exact solution in double.
MotionState thrownStart(const gpu::ParticleEmitter& e) {
    const float length = std::sqrt(e.dirX * e.dirX + e.dirY * e.dirY + e.dirZ * e.dirZ);
    MotionState start;
    start.position = {double{e.originX}, double{e.originY}, double{e.originZ}};
    start.velocity = {double{e.dirX / length * e.speedMax}, double{e.dirY / length * e.speedMax},
                      double{e.dirZ / length * e.speedMax}};
    return start;
}

Vec3d positionOf(const gpu::Particle& p) { return {double{p.px}, double{p.py}, double{p.pz}}; }

double distance(const Vec3d& a, const Vec3d& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Positions after `seconds` at `hz`, for a burst of `count` thrown particles.
std::vector<gpu::Particle> throwFor(vk::Context& context, double seconds, double hz, float drag, uint32_t count) {
    GpuParticles pool(context, count);
    const auto steps = static_cast<uint32_t>(std::lround(seconds * hz));
    pool.advance(steps, static_cast<float>(1.0 / hz), burstAtStart(thrownEmitter(drag), count));
    return byEmitId(pool.aliveParticles());
}

TEST_F(ParticleGpuTest, ParabolaWithinATenthOfAMillimetreAfterOneAndAHalfSeconds) {
    const auto particles = throwFor(*context, 1.5, 60.0, 0.0f, 64);
    ASSERT_EQ(particles.size(), 64u);
    const MotionState end = analyticMotion(thrownStart(thrownEmitter(0.0f)), {0.0, kGravity, 0.0}, 0.0, 1.5);
    for (const auto& p : particles) {
        EXPECT_LT(distance(end.position, positionOf(p)), 1e-4) << "emission " << p.emitId;
        EXPECT_NEAR(p.age, 1.5f, 1e-4f);
    }
}

TEST_F(ParticleGpuTest, DragPathIsTheSameAtThirtySixtyAndOneFortyFourHertz) {
    constexpr float kDrag = 1.5f;
    const MotionState start = thrownStart(thrownEmitter(kDrag));
    const MotionState end = analyticMotion(start, {0.0, kGravity, 0.0}, kDrag, 1.5);
    const double travelled = distance(start.position, end.position);
    std::vector<gpu::Particle> finals;
    for (double hz : {30.0, 60.0, 144.0}) {
        const auto particles = throwFor(*context, 1.5, hz, kDrag, 16);
        ASSERT_EQ(particles.size(), 16u) << hz << " Hz";
        EXPECT_LT(distance(end.position, positionOf(particles[0])), 1e-4) << hz << " Hz";
        finals.push_back(particles[0]);
    }
    double spread = 0.0;
    for (const auto& a : finals)
        for (const auto& b : finals)
            spread = std::max(spread, distance(positionOf(a), positionOf(b)) / travelled);
    EXPECT_LE(spread, 1e-4);
    // The velocity decays by exp(-c t) whatever the step: a per-frame factor would not.
    for (const auto& p : finals) EXPECT_NEAR(double{p.vx}, end.velocity[0], 1e-4 * std::abs(end.velocity[0]));
}

TEST_F(ParticleGpuTest, EmissionIsCappedByTheDeadCount) {
    GpuParticles pool(*context, 1000);
    const gpu::ParticleEmitter emitter = basicEmitter({0, 0, 0}, 1.0f, 100.0f, 1);
    pool.advance(1, 1.0f / 60.0f, burstAtStart(emitter, 1500));
    auto counters = pool.counters();
    EXPECT_EQ(counters.emitted, 1000u);
    EXPECT_EQ(counters.dead, 0u);
    EXPECT_EQ(counters.alive[pool.currentList()], 1000u);
    EXPECT_EQ(counters.drawInstanceCount, 1000u);

    pool.advance(1, 1.0f / 60.0f, [&](uint32_t) {
        gpu::ParticleEmitter e = emitter;
        e.requested = 10;
        return std::vector<gpu::ParticleEmitter>{e};
    });
    counters = pool.counters();
    EXPECT_EQ(counters.emitted, 0u);
    EXPECT_EQ(counters.alive[pool.currentList()], 1000u);
    EXPECT_EQ(counters.emittedTotal, 1000u);
}

TEST_F(ParticleGpuTest, AliveAndDeadAlwaysAddUpToTheCapacity) {
    constexpr uint32_t kCapacity = 4096;
    GpuParticles pool(*context, kCapacity);
    gpu::ParticleEmitter emitter = basicEmitter({0, 0, 0}, 3.0f, 0.3f, 5);
    emitter.lifetimeMin = 0.05f; // some die each step, some live for many
    emitter.coneCos = 0.0f;
    emitter.requested = 500;     // ~10 steps of life: 5000 wanted alive, so the pool fills and the cap acts
    uint32_t capped = 0;
    for (uint32_t step = 0; step < 40; ++step) {
        pool.advance(1, 1.0f / 60.0f, [&](uint32_t) { return std::vector<gpu::ParticleEmitter>{emitter}; });
        const auto counters = pool.counters();
        const uint32_t alive = counters.alive[pool.currentList()];
        ASSERT_EQ(alive + counters.dead, kCapacity) << "step " << step;
        ASSERT_EQ(counters.drawInstanceCount, alive);
        if (counters.emitted < emitter.requested) ++capped;
        std::set<uint32_t> ids;
        for (const auto& p : pool.aliveParticles()) {
            ASSERT_TRUE(ids.insert(p.emitId).second) << "a particle listed twice";
            ASSERT_LT(p.age, p.lifetime);
        }
    }
    EXPECT_GT(capped, 0u) << "the pool never filled: the cap was not exercised";
}

gpu::ParticleBox solidBox(std::array<float, 3> lo, std::array<float, 3> hi) {
    gpu::ParticleBox box{};
    box.minX = lo[0]; box.minY = lo[1]; box.minZ = lo[2];
    box.maxX = hi[0]; box.maxY = hi[1]; box.maxZ = hi[2];
    box.surface = -1;
    return box;
}

// Sprayed down at a floor whose top is y = 0; returns the lowest y seen over 2 s.
float lowestOverFloor(vk::Context& context, bool collide) {
    GpuParticles pool(context, 512);
    pool.setBoxes({solidBox({-50, -1, -50}, {50, 0, 50})});
    gpu::ParticleEmitter e = basicEmitter({0, 1, 0}, 6.0f, 100.0f, 3);
    e.dirY = -1.0f;
    e.coneCos = 0.5f;
    e.accelY = static_cast<float>(kGravity);
    e.restitution = 0.5f;
    e.flags = collide ? SW_PARTICLE_COLLIDE : 0u;
    float lowest = 1e9f;
    pool.advance(1, 1.0f / 60.0f, burstAtStart(e, 512));
    for (int chunk = 0; chunk < 12; ++chunk) {
        pool.advance(10, 1.0f / 60.0f, burstAtStart(e, 0));
        for (const auto& p : pool.aliveParticles()) lowest = std::min(lowest, p.py);
    }
    return lowest;
}

TEST_F(ParticleGpuTest, CollisionsKeepParticlesAboveTheFloor) {
    EXPECT_GE(lowestOverFloor(*context, true), 0.0f);
    EXPECT_LT(lowestOverFloor(*context, false), -1.0f) << "without collisions they must fall through";
}

TEST_F(ParticleGpuTest, TwoRunsAreBitEqual) {
    auto run = [&] {
        GpuParticles pool(*context, 2048);
        pool.setBoxes({solidBox({-5, -1, -5}, {5, 0, 5}), solidBox({1, 0, -1}, {2, 2, 1})});
        gpu::ParticleEmitter e = basicEmitter({0, 1, 0}, 5.0f, 1.5f, 11);
        e.lifetimeMin = 0.2f;
        e.coneCos = 0.2f;
        e.dirX = 0.5f;
        e.drag = 0.7f;
        e.accelY = static_cast<float>(kGravity);
        e.restitution = 0.4f;
        e.flags = SW_PARTICLE_COLLIDE;
        e.requested = 40;
        pool.advance(120, 1.0f / 60.0f, [&](uint32_t) { return std::vector<gpu::ParticleEmitter>{e}; });
        return byEmitId(pool.aliveParticles());
    };
    const auto first = run();
    const auto second = run();
    ASSERT_GT(first.size(), 100u);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(gpu::Particle)), 0);
}

// 200 drops of blood spray, 0.25 units each, onto a 4 m floor whose top face is blood surface 0.
void sprayOntoFloor(GpuParticles& pool) {
    gpu::ParticleBox floor = solidBox({0, -1, 0}, {4, 0, 4});
    floor.surface = 0; // UV = xz / 4: the floor's top face maps onto [0, 1)^2
    floor.uAxisX = 0.25f;
    floor.vAxisZ = 0.25f;
    pool.setBoxes({floor});
    gpu::ParticleEmitter e = basicEmitter({2, 1, 2}, 3.0f, 10.0f, 9);
    e.dirY = -1.0f;
    e.coneCos = 0.8f;
    e.accelY = static_cast<float>(kGravity);
    e.flags = SW_PARTICLE_COLLIDE | SW_PARTICLE_DEPOSIT;
    e.depositAmount = 0.25f;
    pool.advance(60, 1.0f / 60.0f, burstAtStart(e, 200));
}

TEST_F(ParticleGpuTest, BloodSprayThatHitsASurfaceBecomesDeposits) {
    GpuParticles pool(*context, 256, 1024);
    sprayOntoFloor(pool);
    EXPECT_EQ(pool.counters().alive[pool.currentList()], 0u) << "every drop landed and was absorbed";
    const auto deposits = pool.deposits();
    ASSERT_EQ(deposits.size(), 200u);
    for (const auto& d : deposits) {
        EXPECT_EQ(d.surface, 0);
        EXPECT_FLOAT_EQ(d.amount, 0.25f);
        EXPECT_GT(d.u, 0.0f); EXPECT_LT(d.u, 1.0f);
        EXPECT_GT(d.v, 0.0f); EXPECT_LT(d.v, 1.0f);
    }
    pool.clearDeposits();
    EXPECT_TRUE(pool.deposits().empty());
}

// Spray lands, its deposits enter the blood field, and the field keeps every step of it.
TEST_F(ParticleGpuTest, LandedSprayEntersTheBloodFieldExactly) {
    GpuParticles pool(*context, 256, 1024);
    sprayOntoFloor(pool);

    BloodSurface surface(64, 64);
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    blood.setFixedAmounts(std::vector<uint32_t>(surface.texels(), 0));
    std::vector<BloodDepositAt> landed;
    for (const auto& d : pool.deposits()) landed.push_back({d.u, d.v, d.amount});
    ASSERT_EQ(landed.size(), 200u);
    const uint64_t added = blood.addDeposits(landed);
    EXPECT_EQ(added, 200u * toFixed(0.25));
    auto total = [&] {
        uint64_t sum = 0;
        for (uint32_t steps : blood.fixedAmounts()) sum += steps;
        return sum;
    };
    EXPECT_EQ(total(), added);
    BloodParams params; // gravity down the surface by default
    blood.advance(1.0 / 60.0, params, 30);
    EXPECT_EQ(total(), added) << "the blood field conserves what the spray brought";
    EXPECT_THROW(GpuBlood(*context, surface, BloodStorage::Fp32).addDeposits(landed), std::runtime_error);
}

TEST_F(ParticleGpuTest, TheGpuDepositPassMakesTheFieldTheHostWouldMake) {
    GpuParticles pool(*context, 256, 1024);
    sprayOntoFloor(pool);
    std::vector<BloodDepositAt> landed;
    for (const auto& d : pool.deposits()) landed.push_back({d.u, d.v, d.amount});
    ASSERT_EQ(landed.size(), 200u);

    const BloodSurface surface(64, 64);
    GpuBlood byHost(*context, surface, BloodStorage::Fixed32);
    byHost.addDeposits(landed);
    GpuBlood onGpu(*context, surface, BloodStorage::Fixed32);
    const BloodDepositSource source = pool.depositSource(0);
    const BloodParams params;
    sw::vk::OneShotCommands commands(context->device());
    commands.run([&](VkCommandBuffer cmd) {
        onGpu.recordDeposits(cmd, source, params);
        pool.recordClearDeposits(cmd);
    });
    const auto field = onGpu.fixedAmounts();
    EXPECT_EQ(field, byHost.fixedAmounts()) << "same quantisation, same texels; the atomics' order does not show";
    EXPECT_EQ(pool.counters().deposits, 0u);
    // Deposits for another surface index are skipped.
    GpuBlood other(*context, surface, BloodStorage::Fixed32);
    sprayOntoFloor(pool);
    commands.run([&](VkCommandBuffer cmd) { other.recordDeposits(cmd, pool.depositSource(1), params); });
    const auto untouched = other.fixedAmounts();
    EXPECT_TRUE(std::all_of(untouched.begin(), untouched.end(), [](uint32_t v) { return v == 0; }));
    // The display shows the landed blood: wet coverage where the field holds blood.
    const auto display = onGpu.displayTexels();
    for (size_t i = 0; i < field.size(); ++i) EXPECT_EQ(field[i] > 0, (display[i] & 0xffu) > 0) << "texel " << i;
}

} // namespace
} // namespace sw::sims::testing
