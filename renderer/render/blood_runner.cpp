#include "blood_runner.hpp"

#include "effect_runner.hpp"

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
    : atlas_(buildBloodAtlas(scene, kViewBloodSettings.atlasSize, kViewBloodSettings.atlasSize)),
      particles_(context, kViewBloodSettings.particleCapacity),
      pass_(context, shaders, renderer.tier(), renderer.formats().color, renderer.formats().depth, particles_),
      spray_(sims::loadParticleEffect(sprayEffect)), stepSeconds_(stepSeconds) {
    if (spray_.depositBlood <= 0.0f)
        throw std::runtime_error(sprayEffect.string() + ": a blood spray needs deposit_blood > 0");
    if (atlas_.boxes.empty())
        throw std::runtime_error(scene.sourcePath + ": --blood needs a blood receiver (a material with extras.blood = true)");
    blood_ = std::make_unique<sims::GpuBlood>(context, atlas_.surface, sims::BloodStorage::Fixed32);
    particles_.setBoxes(atlas_.boxes);
    source_ = findBloodSource(scene, atlas_);
    params_.speed = kViewBloodSettings.speed;
    params_.threshold = kViewBloodSettings.threshold;
    params_.gravityX = params_.gravityY = 0.0f; // the atlas holds the gravity along each surface
    params_.dryRate = kViewBloodSettings.dryRate;
    renderer.setBloodField(shaders, blood_->displayImage());
    FrameHooks hooks;
    hooks.beforePasses = [this](VkCommandBuffer cmd, const View& view) { recordCompute(cmd, particleCameraFor(view)); };
    hooks.transparent = [this](VkCommandBuffer cmd, const View& view, const SceneDepth& depth) {
        pass_.recordDraw(cmd, particleCameraFor(view), depth);
    };
    hooks.transparentReadsDepth = pass_.readsSceneDepth();
    renderer.setHooks(std::move(hooks));
}

void BloodRunner::recordCompute(VkCommandBuffer cmd, const ParticleCamera& camera) {
    const auto burstEvery = static_cast<uint32_t>(std::lround(kViewBloodSettings.burstSeconds / stepSeconds_));
    sims::gpu::ParticleEmitter emitter =
        sims::emitterFor(spray_, {source_.position.x, source_.position.y, source_.position.z}, 1u + step_);
    emitter.dirX = source_.direction.x;
    emitter.dirY = source_.direction.y;
    emitter.dirZ = source_.direction.z;
    emitter.requested = step_ % std::max(burstEvery, 1u) == 0 ? spray_.burst : 0u;
    emitted_ += emitter.requested;
    particles_.recordStep(cmd, {emitter}, static_cast<float>(stepSeconds_));
    blood_->recordDeposits(cmd, particles_.depositSource(0), params_);
    particles_.recordClearDeposits(cmd);
    blood_->recordFrame(cmd, stepSeconds_, params_);
    blood_->recordDisplayCopy(cmd);
    pass_.recordPrepare(cmd, camera);
    ++step_;
}

} // namespace sw::render
