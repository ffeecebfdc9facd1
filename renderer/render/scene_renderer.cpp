#include "scene_renderer.hpp"

#include "sampler.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "falloff_ramp.hpp"
#include "light_sets.hpp"
#include "light_volume.hpp"
#include "normalization_cube.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace sw::render {
namespace {

// The scene depth as the lit pass leaves it, and as the transparent pass does.
constexpr vk::ImageState kDepthWritten{VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
// Reads only: what follows need wait for them but has nothing to make visible.
constexpr vk::ImageState kDepthReadOnly{VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
                                        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                            VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                        VK_ACCESS_2_NONE};

// The first depth format that can be both rendered and sampled with a compare; linear
// filtering only where the format supports it (lavapipe 22.3 crashes when it is assumed).
VkFormat pickDepthFormat(const vk::Device& device, VkFormatFeatureFlags needs) {
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM, VK_FORMAT_X8_D24_UNORM_PACK32})
        if (device.supportsFormat(format, needs)) return format;
    throw std::runtime_error(std::string(device.properties().deviceName) + ": no usable depth format");
}

// Only the variants the scene's draws use are compiled.
std::set<LitVariant> usedLitVariants(const GpuScene& scene) {
    std::set<LitVariant> used;
    for (const Draw& draw : scene.draws()) used.insert({draw.features, draw.doubleSided});
    return used;
}

} // namespace

