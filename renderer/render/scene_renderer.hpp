#pragma once
// Builds each frame of a scene as a frame graph: the sun's shadow map, the lit pass, the
// blood film, the blended draws, the post effects, what the application adds (compute
// before the scene, a HUD after), each a pass file that declares what it reads and writes.
// A presenter (headless.hpp, window_presenter.hpp) adds the final copy or blit and runs it.
#include "blood_film_pass.hpp"
#include "frame_contributor.hpp"
#include "lit_pass.hpp"
#include "post_effect.hpp"
#include "shadow_pass.hpp"
#include "transparent_pass.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace sw::render {

struct RendererOptions {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t shadowMapSize = 2048;
    uint32_t framesInFlight = 2;
    tiers::Tier tier = tiers::Tier::PS30;
    // The post effects asked for (post_effect.hpp); one a tier does not have is left out.
    std::vector<PostEffectChoice> post;
};

class SceneRenderer {
public:
    SceneRenderer(vk::Context& context, ShaderLibrary& shaders, const scene::Scene& scene, const RendererOptions& options);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Declares one frame into `graph` for frame in flight `slot` (whose fence has
    // signalled); returns the frame's final colour, for the presenter's last pass.
    graph::ImageRef declareFrame(graph::GraphBuilder& graph, uint32_t slot);
    void resize(uint32_t width, uint32_t height);
    VkExtent2D outputExtent() const { return {options_.width, options_.height}; }

    // Moves a node (an animated entity) and re-renders the shadows that it casts.
    void setNodeWorld(int node, const glm::mat4& world);
    // Poses a skinned node (one world-space matrix per joint, scene::jointMatrices);
    // its shadow is re-rendered.
    void setSkinPose(int node, std::span<const glm::mat4> jointMatrices);
    // A camera set by the application (a game camera); without one, the scene's own or a framing.
    void setCamera(const glm::mat4& view, float yfov, float znear, float zfar);
    // The time (seconds) swaying vertices follow; without one, 1/60 s per recorded frame.
    void setTime(double seconds) { time_ = seconds; }
    // Work the application adds to every frame; it must outlive its registration.
    void addContributor(FrameContributor* contributor);
    void removeContributor(FrameContributor* contributor);

    const FrameStatistics& statistics() const { return stats_; }
    const TargetFormats& formats() const { return formats_; }
    size_t litVariantCount() const { return pipelines_.litCount(); }
    tiers::Tier tier() const { return options_.tier; }
    uint32_t framesInFlight() const { return options_.framesInFlight; }
    ShaderLibrary& shaders() const { return passContext_.shaders; }

private:
    View frameView() const;

    vk::Context& context_;
    const scene::Scene& scene_;
    RendererOptions options_;
    TargetFormats formats_;
    SceneLayouts layouts_;
    GpuScene gpuScene_;
    ScenePipelines pipelines_;
    ShadowPass shadow_;
    FrameUniformRing uniforms_;
    ScenePassContext passContext_;
    LitPass lit_;
    std::unique_ptr<BloodFilmPass> film_; // made the first time a frame shows a blood field
    TransparentPass transparent_;
    std::vector<std::unique_ptr<PostEffect>> post_;
    std::vector<FrameContributor*> contributors_;
    FrameStatistics stats_;
    struct CameraOverride { glm::mat4 view; float yfov, znear, zfar; };
    std::optional<CameraOverride> camera_;
    std::optional<double> time_;
    uint64_t framesDeclared_ = 0;
};

} // namespace sw::render
