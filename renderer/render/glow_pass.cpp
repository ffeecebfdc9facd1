#include "glow_pass.hpp"

#include "barrier.hpp"
#include "graphics_pipeline.hpp"
#include "sampler.hpp"

#include <algorithm>

namespace sw::render {
namespace {

struct GlowPush {
    float step[4];   // xy: the uv distance between blur taps
    float params[4]; // x threshold, y strength
};

constexpr const char* kFragments[] = {"post_glow_bright.frag", "post_glow_blur.frag", "post_glow_blur.frag",
                                      "post_glow_combine.frag"};
constexpr const char* kNames[] = {"glow bright pass", "glow blur across", "glow blur down", "glow combine"};

const vk::ImageState kSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
const vk::ImageState kWritten{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
// An image last sampled by a pass of this or the previous frame, about to be overwritten.
const vk::ImageState kDiscardAfterReads{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE};

} // namespace

bool tierHasGlow(tiers::Tier tier) { return tier != tiers::Tier::PS11; }

GlowPass::GlowPass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat)
    : context_(context), colorFormat_(colorFormat), triangle_(context) {
    const auto& device = context.device();
    sampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "glow sampler"); // bilinear: the downsample averages
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(GlowPush)};
    const VkDescriptorSetLayoutBinding two[] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const VkShaderModule vertex = shaders.get({"post_fullscreen.vert", shader::Stage::Vertex, {}, tier}).module.get();
    const VkVertexInputBindingDescription binding = FullScreenTriangle::binding();
    const VkVertexInputAttributeDescription attribute = FullScreenTriangle::attribute();
    for (int s = 0; s < kSteps; ++s) {
        // The combine pass reads the frame and the glow; the others one image.
        sets_[s] = vk::SingleSet(device, {two, s == Combine ? 2u : 1u}, range, kNames[s]);
        vk::GraphicsPipelineDesc desc;
        desc.layout = sets_[s].pipelineLayout.get();
        desc.vertex = vertex;
        desc.fragment = shaders.get({kFragments[s], shader::Stage::Fragment, {}, tier}).module.get();
        desc.bindings = {&binding, 1};
        desc.attributes = {&attribute, 1};
        desc.cull = VK_CULL_MODE_NONE;
        desc.depthTest = desc.depthWrite = false;
        desc.color = colorFormat;
        desc.name = kNames[s];
        pipelines_[s] = vk::createGraphicsPipeline(context, desc);
    }
}

void GlowPass::setSource(const vk::GpuImage& source, uint32_t width, uint32_t height) {
    const auto& device = context_.device();
    vk::ImageDesc desc;
    desc.format = colorFormat_;
    desc.width = std::max(1u, width / 2);
    desc.height = std::max(1u, height / 2);
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    half_ = vk::GpuImage(device, context_.allocator(), desc, "glow at half resolution");
    halfBlurred_ = vk::GpuImage(device, context_.allocator(), desc, "glow blurred across");
    desc.width = width;
    desc.height = height;
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    output_ = vk::GpuImage(device, context_.allocator(), desc, "scene colour with glow");
    const auto write = [&](Step s, uint32_t bindingIndex, const vk::GpuImage& image) {
        const VkDescriptorImageInfo info{sampler_.get(), image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, sets_[s].set, bindingIndex, 0, 1,
                                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &info, nullptr, nullptr};
        vkUpdateDescriptorSets(device.get(), 1, &w, 0, nullptr);
    };
    write(Bright, 0, source);
    write(BlurAcross, 0, half_);
    write(BlurDown, 0, halfBlurred_);
    write(Combine, 0, source);
    write(Combine, 1, half_);
}

void GlowPass::step(VkCommandBuffer cmd, Step which, const vk::GpuImage& target, float stepX, float stepY) {
    const GlowPush push{{stepX, stepY, 0.0f, 0.0f}, {kGlowSettings.threshold, kGlowSettings.strength, 0.0f, 0.0f}};
    triangle_.draw(cmd, target, pipelines_[which].get(), sets_[which].pipelineLayout.get(), sets_[which].set,
                   std::as_bytes(std::span(&push, 1)));
}

void GlowPass::record(VkCommandBuffer cmd, const vk::GpuImage& source) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "glow pass");
    const auto barrier = [&](const vk::GpuImage& image, const vk::ImageState& from, const vk::ImageState& to) {
        vk::imageBarrier(device, cmd, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, from, to);
    };
    const float texelX = kGlowSettings.spacing / static_cast<float>(half_.extent().width);
    const float texelY = kGlowSettings.spacing / static_cast<float>(half_.extent().height);
    barrier(source, kWritten, kSampled);
    barrier(half_, kDiscardAfterReads, kWritten); // the previous frame's combine read it
    step(cmd, Bright, half_, 0.0f, 0.0f);
    barrier(half_, kWritten, kSampled);
    barrier(halfBlurred_, kDiscardAfterReads, kWritten);
    step(cmd, BlurAcross, halfBlurred_, texelX, 0.0f);
    barrier(halfBlurred_, kWritten, kSampled);
    barrier(half_, kDiscardAfterReads, kWritten); // the blur across just read it
    step(cmd, BlurDown, half_, 0.0f, texelY);
    barrier(half_, kWritten, kSampled);
    // The output was last read by the previous frame's copy or blit.
    barrier(output_, {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE}, kWritten);
    step(cmd, Combine, output_, 0.0f, 0.0f);
}

} // namespace sw::render