SceneRenderer::SceneRenderer(vk::Context& context, ShaderLibrary& shaders, const scene::Scene& scene,
                             const RendererOptions& options)
    : context_(context), scene_(scene), options_(options),
      formats_{VK_FORMAT_R8G8B8A8_SRGB,
               // Sampled too: the edge post effect reads the scene's depth.
               pickDepthFormat(context.device(), VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
               pickDepthFormat(context.device(),
                               VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)},
      layouts_(context.device()), gpuScene_(context, layouts_, scene, options.framesInFlight),
      pipelines_(context, shaders, layouts_, formats_, options.tier, usedLitVariants(gpuScene_)) {
    const auto& device = context.device();
    if (!device.supportsFormat(formats_.color, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
        throw std::runtime_error(std::string(device.properties().deviceName) + ": R8G8B8A8_SRGB cannot be rendered");
    if (options.edges) edgePass_ = std::make_unique<EdgePass>(context, shaders, options.tier, formats_.color);
    if (options.glow && tierHasGlow(options.tier))
        glowPass_ = std::make_unique<GlowPass>(context, shaders, options.tier, formats_.color);
    createTargets();
    shadowSampler_ = vk::createShadowCompareSampler(device, formats_.shadow, "shadow compare sampler");
    normalizationCube_ = createNormalizationCube(context, 32);
    lightVolume_ = createLightVolume(context);
    falloffRamp_ = createFalloffRamp(context);
    cubeSampler_ = createSampler(device, scene::Sampler{scene::Filter::Linear, scene::Filter::Linear, scene::Filter::Nearest,
                                                        false, scene::Wrap::ClampToEdge, scene::Wrap::ClampToEdge},
                                 0.0f, "cube map and light volume sampler");
    createFrameResources();
}

void SceneRenderer::createTargets() {
    const auto& device = context_.device();
    vk::ImageDesc color;
    color.format = formats_.color;
    color.width = options_.width;
    color.height = options_.height;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    color_ = vk::GpuImage(device, context_.allocator(), color, "scene colour");
    vk::ImageDesc depth = color;
    depth.format = formats_.depth;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    depth_ = vk::GpuImage(device, context_.allocator(), depth, "scene depth");
    // Unique across renderers too: a pass that outlives one renderer never mistakes the
    // next one's depth for the image it last bound.
    static std::atomic<uint64_t> depthTargetsMade{0};
    depthGeneration_ = ++depthTargetsMade;
    if (!shadowMap_.get()) {
        vk::ImageDesc shadow = depth;
        shadow.format = formats_.shadow;
        shadow.width = shadow.height = options_.shadowMapSize;
        shadow.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        shadowMap_ = vk::GpuImage(device, context_.allocator(), shadow, "sun shadow map");
    }
    if (edgePass_) edgePass_->setSources(color_, depth_, options_.width, options_.height);
    if (glowPass_) glowPass_->setSource(edgePass_ ? edgePass_->output() : color_, options_.width, options_.height);
}

void SceneRenderer::resize(uint32_t width, uint32_t height) {
    options_.width = width;
    options_.height = height;
    createTargets(); // the caller has waited for the frames that used the old ones
}

void SceneRenderer::createFrameResources() {
    const auto& device = context_.device();
    const uint32_t count = options_.framesInFlight;
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, count},
                                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, count},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count * 4}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = count;
    poolInfo.poolSizeCount = 3;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorPool(device.get(), &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
    framePool_ = vk::DescriptorPool(device.get(), pool);
    std::vector<VkDescriptorSetLayout> setLayouts(count, layouts_.frame.get());
    frameSets_.resize(count);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = count;
    alloc.pSetLayouts = setLayouts.data();
    vk::check(vkAllocateDescriptorSets(device.get(), &alloc, frameSets_.data()), "vkAllocateDescriptorSets");
    for (uint32_t i = 0; i < count; ++i) {
        // Frame and light uniforms share one buffer per slot: the frame's block, then one
        // light block per subset of the frame's lights, each at an aligned offset.
        const VkDeviceSize alignment = device.properties().limits.minUniformBufferOffsetAlignment;
        const auto aligned = [&](VkDeviceSize size) { return (size + alignment - 1) / alignment * alignment; };
        lightsOffset_ = aligned(sizeof(gpu::FrameUniforms));
        lightStride_ = aligned(sizeof(gpu::LightUniforms));
        frameUniforms_.emplace_back(device, context_.allocator(), lightsOffset_ + lightStride_ * kLightSubsetCount,
                                    VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::HostUpload,
                                    "frame uniforms " + std::to_string(i));
        const VkDescriptorBufferInfo buffer{frameUniforms_.back().get(), 0, sizeof(gpu::FrameUniforms)};
        const VkDescriptorImageInfo image{shadowSampler_.get(), shadowMap_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorBufferInfo lights{frameUniforms_.back().get(), lightsOffset_, sizeof(gpu::LightUniforms)};
        const VkDescriptorImageInfo cube{cubeSampler_.get(), normalizationCube_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorImageInfo volume{cubeSampler_.get(), lightVolume_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorImageInfo ramp{cubeSampler_.get(), falloffRamp_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet writes[6]{};
        writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, frameSets_[i], 0, 0, 1,
                     VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &buffer, nullptr};
        writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, frameSets_[i], 1, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &image, nullptr, nullptr};
        writes[2] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, frameSets_[i], 2, 0, 1,
                     VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, nullptr, &lights, nullptr};
        writes[3] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, frameSets_[i], 3, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &cube, nullptr, nullptr};
        writes[4] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, frameSets_[i], 4, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &volume, nullptr, nullptr};
        writes[5] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, frameSets_[i], 5, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &ramp, nullptr, nullptr};
        vkUpdateDescriptorSets(device.get(), 6, writes, 0, nullptr);
        device.setName(frameSets_[i], "frame set " + std::to_string(i));
    }
}

void SceneRenderer::setCamera(const glm::mat4& view, float yfov, float znear, float zfar) {
    camera_ = CameraOverride{view, yfov, znear, zfar};
}

