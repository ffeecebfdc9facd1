#include "lit_pass.hpp"

#include "light_sets.hpp"
#include "variant_key.hpp"

#include <bit>

namespace sw::render {

void LitPass::declare(FrameState& frame, const ScenePassContext& scene) {
    graph::GraphBuilder& graph = frame.graph;
    graph::PassBuilder pass = graph.addPass("lit", graph::PassKind::Graphics);
    // With a raw view where the post chain's edge taps read its bytes without the sRGB decode.
    graph::ImageInfo color = frame.sceneImage(scene.formats.color);
    color.rawView = frame.rawSceneColour;
    frame.color = pass.color(graph.createImage("scene colour", color), graph::Load::Clear, kBackground);
    frame.depth = pass.depth(graph.createImage("scene depth", frame.sceneImage(scene.formats.depth)), graph::Load::Clear, 1.0f);
    pass.sample(frame.shadowMap);
    // The lights that reach each visible draw. Where the tier lights the first of them per
    // pixel and the rest per vertex (ps2.0, ps1.1 in one pass), it takes the lights of the
    // draw's whole surface, so that choice does not change between the cells of one wall.
    // Elsewhere a light a cell's mask leaves out adds nothing there.
    const bool perSurface = pointLightSlots(scene.tier, 0, ps11Multipass_) == 1;
    std::vector<uint32_t> masks(frame.visible.size());
    for (size_t i = 0; i < frame.visible.size(); ++i)
        masks[i] = lightMaskFor(frame.lighting.lights,
                                perSurface ? frame.visible[i]->surfaceWorldBounds : frame.visible[i]->worldBounds);
    FrameStatistics* stats = &frame.stats;
    pass.record([this, &scene, visible = frame.visible, masks = std::move(masks), lighting = frame.lighting, stats,
                 extent = frame.extent](graph::PassContext& context) {
        const VkCommandBuffer cmd = context.cmd();
        const VkPipelineLayout layout = scene.layouts.pipeline.get();
        DrawRecorder draws(scene.scene, layout, cmd, context.frameSlot());
        VkPipeline bound = VK_NULL_HANDLE;
        uint32_t boundLights = ~0u;
        const std::function<void(uint32_t)> bindLights = [&](uint32_t mask) {
            if (mask == boundLights) return;
            scene.uniforms.bind(cmd, layout, context.frameSlot(), mask);
            boundLights = mask;
        };
        const uint32_t spots = spotLightsMask(lighting.lights);
        for (size_t i = 0; i < visible.size(); ++i) {
            const Draw* draw = visible[i];
            const auto lightCount = static_cast<uint32_t>(std::popcount(masks[i]));
            const VkPipeline pipeline = scene.pipelines.lit({draw->features, draw->doubleSided, lightCount, (masks[i] & spots) != 0});
            if (pipeline != bound) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                bound = pipeline;
            }
            bindLights(masks[i]);
            // The ramp and unlit shaders read no point light, whatever is bound.
            if (!(draw->features & (kRampShading | kUnlitShading))) stats->drawLights += lightCount;
            draws.draw(*draw, true);
            stats->drawsSubmitted++;
        }
        LitRecording lit{scene, draws, visible, masks, lighting, extent, *stats, bound, bindLights};
        lighting_->recordExtraPasses(lit);
    });
}

} // namespace sw::render
