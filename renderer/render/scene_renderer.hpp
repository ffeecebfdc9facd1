#pragma once
// Records one frame of a scene: the sun's shadow pass, then the lit pass into an
// offscreen colour target that headless readback and the swapchain blit both read.
#include "blood_film_pass.hpp"
#include "edge_pass.hpp"
#include "glow_pass.hpp"
#include "gpu_scene.hpp"
#include "pipelines.hpp"
#include "scene_depth.hpp"
#include "view.hpp"

#include "frame_ring.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace sw::render {

struct RendererOptions {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t shadowMapSize = 2048;
    uint32_t framesInFlight = 2;
    tiers::Tier tier = tiers::Tier::PS30;
    bool edges = false; // the edge post effect (edge_pass.hpp); off, it costs nothing
    bool glow = false;  // the glow post effect (glow_pass.hpp), ps2.0 and ps3.0; off, it costs nothing
};

// Work an application adds to a frame: compute (simulations) before the passes, and
// blended draws after the opaque surfaces and the blood film (particles).
struct FrameHooks {
    std::function<void(VkCommandBuffer, const View&)> beforePasses;
    // Drawn at the end of the lit pass; with transparentReadsDepth, in a pass of its own
    // after it, whose depth attachment is read-only and may be sampled (SceneDepth).
    std::function<void(VkCommandBuffer, const View&, const SceneDepth&)> transparent;
    bool transparentReadsDepth = false;
    // Screen-space drawing (a HUD) in a pass of its own after the lit pass: colour only,
    // loaded, no depth attachment. `slotIndex` is the frame in flight being recorded.
    std::function<void(VkCommandBuffer, uint32_t slotIndex, VkExtent2D)> overlay;
};

struct FrameStatistics {
    uint32_t drawsSubmitted = 0;
    uint32_t drawsCulled = 0;
    uint32_t shadowDraws = 0;
    bool shadowPassRun = false; // false when the map from an earlier frame still holds
    bool staticShadowsReused = false; // the pass copied the cached map of what never moves
    uint32_t shadowTilesCopied = 0;   // of the cache's 64x64 tiles, how many this frame restored
    uint32_t lightPasses = 0;   // per-light passes recorded (ps1.1), lights off screen skipped
    uint32_t lightPassPixels = 0; // the light passes' scissor areas, summed
    uint32_t drawLights = 0;    // point lights bound to the lit draws, summed (light_sets.hpp)
    uint32_t postPasses = 0;    // post effects run (0 when all are off)
    uint32_t bloodFilmDraws = 0; // receivers drawn by the blood film's passes (0 without a field)
    bool transparentPassRun = false; // the blended draws had a pass of their own, reading depth
};

class SceneRenderer {
public:
    SceneRenderer(vk::Context& context, ShaderLibrary& shaders, const scene::Scene& scene, const RendererOptions& options);

    // Records the frame into slot.cmd. Afterwards the colour target is in
    // TRANSFER_SRC_OPTIMAL, ready for a copy or blit in the same command buffer.
    void record(vk::FrameSlot& slot, uint32_t slotIndex);
    void resize(uint32_t width, uint32_t height);
    // Something that casts shadows moved: the next frame re-renders the shadow map.
    void markShadowsDirty() { shadowsDirty_ = true; }
    // Moves a node (an animated entity) and re-renders the shadows that it casts.
    void setNodeWorld(int node, const glm::mat4& world) {
        gpuScene_.setNodeWorld(node, world);
        shadowsDirty_ = true;
    }
    // Poses a skinned node (one world-space matrix per joint, scene::jointMatrices);
    // its shadow is re-rendered.
    void setSkinPose(int node, std::span<const glm::mat4> jointMatrices) {
        gpuScene_.setSkinPose(node, jointMatrices);
        shadowsDirty_ = true;
    }
    // A camera set by the application (a game camera); without one, the scene's own or a framing.
    void setCamera(const glm::mat4& view, float yfov, float znear, float zfar);
    // The time (seconds) swaying vertices follow; without one, 1/60 s per recorded frame.
    void setTime(double seconds) { time_ = seconds; }
    void setHooks(FrameHooks hooks) { hooks_ = std::move(hooks); }
    // Draws the blood field's display (sims::GpuBlood::displayImage, which must outlive
    // the renderer's use of it) over the receivers from the next frame on.
    void setBloodField(ShaderLibrary& shaders, const vk::GpuImage& display);
    // Where blood can be (world space): the film draws only the receivers that the regions
    // in view touch, scissored around their projections; without any, every visible
    // receiver. An empty list: no film at all.
    void setBloodRegions(std::vector<scene::Bounds> regions);
    FrameHooks& hooks() { return hooks_; } // to add one hook and keep the others

