#pragma once
// A validated Vulkan context per particle test (synchronization validation included:
// any message fails the test), and schedules that the tests share.
#include "particle_emitters.hpp"
#include "particle_pool.hpp"

#include "context.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace sw::sims::testing {

class ParticleGpuTest : public ::testing::Test {
protected:
    void SetUp() override {
        vk::ContextOptions options;
        options.validation = true;
        context = std::make_unique<vk::Context>(options);
    }
    void TearDown() override { EXPECT_EQ(context->validationMessages(), 0); }

    std::unique_ptr<vk::Context> context;
};

// `emitter` asks for `burst` particles at step 0 and none after.
inline EmitterSchedule burstAtStart(gpu::ParticleEmitter emitter, uint32_t burst) {
    return [emitter, burst](uint32_t step) {
        gpu::ParticleEmitter e = emitter;
        e.requested = step == 0 ? burst : 0;
        return std::vector<gpu::ParticleEmitter>{e};
    };
}

inline std::vector<gpu::Particle> byEmitId(std::vector<gpu::Particle> particles) {
    std::sort(particles.begin(), particles.end(),
              [](const gpu::Particle& a, const gpu::Particle& b) { return a.emitId < b.emitId; });
    return particles;
}

} // namespace sw::sims::testing
