#include "blood_runner.hpp"


#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace sw::render {

BloodSource findBloodSource(const scene::Scene& scene, const BloodAtlas& atlas) {
    for (const scene::Node& node : scene.nodes) {
        if (node.extrasJson.empty()) continue;
        const auto extras = nlohmann::json::parse(node.extrasJson, nullptr, false);
        if (!extras.is_object()) continue;
        const auto flag = extras.find("blood_source");
        // true, or 1 as Blender's exporter writes a boolean property back.
        if (flag == extras.end() || !(*flag == true || *flag == 1)) continue;
        const glm::vec3 forward = -glm::vec3(node.world[2]);
        return {glm::vec3(node.world[3]), glm::length(forward) > 0.0f ? glm::normalize(forward) : glm::vec3(0, -1, 0)};
    }
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& box : atlas.boxes) {
        lo = glm::min(lo, glm::vec3(box.minX, box.minY, box.minZ));
        hi = glm::max(hi, glm::vec3(box.maxX, box.maxY, box.maxZ));
    }
    return {glm::vec3((lo.x + hi.x) * 0.5f, hi.y + 1.0f, (lo.z + hi.z) * 0.5f), {0.0f, -1.0f, 0.0f}};
}

BloodRunner::BloodRunner(vk::Context& context, ShaderLibrary& shaders, SceneRenderer& renderer, const scene::Scene& scene,
                         const std::filesystem::path& sprayEffect, double stepSeconds)
    : renderer_(renderer), atlas_(buildBloodAtlas(scene, kViewBloodSettings.atlasSize, kViewBloodSettings.atlasSize)),
      particles_(context, shaders, renderer.tier(), renderer.formats(), kViewBloodSettings.particleCapacity,
                 renderer.framesInFlight(), "blood spray"),
      spray_(sims::loadParticleEffect(sprayEffect)), stepSeconds_(stepSeconds) {
    if (spray_.depositBlood <= 0.0f)
        throw std::runtime_error(sprayEffect.string() + ": a blood spray needs deposit_blood > 0");
    if (atlas_.boxes.empty())
        throw std::runtime_error(scene.sourcePath + ": --blood needs a blood receiver (a material with extras.blood = true)");
    blood_ = std::make_unique<sims::GpuBlood>(context, atlas_.surface, sims::BloodStorage::Fixed32);
    particles_.pool().setBoxes(atlas_.boxes);
    source_ = findBloodSource(scene, atlas_);
    params_.speed = kViewBloodSettings.speed;
    params_.threshold = kViewBloodSettings.threshold;
    params_.gravityX = params_.gravityY = 0.0f; // the atlas holds the gravity along each surface
    params_.dryRate = kViewBloodSettings.dryRate;
    renderer.addContributor(this);
}

BloodRunner::~BloodRunner() { renderer_.removeContributor(this); }

void BloodRunner::beforeScene(FrameState& frame) {
    const auto burstEvery = static_cast<uint32_t>(std::lround(kViewBloodSettings.burstSeconds / stepSeconds_));
    sims::gpu::ParticleEmitter emitter =
        sims::emitterFor(spray_, {source_.position.x, source_.position.y, source_.position.z}, 1u + step_);
    emitter.dirX = source_.direction.x;
    emitter.dirY = source_.direction.y;
    emitter.dirZ = source_.direction.z;
    emitter.requested = step_ % std::max(burstEvery, 1u) == 0 ? spray_.burst : 0u;
    emitted_ += emitter.requested;
    particles_.declare(frame, {emitter}, static_cast<float>(stepSeconds_));
    graph::PassBuilder pass = declareBloodFieldPass(frame, *blood_);
    const sims::BloodDepositSource landed = particles_.takeDeposits(pass);
    pass.record([this, landed](graph::PassContext& context) {
        blood_->recordDeposits(context.cmd(), landed, params_);
        particles_.pool().recordClearDeposits(context.cmd());
        blood_->recordFrame(context.cmd(), stepSeconds_, params_);
        blood_->recordDisplayCopy(context.cmd());
    });
    frame.bloodFilm->regions = regions_ ? &*regions_ : nullptr;
    ++step_;
}

} // namespace sw::render
