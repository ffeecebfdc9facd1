#include "shadow_pass.hpp"

#include "draw_recorder.hpp"

#include <algorithm>

namespace sw::render {
namespace {

// Copies restore the cached map tile by tile: only where a moving caster's shadow was
// last frame or is now. Tiles keep the copy regions disjoint, as vkCmdCopyImage requires.
constexpr uint32_t kShadowTile = 64;

graph::ImportedImage kept(vk::GpuImage& image) {
    return {image.get(), image.view(), image.desc().format, image.extent(), &image.history()};
}

} // namespace

ShadowPass::ShadowPass(vk::Context& context, const TargetFormats& formats, uint32_t size) : size_(size) {
    vk::ImageDesc desc;
    desc.format = formats.shadow;
    desc.width = desc.height = size;
    desc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    map_ = vk::GpuImage(context.device(), context.allocator(), desc, "sun shadow map");
    desc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    staticMap_ = vk::GpuImage(context.device(), context.allocator(), desc, "static casters' shadow map");
}

std::vector<uint8_t> ShadowPass::dynamicTiles(const GpuScene& scene, const glm::mat4& lightViewProjection) const {
    const uint32_t tiles = (size_ + kShadowTile - 1) / kShadowTile;
    std::vector<uint8_t> marked(size_t{tiles} * tiles, 0);
    const float size = static_cast<float>(size_);
    for (const Draw& draw : scene.draws()) {
        if (!draw.dynamic || !draw.visible || !boxInFrustum(lightViewProjection, draw.worldBounds)) continue;
        glm::vec2 lo(size), hi(0.0f);
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? draw.worldBounds.max.x : draw.worldBounds.min.x,
                              (corner & 2) ? draw.worldBounds.max.y : draw.worldBounds.min.y,
                              (corner & 4) ? draw.worldBounds.max.z : draw.worldBounds.min.z);
            const glm::vec4 clip = lightViewProjection * glm::vec4(p, 1.0f);
            // The sun's projection is orthographic (w = 1); the viewport maps [-1, 1] to the map.
            const glm::vec2 texel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
            lo = glm::min(lo, texel);
            hi = glm::max(hi, texel);
        }
        const float margin = 2.0f; // rasterisation and bias never reach further than this
        const auto first = glm::clamp(glm::ivec2(glm::floor((lo - margin) / float(kShadowTile))), 0, int(tiles) - 1);
        const auto last = glm::clamp(glm::ivec2(glm::floor((hi + margin) / float(kShadowTile))), 0, int(tiles) - 1);
        for (int y = first.y; y <= last.y; ++y)
            for (int x = first.x; x <= last.x; ++x) marked[size_t(y) * tiles + size_t(x)] = 1;
    }
    return marked;
}

void ShadowPass::declareCasters(FrameState& frame, const ScenePassContext& scene, const char* name,
                                graph::ImageRef& target, graph::Load load, Casters casters) {
    graph::PassBuilder pass = frame.graph.addPass(name, graph::PassKind::Graphics);
    target = pass.depth(target, load, 1.0f);
    const glm::mat4 light = frame.lighting.frame.lightViewProjection;
    FrameStatistics* stats = &frame.stats;
    pass.record([&scene, light, casters, stats](graph::PassContext& context) {
        const VkPipelineLayout layout = scene.layouts.pipeline.get();
        VkPipeline bound = scene.pipelines.shadow();
        vkCmdBindPipeline(context.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, bound);
        scene.uniforms.bind(context.cmd(), layout, context.frameSlot(), 0); // the shadow pass reads no light block
        DrawRecorder draws(scene.scene, layout, context.cmd(), context.frameSlot());
        for (const Draw& draw : scene.scene.draws()) {
            if (!draw.visible) continue;
            if (casters == Casters::Static && draw.dynamic) continue;
            if (casters == Casters::Dynamic && !draw.dynamic) continue;
            if (!boxInFrustum(light, draw.worldBounds)) continue;
            const VkPipeline pipeline = scene.pipelines.shadow(draw.swayAmplitude > 0.0f);
            if (pipeline != bound) {
                vkCmdBindPipeline(context.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                bound = pipeline;
            }
            draws.draw(draw, false);
            stats->shadowDraws++;
        }
    });
}

void ShadowPass::declare(FrameState& frame, const ScenePassContext& scene) {
    graph::GraphBuilder& graph = frame.graph;
    frame.shadowMap = graph.importImage("sun shadow map", kept(map_));
    if (scene.scene.hasSwayingDraws()) dirty_ = true; // their shadows swing too
    if (!dirty_) return;
    dirty_ = false;
    frame.stats.shadowPassRun = true;
    if (!scene.scene.hasDynamicDraws()) {
        declareCasters(frame, scene, "shadow", frame.shadowMap, graph::Load::Clear, Casters::All);
        return;
    }
    const glm::mat4 light = frame.lighting.frame.lightViewProjection;
    graph::ImageRef cache = graph.importImage("static shadow cache", kept(staticMap_));
    if (staticVersion_ != scene.scene.staticVersion() || staticLight_ != light) {
        declareCasters(frame, scene, "shadow cache", cache, graph::Load::Clear, Casters::Static);
        staticVersion_ = scene.scene.staticVersion();
        staticLight_ = light;
        copiedVersion_ = 0;
    } else {
        frame.stats.staticShadowsReused = true;
    }
    // A fresh cache is copied whole; after that, only the tiles moving casters touched
    // last frame (to erase their old shadows) or touch now.
    std::vector<uint8_t> tiles = dynamicTiles(scene.scene, light);
    const bool whole = copiedVersion_ != staticVersion_ || lastDynamicTiles_.size() != tiles.size();
    const uint32_t perRow = (size_ + kShadowTile - 1) / kShadowTile;
    std::vector<VkImageCopy> regions;
    for (uint32_t t = 0; t < tiles.size() && !whole; ++t) {
        if (!tiles[t] && !lastDynamicTiles_[t]) continue;
        VkImageCopy region{};
        region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        const uint32_t x = (t % perRow) * kShadowTile, y = (t / perRow) * kShadowTile;
        region.srcOffset = region.dstOffset = {int32_t(x), int32_t(y), 0};
        region.extent = {std::min(kShadowTile, size_ - x), std::min(kShadowTile, size_ - y), 1};
        regions.push_back(region);
    }
    if (whole) {
        regions.assign(1, VkImageCopy{});
        regions[0].srcSubresource = regions[0].dstSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        regions[0].extent = {size_, size_, 1};
    }
    frame.stats.shadowTilesCopied = whole ? uint32_t(tiles.size()) : uint32_t(regions.size());
    copiedVersion_ = staticVersion_;
    lastDynamicTiles_ = std::move(tiles);

    graph::PassBuilder restore = graph.addPass("shadow restore", graph::PassKind::Transfer);
    restore.read(cache, graph::Use::TransferSource);
    // The working map keeps its contents between frames: a partial copy draws over them.
    frame.shadowMap = restore.write(frame.shadowMap, graph::Use::TransferDestination,
                                    whole ? graph::Load::Discard : graph::Load::Keep);
    const graph::ImageRef from = cache, to = frame.shadowMap;
    restore.record([from, to, regions](graph::PassContext& context) {
        if (regions.empty()) return;
        vkCmdCopyImage(context.cmd(), context.image(from), context.layout(from), context.image(to), context.layout(to),
                       static_cast<uint32_t>(regions.size()), regions.data());
    });
    declareCasters(frame, scene, "shadow", frame.shadowMap, graph::Load::Keep, Casters::Dynamic);
}

} // namespace sw::render