    // The frame as it ends: the lit pass's target, or the post effect's when one is on.
    const vk::GpuImage& colorTarget() const {
        return glowPass_ ? glowPass_->output() : edgePass_ ? edgePass_->output() : color_;
    }
    const FrameStatistics& statistics() const { return stats_; }
    const TargetFormats& formats() const { return formats_; }
    size_t litVariantCount() const { return pipelines_.litCount(); }
    tiers::Tier tier() const { return options_.tier; }
    uint32_t framesInFlight() const { return options_.framesInFlight; }

private:
    void createTargets();
    void createFrameResources();
    void recordShadowPass(VkCommandBuffer cmd, const gpu::FrameUniforms& uniforms, VkDescriptorSet frameSet);
    enum class Casters { All, Static, Dynamic };
    void recordCasters(VkCommandBuffer cmd, const vk::GpuImage& target, bool clear, Casters casters,
                       const gpu::FrameUniforms& uniforms, VkDescriptorSet frameSet);
    std::vector<const Draw*> visibleFrontToBack(const glm::mat4& viewProjection, const glm::vec3& eye);
    void recordLitPass(VkCommandBuffer cmd, const FrameLighting& lighting, const View& view, VkDescriptorSet frameSet);
    void recordTransparentPass(VkCommandBuffer cmd, const View& view);
    bool transparentPassNeeded() const { return hooks_.transparent && hooks_.transparentReadsDepth; }
    void recordOverlayPass(VkCommandBuffer cmd, uint32_t slotIndex);
    // Dynamic rendering over the whole target into `colorView` (cleared to the background
    // or loaded) and `depth` when given, with the viewport and scissor set to the target.
    void beginTargetPass(VkCommandBuffer cmd, VkImageView colorView, VkAttachmentLoadOp colorLoad,
                         const VkRenderingAttachmentInfo* depth);
    VkRect2D fullTarget() const { return {{0, 0}, {options_.width, options_.height}}; }
    void drawMesh(VkCommandBuffer cmd, const Draw& draw, bool bindMaterial, uint32_t lightIndex = 0);
    void recordBloodFilm(VkCommandBuffer cmd, const std::vector<const Draw*>& visible, const glm::mat4& viewProjection);

    vk::Context& context_;
    const scene::Scene& scene_;
    RendererOptions options_;
    TargetFormats formats_;
    SceneLayouts layouts_;
    GpuScene gpuScene_;
    ScenePipelines pipelines_;
    vk::GpuImage color_, depth_, shadowMap_;
    uint64_t depthGeneration_ = 0; // SceneDepth::generation of depth_, unique among all renderers' depth targets
    std::unique_ptr<EdgePass> edgePass_; // only when options.edges
    std::unique_ptr<GlowPass> glowPass_; // only when options.glow, at a tier that has it; after the edges
    std::unique_ptr<BloodFilmPass> bloodFilm_; // only with a blood field (setBloodField)
    glm::vec2 bloodTexel_{0.0f};
    std::optional<std::vector<scene::Bounds>> bloodRegions_;
    std::optional<double> time_;
    uint64_t framesRecorded_ = 0;
    // What never moves casts into a map of its own, rendered once; a frame where only
    // characters moved copies it and adds their shadows (shadow_pass.cpp).
    vk::GpuImage staticShadowMap_;
    uint64_t staticShadowVersion_ = 0; // GpuScene::staticVersion() the static map holds; 0: none
    uint64_t copiedShadowVersion_ = 0; // the static map version the working map was last filled from
    std::vector<uint8_t> lastDynamicTiles_; // shadow-map tiles the moving casters covered last time
    std::vector<uint8_t> dynamicShadowTiles(const glm::mat4& lightViewProjection) const;
    vk::Sampler shadowSampler_;
    vk::GpuImage normalizationCube_;
    vk::GpuImage lightVolume_;
    vk::GpuImage falloffRamp_; // the ramp shader's falloff (falloff_ramp.hpp)
    vk::Sampler cubeSampler_; // linear, clamped: the normalization cube and the light volume
    std::vector<vk::GpuBuffer> frameUniforms_; // one per frame in flight
    VkDeviceSize lightsOffset_ = 0;
    VkDeviceSize lightStride_ = 0;
    vk::DescriptorPool framePool_;
    std::vector<VkDescriptorSet> frameSets_;
    FrameStatistics stats_;
    // The sun's map depends only on the casters and the light, not on the camera, so
    // a static scene renders it once and every later frame reads it as it is.
    bool shadowsDirty_ = true;
    struct CameraOverride { glm::mat4 view; float yfov, znear, zfar; };
    std::optional<CameraOverride> camera_;
    FrameHooks hooks_;
    uint32_t slotIndex_ = 0;                  // the frame in flight being recorded
    VkBuffer boundVertices_ = VK_NULL_HANDLE; // within the pass being recorded
};

} // namespace sw::render