void SceneRenderer::record(vk::FrameSlot& slot, uint32_t slotIndex) {
    slotIndex_ = slotIndex;
    gpuScene_.prepareFrame(slotIndex);
    const float aspect = static_cast<float>(options_.width) / static_cast<float>(options_.height);
    const View view = camera_ ? applicationView(camera_->view, camera_->yfov, aspect, camera_->znear, camera_->zfar)
                              : sceneView(scene_, gpuScene_.bounds(), aspect);
    FrameLighting lighting = frameUniforms(scene_, gpuScene_.bounds(), view);
    gpu::FrameUniforms& uniforms = lighting.frame;
    // The time the swaying vertices follow: the application's, or 60 Hz per recorded frame.
    uniforms.cameraPosition.w = static_cast<float>(time_ ? *time_ : static_cast<double>(framesRecorded_) / 60.0);
    ++framesRecorded_;
    if (gpuScene_.hasSwayingDraws()) shadowsDirty_ = true; // their shadows swing too
    // zw: one texel of the blood atlas, for the film's gradient (blood_gloss.frag).
    uniforms.shadowParams = glm::vec4(0.0015f, 1.0f / static_cast<float>(options_.shadowMapSize), bloodTexel_.x, bloodTexel_.y);
    const vk::GpuBuffer& buffer = frameUniforms_[slotIndex];
    std::memcpy(buffer.mapped(), &uniforms, sizeof uniforms);
    const auto subsets = lightSubsets(lighting.lights);
    for (uint32_t mask = 0; mask < kLightSubsetCount; ++mask)
        std::memcpy(static_cast<char*>(buffer.mapped()) + lightsOffset_ + lightStride_ * mask, &subsets[mask],
                    sizeof subsets[mask]);
    buffer.flush(context_.device());

    stats_ = {};
    const VkDescriptorSet frameSet = frameSets_[slotIndex];
    if (hooks_.beforePasses) {
        slot.timer->begin(slot.cmd, "simulate");
        hooks_.beforePasses(slot.cmd, view);
        slot.timer->end(slot.cmd);
    }
    if (shadowsDirty_) {
        slot.timer->begin(slot.cmd, "shadow");
        recordShadowPass(slot.cmd, uniforms, frameSet);
        slot.timer->end(slot.cmd);
        stats_.shadowPassRun = true;
        shadowsDirty_ = false;
    }
    slot.timer->begin(slot.cmd, "lit");
    recordLitPass(slot.cmd, lighting, view, frameSet);
    slot.timer->end(slot.cmd);
    if (transparentPassNeeded()) {
        slot.timer->begin(slot.cmd, "transparent");
        recordTransparentPass(slot.cmd, view);
        slot.timer->end(slot.cmd);
        stats_.transparentPassRun = true;
    }
    if (edgePass_ || glowPass_) {
        slot.timer->begin(slot.cmd, "post");
        if (edgePass_) {
            edgePass_->record(slot.cmd, color_, depth_, transparentPassNeeded() ? kDepthReadOnly : kDepthWritten);
            stats_.postPasses++;
        }
        if (glowPass_) {
            glowPass_->record(slot.cmd, edgePass_ ? edgePass_->output() : color_);
            stats_.postPasses++;
        }
        slot.timer->end(slot.cmd);
    }
    if (hooks_.overlay) {
        slot.timer->begin(slot.cmd, "overlay");
        recordOverlayPass(slot.cmd, slotIndex);
        slot.timer->end(slot.cmd);
    }
    vk::imageBarrier(context_.device(), slot.cmd, colorTarget().get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                     {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT});
}

void SceneRenderer::beginTargetPass(VkCommandBuffer cmd, VkImageView colorView, VkAttachmentLoadOp colorLoad,
                                    const VkRenderingAttachmentInfo* depth) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = colorView;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = colorLoad;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0.020f, 0.024f, 0.030f, 1.0f}}; // the background, where nothing is drawn
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = fullTarget();
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = depth;
    context_.device().fn().cmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, static_cast<float>(options_.width), static_cast<float>(options_.height), 0, 1};
    const VkRect2D scissor = fullTarget();
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void SceneRenderer::recordOverlayPass(VkCommandBuffer cmd, uint32_t slotIndex) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "overlay pass");
    // The lit pass's colour writes before the overlay blends over them.
    vk::imageBarrier(device, cmd, colorTarget().get(), VK_IMAGE_ASPECT_COLOR_BIT, vk::kColorAttachmentBlended, vk::kColorAttachmentBlended);
    beginTargetPass(cmd, colorTarget().view(), VK_ATTACHMENT_LOAD_OP_LOAD, nullptr);
    hooks_.overlay(cmd, slotIndex, {options_.width, options_.height});
    device.fn().cmdEndRendering(cmd);
}

