#pragma once
// The sun's shadow map. A scene where nothing moves renders it once; later frames read it
// as it is. Once something moves (a character, a pickup), what never moves is rendered
// once into a cached map of its own, and each frame that needs new shadows restores the
// cache where the moving casters were or are (tile by tile) and draws only those.
#include "frame_state.hpp"
#include "scene_pass_context.hpp"

#include <vector>

namespace sw::render {

class ShadowPass {
public:
    ShadowPass(vk::Context& context, const TargetFormats& formats, uint32_t size);

    const vk::GpuImage& map() const { return map_; }
    // Something that casts shadows moved, or the light did: the next frame redraws the map.
    void markDirty() { dirty_ = true; }
    // Sets frame.shadowMap, and adds the passes that bring it up to date when it is stale.
    void declare(FrameState& frame, const ScenePassContext& scene);

private:
    enum class Casters { All, Static, Dynamic };
    void declareCasters(FrameState& frame, const ScenePassContext& scene, const char* name, graph::ImageRef& target,
                        graph::Load load, Casters casters);
    std::vector<uint8_t> dynamicTiles(const GpuScene& scene, const glm::mat4& lightViewProjection) const;

    uint32_t size_;
    vk::GpuImage map_;
    vk::GpuImage staticMap_;           // what never moves, when something does
    uint64_t staticVersion_ = 0;       // GpuScene::staticVersion() the static map holds; 0: none
    uint64_t copiedVersion_ = 0;       // the static map version the working map was last filled from
    glm::mat4 staticLight_{0.0f};      // the sun's projection the static map was drawn with
    std::vector<uint8_t> lastDynamicTiles_; // tiles the moving casters covered last time
    bool dirty_ = true;
};

} // namespace sw::render
