#pragma once
// One particle effect from a data file, simulated on the GPU and drawn after the opaque scene,
// reloaded when the file changes: `sweetwater view MODEL --effect FILE`.
#include "frame_contributor.hpp"
#include "particle_effect_file.hpp"
#include "particle_emitters.hpp"
#include "particle_system.hpp"
#include "scene_renderer.hpp"

#include <array>
#include <filesystem>

namespace sw::render {

class EffectRunner : public FrameContributor {
public:
    EffectRunner(vk::Context& context, ShaderLibrary& shaders, SceneRenderer& renderer, const std::filesystem::path& effect,
                 std::array<float, 3> origin, double stepSeconds);
    ~EffectRunner() override;
    EffectRunner(const EffectRunner&) = delete;
    EffectRunner& operator=(const EffectRunner&) = delete;

    // Polls the file (a broken edit is reported once and the last good effect kept).
    void poll();
    uint32_t emittedTotal() const { return emitted_; }
    void beforeScene(FrameState& frame) override;

private:
    SceneRenderer& renderer_;
    sims::ParticleEffectFile file_;
    ParticleSystem particles_;
    sims::EmissionClock clock_;
    std::array<float, 3> origin_;
    double stepSeconds_;
    uint32_t step_ = 0;
    uint32_t emitted_ = 0;
    std::string reportedError_;
};

} // namespace sw::render