void SceneRenderer::setBloodField(ShaderLibrary& shaders, const vk::GpuImage& display) {
    bloodFilm_ = std::make_unique<BloodFilmPass>(context_, shaders, options_.tier, layouts_, formats_, display.view());
    bloodTexel_ = {1.0f / static_cast<float>(display.desc().width), 1.0f / static_cast<float>(display.desc().height)};
}

void SceneRenderer::setBloodRegions(std::vector<scene::Bounds> regions) { bloodRegions_ = std::move(regions); }


// After every lighting pass: the stain multiplies what they added up, the gloss adds on top.
// With regions, only the receivers the regions in view touch, scissored to the rectangle
// around those regions' projections: one pass over each pixel, so no stain darkens twice.
void SceneRenderer::recordBloodFilm(VkCommandBuffer cmd, const std::vector<const Draw*>& visible,
                                    const glm::mat4& viewProjection) {
    std::vector<scene::Bounds> inView;
    if (bloodRegions_)
        for (const scene::Bounds& region : *bloodRegions_)
            if (boxInFrustum(viewProjection, region)) inView.push_back(region);
    if (bloodRegions_ && inView.empty()) return;
    std::vector<const Draw*> receivers;
    for (const Draw* draw : visible) {
        if (!draw->bloodReceiver) continue;
        const bool touched = !bloodRegions_ || std::any_of(inView.begin(), inView.end(), [&](const scene::Bounds& region) {
                                 return scene::overlaps(draw->worldBounds, region);
                             });
        if (touched) receivers.push_back(draw);
    }
    if (receivers.empty()) return;
    if (bloodRegions_) {
        int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
        for (const scene::Bounds& region : inView) {
            const PixelRect rect = screenRect(viewProjection, region, options_.width, options_.height);
            if (rect.width == 0 || rect.height == 0) continue;
            x0 = std::min(x0, rect.x);
            y0 = std::min(y0, rect.y);
            x1 = std::max(x1, rect.x + static_cast<int32_t>(rect.width));
            y1 = std::max(y1, rect.y + static_cast<int32_t>(rect.height));
        }
        if (x0 >= x1 || y0 >= y1) return;
        const VkRect2D scissor{{x0, y0}, {static_cast<uint32_t>(x1 - x0), static_cast<uint32_t>(y1 - y0)}};
        vkCmdSetScissor(cmd, 0, 1, &scissor);
    }
    vk::DebugLabel label(context_.device(), cmd, "blood film");
    bloodFilm_->bindStain(cmd);
    for (const Draw* draw : receivers) drawMesh(cmd, *draw, false);
    stats_.bloodFilmDraws += static_cast<uint32_t>(receivers.size());
    if (!bloodFilm_->hasGloss()) return;
    bloodFilm_->bindGloss(cmd);
    for (const Draw* draw : receivers) drawMesh(cmd, *draw, false);
    stats_.bloodFilmDraws += static_cast<uint32_t>(receivers.size());
}

