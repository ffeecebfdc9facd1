// The sun's shadow map. A scene where nothing moves renders it once. Once something
// moves (a character, a pickup), what never moves is rendered once into a cached map;
// each frame that needs new shadows copies the cache and draws only the moving casters.
#include "scene_renderer.hpp"

#include "barrier.hpp"
#include "commands.hpp"

namespace sw::render {
namespace {

const vk::ImageState kSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
const vk::ImageState kCopySource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_TRANSFER_READ_BIT};
const vk::ImageState kCopyTarget{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_TRANSFER_WRITE_BIT};

// Copies restore the cached map tile by tile: only where a moving caster's shadow was
// last frame or is now. Tiles keep the copy regions disjoint, as vkCmdCopyImage requires.
constexpr uint32_t kShadowTile = 64;

} // namespace

std::vector<uint8_t> SceneRenderer::dynamicShadowTiles(const glm::mat4& lightViewProjection) const {
    const uint32_t tiles = (options_.shadowMapSize + kShadowTile - 1) / kShadowTile;
    std::vector<uint8_t> marked(size_t{tiles} * tiles, 0);
    const float size = static_cast<float>(options_.shadowMapSize);
    for (const Draw& draw : gpuScene_.draws()) {
        if (!draw.dynamic || !boxInFrustum(lightViewProjection, draw.worldBounds)) continue;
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

void SceneRenderer::recordCasters(VkCommandBuffer cmd, const vk::GpuImage& target, bool clear, Casters casters,
                                  const gpu::FrameUniforms& uniforms, VkDescriptorSet frameSet) {
    const auto& device = context_.device();
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {options_.shadowMapSize, options_.shadowMapSize}};
    rendering.layerCount = 1;
    rendering.pDepthAttachment = &depth;
    device.fn().cmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, static_cast<float>(options_.shadowMapSize), static_cast<float>(options_.shadowMapSize), 0, 1};
    const VkRect2D scissor{{0, 0}, {options_.shadowMapSize, options_.shadowMapSize}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    VkPipeline bound = pipelines_.shadow();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound);
    const uint32_t noLights = 0; // the shadow pass reads no light block
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layouts_.pipeline.get(), 0, 1, &frameSet, 1, &noLights);
    boundVertices_ = VK_NULL_HANDLE;
    vkCmdBindIndexBuffer(cmd, gpuScene_.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    for (const Draw& draw : gpuScene_.draws()) {
        if (casters == Casters::Static && draw.dynamic) continue;
        if (casters == Casters::Dynamic && !draw.dynamic) continue;
        if (!boxInFrustum(uniforms.lightViewProjection, draw.worldBounds)) continue;
        const VkPipeline pipeline = pipelines_.shadow(draw.swayAmplitude > 0.0f);
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        drawMesh(cmd, draw, false);
        stats_.shadowDraws++;
    }
    device.fn().cmdEndRendering(cmd);
}

void SceneRenderer::recordShadowPass(VkCommandBuffer cmd, const gpu::FrameUniforms& uniforms, VkDescriptorSet frameSet) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "shadow pass");
    // The previous frame sampled the map in its lit pass: wait for that before overwriting it.
    const vk::ImageState previousUse{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE};
    if (!gpuScene_.hasDynamicDraws()) {
        vk::imageBarrier(device, cmd, shadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, previousUse, vk::kDepthAttachmentTested);
        recordCasters(cmd, shadowMap_, true, Casters::All, uniforms, frameSet);
        vk::imageBarrier(device, cmd, shadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, vk::kDepthAttachmentTested, kSampled);
        return;
    }
    if (staticShadowVersion_ != gpuScene_.staticVersion()) {
        if (!staticShadowMap_.get()) {
            vk::ImageDesc desc = shadowMap_.desc();
            desc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
            staticShadowMap_ = vk::GpuImage(device, context_.allocator(), desc, "static casters' shadow map");
        }
        // Its last use was a copy into the working map, in an earlier frame.
        vk::imageBarrier(device, cmd, staticShadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                         {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE}, vk::kDepthAttachmentTested);
        recordCasters(cmd, staticShadowMap_, true, Casters::Static, uniforms, frameSet);
        vk::imageBarrier(device, cmd, staticShadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, vk::kDepthAttachmentTested, kCopySource);
        staticShadowVersion_ = gpuScene_.staticVersion();
    } else {
        stats_.staticShadowsReused = true;
        // Earlier frames' copies read it too: reading again needs no barrier.
    }
    // A fresh cache is copied whole; after that, only the tiles moving casters touched
    // last frame (to erase their old shadows) or touch now.
    std::vector<uint8_t> tiles = dynamicShadowTiles(uniforms.lightViewProjection);
    const bool whole = copiedShadowVersion_ != staticShadowVersion_ || lastDynamicTiles_.size() != tiles.size();
    const uint32_t perRow = (options_.shadowMapSize + kShadowTile - 1) / kShadowTile;
    std::vector<VkImageCopy> regions;
    for (uint32_t t = 0; t < tiles.size(); ++t) {
        if (!whole && !tiles[t] && !lastDynamicTiles_[t]) continue;
        VkImageCopy region{};
        region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        const uint32_t x = (t % perRow) * kShadowTile, y = (t / perRow) * kShadowTile;
        region.srcOffset = region.dstOffset = {int32_t(x), int32_t(y), 0};
        region.extent = {std::min(kShadowTile, options_.shadowMapSize - x), std::min(kShadowTile, options_.shadowMapSize - y), 1};
        regions.push_back(region);
    }
    if (whole) {
        regions.assign(1, VkImageCopy{});
        regions[0].srcSubresource = regions[0].dstSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        regions[0].extent = {options_.shadowMapSize, options_.shadowMapSize, 1};
    }
    stats_.shadowTilesCopied = whole ? uint32_t(tiles.size()) : uint32_t(regions.size());
    // The working map keeps its contents between frames (it is only written here), so a
    // partial copy must not discard them: its old layout is the one it was left in.
    const vk::ImageState previous{whole ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE};
    vk::imageBarrier(device, cmd, shadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, previous, kCopyTarget);
    if (!regions.empty())
        vkCmdCopyImage(cmd, staticShadowMap_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, shadowMap_.get(),
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, static_cast<uint32_t>(regions.size()), regions.data());
    copiedShadowVersion_ = staticShadowVersion_;
    lastDynamicTiles_ = std::move(tiles);
    vk::imageBarrier(device, cmd, shadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, kCopyTarget, vk::kDepthAttachmentTested);
    recordCasters(cmd, shadowMap_, false, Casters::Dynamic, uniforms, frameSet);
    vk::imageBarrier(device, cmd, shadowMap_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, vk::kDepthAttachmentTested, kSampled);
}

} // namespace sw::render
