#include "effect_runner.hpp"

#include <cstdio>

namespace sw::render {

EffectRunner::EffectRunner(vk::Context& context, ShaderLibrary& shaders, SceneRenderer& renderer,
                           const std::filesystem::path& effect, std::array<float, 3> origin, double stepSeconds)
    : renderer_(renderer), file_(effect),
      particles_(context, shaders, renderer.tier(), renderer.formats(), 1u << 16, renderer.framesInFlight()),
      clock_(file_.effect().rate), origin_(origin), stepSeconds_(stepSeconds) {
    renderer.addContributor(this);
}

EffectRunner::~EffectRunner() { renderer_.removeContributor(this); }

void EffectRunner::beforeScene(FrameState& frame) {
    poll();
    sims::gpu::ParticleEmitter emitter = sims::emitterFor(file_.effect(), origin_, 1u + step_);
    emitter.requested = clock_.take(stepSeconds_) + (step_ == 0 ? file_.effect().burst : 0u);
    emitted_ += emitter.requested;
    particles_.declare(frame, {emitter}, static_cast<float>(stepSeconds_));
    ++step_;
}

void EffectRunner::poll() {
    if (file_.poll()) {
        clock_ = sims::EmissionClock(file_.effect().rate);
        std::printf("effect: reloaded %s\n", file_.path().c_str());
        reportedError_.clear();
    } else if (!file_.error().empty() && file_.error() != reportedError_) {
        std::fprintf(stderr, "effect: %s (keeping the last good version)\n", file_.error().c_str());
        reportedError_ = file_.error();
    }
}

} // namespace sw::render
