#include "lighting_strategy.hpp"

#include "light_sets.hpp"

#include <algorithm>

namespace sw::render {
namespace {

// ps1.1's multipass lighting adds a pass per point light it lights per pixel; on a CPU
// rasteriser each costs about a frame's fill, so only the nearest gets one and the others
// are lit per vertex (a quality/cost choice).
constexpr uint32_t kLightsInPassesPs11 = 1;

// Every light is summed in the lit pass's own shader.
class SinglePassLighting : public LightingStrategy {
public:
    uint32_t lightsInPasses(uint32_t) const override { return 0; }
    void recordExtraPasses(LitRecording&) const override {}
};

class MultipassLighting : public LightingStrategy {
public:
    uint32_t lightsInPasses(uint32_t pointLights) const override { return std::min(pointLights, kLightsInPassesPs11); }
    void recordExtraPasses(LitRecording& lit) const override {
        recordHighlights(lit);
        recordLightPasses(lit);
    }

private:
    static void bindPipeline(LitRecording& lit, VkPipeline pipeline) {
        if (pipeline == lit.bound) return;
        vkCmdBindPipeline(lit.draws.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        lit.bound = pipeline;
    }

    // The highlight, added over each normal-mapped draw.
    static void recordHighlights(LitRecording& lit) {
        for (const Draw* draw : lit.visible) {
            const VkPipeline pipeline = (draw->features & kNormalMap) ? lit.scene.pipelines.specularPass(
                                                                            draw->doubleSided, (draw->features & kVertexSway) != 0)
                                                                      : VK_NULL_HANDLE;
            if (!pipeline) continue;
            bindPipeline(lit, pipeline);
            lit.draws.draw(*draw, true);
            lit.stats.drawsSubmitted++;
        }
    }

    // A pass per light lit per pixel, over only the draws it reaches, scissored to where
    // its reach projects; a light whose reach is off screen costs no pass at all. Their
    // vertex shader indexes the frame's own list.
    static void recordLightPasses(LitRecording& lit) {
        const auto lightCount = static_cast<uint32_t>(lit.lighting.lights.lightCount.y);
        const glm::mat4& viewProjection = lit.lighting.frame.viewProjection;
        if (lightCount > 0) lit.bindLights(allLightsMask(lit.lighting.lights));
        for (uint32_t light = 0; light < lightCount; ++light) {
            const gpu::PointLight& point = lit.lighting.lights.pointLights[light];
            const glm::vec3 center(point.positionRange);
            const float radius = lightReach(point);
            const scene::Bounds reach{center - glm::vec3(radius), center + glm::vec3(radius)};
            if (!boxInFrustum(viewProjection, reach)) continue;
            lit.stats.lightPasses++;
            const PixelRect rect = screenRect(viewProjection, reach, lit.extent.width, lit.extent.height);
            const VkRect2D scissor{{rect.x, rect.y}, {rect.width, rect.height}};
            vkCmdSetScissor(lit.draws.cmd(), 0, 1, &scissor);
            lit.stats.lightPassPixels += rect.width * rect.height;
            for (size_t i = 0; i < lit.visible.size(); ++i) {
                const Draw* draw = lit.visible[i];
                const VkPipeline pipeline = lit.scene.pipelines.lightPass({draw->features, draw->doubleSided});
                if (!pipeline || !(lit.lightMasks[i] & (1u << light))) continue;
                bindPipeline(lit, pipeline);
                lit.draws.draw(*draw, true, light);
                lit.stats.drawsSubmitted++;
            }
        }
        const VkRect2D full{{0, 0}, lit.extent};
        vkCmdSetScissor(lit.draws.cmd(), 0, 1, &full);
    }
};

} // namespace

std::unique_ptr<LightingStrategy> lightingStrategyFor(tiers::Tier tier, Ps11Lighting ps11Lighting) {
    if (litInSeveralPasses(tier, ps11Lighting)) return std::make_unique<MultipassLighting>();
    return std::make_unique<SinglePassLighting>();
}

} // namespace sw::render