void SceneRenderer::drawMesh(VkCommandBuffer cmd, const Draw& draw, bool bindMaterial, uint32_t lightIndex) {
    gpu::DrawConstants constants{};
    constants.model = draw.world;
    const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(draw.world)));
    for (int c = 0; c < 3; ++c) constants.normalColumns[c] = glm::vec4(normal[c], 0.0f);
    constants.lightIndex = glm::vec4(static_cast<float>(lightIndex), draw.swayAmplitude, 0.0f, 0.0f);
    vkCmdPushConstants(cmd, layouts_.pipeline.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof constants, &constants);
    if (bindMaterial) {
        const VkDescriptorSet set = gpuScene_.materialSet(draw.material);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layouts_.pipeline.get(), 1, 1, &set, 0, nullptr);
    }
    // Static draws share the scene's vertex buffer; skinned ones read this frame's dynamic one.
    const VkBuffer vertices = gpuScene_.vertexBufferFor(draw, slotIndex_);
    if (vertices != boundVertices_) {
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
        boundVertices_ = vertices;
    }
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, gpuScene_.vertexOffsetFor(draw), 0);
}

std::vector<const Draw*> SceneRenderer::visibleFrontToBack(const glm::mat4& viewProjection, const glm::vec3& eye) {
    std::vector<const Draw*> visible;
    for (const Draw& draw : gpuScene_.draws()) {
        if (boxInFrustum(viewProjection, draw.worldBounds)) visible.push_back(&draw);
        else stats_.drawsCulled++;
    }
    // Nearest first, so the depth test rejects hidden fragments before they are shaded
    // (lavapipe tests depth early for shaders that neither discard nor write depth).
    const auto distance2 = [&](const Draw* draw) {
        const glm::vec3 nearest = glm::clamp(eye, draw->worldBounds.min, draw->worldBounds.max);
        return glm::dot(nearest - eye, nearest - eye);
    };
    std::stable_sort(visible.begin(), visible.end(),
                     [&](const Draw* a, const Draw* b) { return distance2(a) < distance2(b); });
    return visible;
}

