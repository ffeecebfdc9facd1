#pragma once
// The blood field on a scene's receivers (blood_atlas.hpp), fed by blood spray that the
// particle pool throws at them: `sweetwater view MODEL --blood`. Per frame, all on the
// GPU and in the frame's command buffer: the spray's step, its landed drops into the
// field (no host round trip), the field's substeps and drying, the display copy; the
// renderer then draws the film (blood_film_pass.hpp) and the drops.
#include "blood_atlas.hpp"
#include "blood_field_pass.hpp"
#include "particle_system.hpp"
#include "scene_renderer.hpp"

#include "blood_gpu.hpp"
#include "particle_effect.hpp"

#include <filesystem>
#include <memory>
#include <optional>

namespace sw::render {

// The one table of the view's blood settings.
struct ViewBloodSettings {
    uint32_t atlasSize = 256;     // texels per side of the field
    double speed = 40.0;          // texels per second at full slope
    double threshold = 0.03;      // units: thinner films stop and stay as the trail
    double dryRate = 0.05;        // 1/s
    double burstSeconds = 0.75;   // a burst of the spray effect this often
    uint32_t particleCapacity = 1u << 14;
};
inline constexpr ViewBloodSettings kViewBloodSettings{};

// Where the spray comes from: a node with extras.blood_source (its -Z axis is the
// direction, which replaces the effect's), or else 1 m above the receivers' centre,
// pointing down.
struct BloodSource {
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
};
BloodSource findBloodSource(const scene::Scene& scene, const BloodAtlas& atlas);

class BloodRunner : public FrameContributor {
public:
    // Throws std::runtime_error when the scene has no blood receiver.
    BloodRunner(vk::Context& context, ShaderLibrary& shaders, SceneRenderer& renderer, const scene::Scene& scene,
                const std::filesystem::path& sprayEffect, double stepSeconds);
    ~BloodRunner() override;
    BloodRunner(const BloodRunner&) = delete;
    BloodRunner& operator=(const BloodRunner&) = delete;

    uint32_t emittedTotal() const { return emitted_; }
    sims::GpuBlood& field() { return *blood_; }
    const BloodAtlas& atlas() const { return atlas_; }
    // Where the film is drawn (FrameState's BloodFilmInput): none given, every visible receiver.
    void setRegions(std::vector<scene::Bounds> regions) { regions_ = std::move(regions); }

    void beforeScene(FrameState& frame) override;

private:
    SceneRenderer& renderer_;
    BloodAtlas atlas_;
    std::unique_ptr<sims::GpuBlood> blood_;
    ParticleSystem particles_;
    sims::ParticleEffect spray_;
    std::optional<std::vector<scene::Bounds>> regions_;
    BloodSource source_;
    sims::BloodParams params_;
    double stepSeconds_;
    uint32_t step_ = 0;
    uint32_t emitted_ = 0;
};

} // namespace sw::render