void SceneRenderer::recordLitPass(VkCommandBuffer cmd, const FrameLighting& lighting, const View& view,
                                  VkDescriptorSet frameSet) {
    const gpu::FrameUniforms& uniforms = lighting.frame;
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "lit pass");
    // Colour was last read by the previous frame's copy or blit (or its post effect); depth
    // was last written by its lit pass (and read by its post effect).
    vk::imageBarrier(device, cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_NONE},
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    const vk::ImageState& depthAttachment = vk::kDepthAttachmentTested;
    vk::imageBarrier(device, cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                     {VK_IMAGE_LAYOUT_UNDEFINED, depthAttachment.stage | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
                     depthAttachment);

    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = depth_.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = edgePass_ || transparentPassNeeded() ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    beginTargetPass(cmd, color_.view(), VK_ATTACHMENT_LOAD_OP_CLEAR, &depth);
    const VkRect2D scissor = fullTarget();
    boundVertices_ = VK_NULL_HANDLE;
    vkCmdBindIndexBuffer(cmd, gpuScene_.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    VkPipeline bound = VK_NULL_HANDLE;
    uint32_t boundLights = ~0u;
    const auto bindLights = [&](uint32_t mask) {
        if (mask == boundLights) return;
        const auto offset = static_cast<uint32_t>(lightStride_ * mask);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layouts_.pipeline.get(), 0, 1, &frameSet, 1, &offset);
        boundLights = mask;
    };
    const std::vector<const Draw*> visible = visibleFrontToBack(uniforms.viewProjection, view.position);
    // The lights that reach each visible draw, for the lit pass and ps1.1's light passes.
    // ps2.0 lights the first of them per pixel and the rest per vertex: it takes the
    // lights of the draw's whole surface, so that choice does not change between the
    // cells of one wall. Elsewhere a light a cell's mask leaves out adds nothing there.
    std::vector<uint32_t> drawLightMasks(visible.size());
    for (size_t i = 0; i < visible.size(); ++i)
        drawLightMasks[i] = lightMaskFor(lighting.lights, options_.tier == tiers::Tier::PS20 ? visible[i]->surfaceWorldBounds
                                                                                          : visible[i]->worldBounds);
    const uint32_t spots = spotLightsMask(lighting.lights);
    for (size_t i = 0; i < visible.size(); ++i) {
        const Draw* draw = visible[i];
        const uint32_t lights = drawLightMasks[i];
        const auto lightCount = static_cast<uint32_t>(std::popcount(lights));
        const VkPipeline pipeline = pipelines_.lit({draw->features, draw->doubleSided, lightCount, (lights & spots) != 0});
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        bindLights(lights);
        stats_.drawLights += lightCount;
        drawMesh(cmd, *draw, true);
        stats_.drawsSubmitted++;
    }
    // The additive passes of tiers that light in more than one pass (ps1.1's highlight).
    for (const Draw* draw : visible) {
        const VkPipeline pipeline = (draw->features & kNormalMap)
                                        ? pipelines_.specularPass(draw->doubleSided, (draw->features & kVertexSway) != 0)
                                        : VK_NULL_HANDLE;
        if (!pipeline) continue;
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        drawMesh(cmd, *draw, true);
        stats_.drawsSubmitted++;
    }
    // Tiers that add each point light in a pass of its own (ps1.1): only the draws the
    // light reaches.
    // Their vertex shader indexes the frame's own list.
    const uint32_t lightCount =
        options_.tier == tiers::Tier::PS11 ? static_cast<uint32_t>(lighting.lights.lightCount.y) : 0u;
    if (lightCount > 0) bindLights(allLightsMask(lighting.lights));
    for (uint32_t light = 0; light < lightCount; ++light) {
        const gpu::PointLight& point = lighting.lights.pointLights[light];
        const glm::vec3 center(point.positionRange);
        const float radius = lightReach(point);
        // A light whose reach is off screen costs no pass at all.
        if (!boxInFrustum(uniforms.viewProjection, {center - glm::vec3(radius), center + glm::vec3(radius)})) continue;
        stats_.lightPasses++;
        // The light adds nothing outside the projection of its reach (a light scissor).
        const PixelRect rect = screenRect(uniforms.viewProjection, {center - glm::vec3(radius), center + glm::vec3(radius)},
                                          options_.width, options_.height);
        const VkRect2D lightScissor{{rect.x, rect.y}, {rect.width, rect.height}};
        vkCmdSetScissor(cmd, 0, 1, &lightScissor);
        stats_.lightPassPixels += rect.width * rect.height;
        for (size_t i = 0; i < visible.size(); ++i) {
            const Draw* draw = visible[i];
            const VkPipeline pipeline = pipelines_.lightPass({draw->features, draw->doubleSided});
            if (!pipeline || !(drawLightMasks[i] & (1u << light))) continue;
            if (pipeline != bound) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                bound = pipeline;
            }
            drawMesh(cmd, *draw, true, light);
            stats_.drawsSubmitted++;
        }
    }
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    if (bloodFilm_) recordBloodFilm(cmd, visible, uniforms.viewProjection);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    if (hooks_.transparent && !transparentPassNeeded()) hooks_.transparent(cmd, view, SceneDepth{});
    device.fn().cmdEndRendering(cmd);
}

// The blended draws that read the scene's depth: the lit pass's depth goes read-only, so
// the same image is the depth test's attachment and the draws' texture at once.
void SceneRenderer::recordTransparentPass(VkCommandBuffer cmd, const View& view) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "transparent pass");
    vk::imageBarrier(device, cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, vk::kColorAttachmentBlended, vk::kColorAttachmentBlended);
    vk::imageBarrier(device, cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, kDepthWritten,
                     {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, kDepthReadOnly.stage,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = depth_.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE; // read only: the edge pass still finds it intact
    beginTargetPass(cmd, color_.view(), VK_ATTACHMENT_LOAD_OP_LOAD, &depth);
    hooks_.transparent(cmd, view, SceneDepth{depth_.view(), {options_.width, options_.height}, depthGeneration_});
    device.fn().cmdEndRendering(cmd);
}

} // namespace sw::render
