#include "raster_bench.hpp"

#include "json_line.hpp"

#include "fullscreen.hpp"
#include "gpu_scene.hpp"
#include "mipmaps.hpp"
#include "shader_library.hpp"

#include "barrier.hpp"
#include "commands.hpp"
#include "gpu_timer.hpp"
#include "graphics_pipeline.hpp"
#include "pass_summary.hpp"
#include "sampler.hpp"
#include "single_set.hpp"
#include "upload.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace sw::bench {
namespace {

struct Probe {
    const char* name;
    int shader; // PROBE in shaders/bench/raster_probe.frag
    vk::Blend blend;
    bool srgbTexture = true; // the texture decodes sRGB to linear as it is read
    bool frameTexture = false; // a target-sized texture read texel for texel, as a post pass reads the frame
    VkFilter frameFilter = VK_FILTER_LINEAR;
};

// The rows, floor first: each later row differs from one above it by what it prices.
constexpr Probe kProbes[] = {
    {"constant", 1, vk::Blend::Opaque},        // raster, depth, sRGB store: the floor
    {"constant-added", 1, vk::Blend::Additive}, // + reading and blending the target (a ps1.1 pass)
    {"texture-1", 2, vk::Blend::Opaque},        // + one sRGB texture read, trilinear, magnified
    {"texture-1-unorm", 2, vk::Blend::Opaque, false}, // the same read without the sRGB decode
    {"texture-4", 3, vk::Blend::Opaque},        // + four of them
    {"shadow-compare-1", 4, vk::Blend::Opaque}, // + one filtered depth compare
    {"point-light-1", 5, vk::Blend::Opaque},    // + one ps3.0 point light's Blinn-Phong, no texture
    // A post pass's reads of the frame, at one texel per pixel without mips:
    // (texelFetch takes integers, which no tier has: an unfiltered read is a nearest tap).
    {"frame-bilinear-1", 6, vk::Blend::Opaque, true, true},                 // one bilinear tap at a texel's centre
    {"frame-nearest-1", 6, vk::Blend::Opaque, true, true, VK_FILTER_NEAREST}, // one unfiltered tap
    {"frame-bilinear-4", 7, vk::Blend::Opaque, true, true},                 // four taps between texels (2x2 averages)
    {"frame-nearest-4", 8, vk::Blend::Opaque, true, true, VK_FILTER_NEAREST}, // four unfiltered taps, the neighbours
    {"frame-nearest-4-unorm", 8, vk::Blend::Opaque, false, true, VK_FILTER_NEAREST}, // the same without the sRGB decode
    {"frame-bilinear-4-unorm", 7, vk::Blend::Opaque, false, true},                // four 2x2 averages without it
};

const Probe& probeNamed(const std::string& name) {
    for (const Probe& probe : kProbes)
        if (name == probe.name) return probe;
    throw std::runtime_error("swbench raster: no probe named " + name);
}

constexpr uint32_t kTextureSize = 64;
constexpr uint32_t kShadowSize = 1024;

// A 64x64 texture with detail at every scale (so every mip differs).
vk::GpuImage makeTexture(vk::Context& context, bool srgb) {
    std::vector<uint8_t> rgba(kTextureSize * kTextureSize * 4);
    for (uint32_t y = 0; y < kTextureSize; ++y)
        for (uint32_t x = 0; x < kTextureSize; ++x) {
            uint8_t* p = &rgba[(y * kTextureSize + x) * 4];
            p[0] = static_cast<uint8_t>((x * 37u + y * 11u) & 255u);
            p[1] = static_cast<uint8_t>(((x ^ y) * 4u) & 255u);
            p[2] = static_cast<uint8_t>((x * y) & 255u);
            p[3] = 255;
        }
    const render::MipChain chain = render::buildMipChain(rgba, kTextureSize, kTextureSize, srgb);
    vk::ImageDesc desc;
    desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    desc.width = desc.height = kTextureSize;
    desc.mipLevels = static_cast<uint32_t>(chain.levels.size());
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    vk::GpuImage image(context.device(), context.allocator(), desc, "raster probe texture");
    std::vector<std::span<const std::byte>> levels;
    for (const auto& level : chain.levels) levels.push_back(std::as_bytes(std::span(level)));
    context.uploader().toImage(image, levels);
    context.uploader().flush();
    return image;
}

VkRenderingAttachmentInfo clearedAttachment(VkImageView view, VkImageLayout layout, VkClearValue clear) {
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = view;
    attachment.imageLayout = layout;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.clearValue = clear;
    return attachment;
}

void beginRendering(const vk::Device& device, VkCommandBuffer cmd, VkExtent2D extent, const VkRenderingAttachmentInfo* colour,
                    const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = colour ? 1 : 0;
    rendering.pColorAttachments = colour;
    rendering.pDepthAttachment = depth;
    device.fn().cmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, static_cast<float>(extent.width), static_cast<float>(extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

const vk::ImageState kSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

// A target-sized sRGB texture with a pattern that differs texel to texel.
vk::GpuImage makeFrameTexture(vk::Context& context, VkExtent2D extent, bool srgb) {
    std::vector<uint8_t> rgba(size_t(extent.width) * extent.height * 4);
    for (uint32_t y = 0; y < extent.height; ++y)
        for (uint32_t x = 0; x < extent.width; ++x) {
            uint8_t* p = &rgba[(size_t(y) * extent.width + x) * 4];
            p[0] = static_cast<uint8_t>((x * 7u + y * 3u) & 255u);
            p[1] = static_cast<uint8_t>((x ^ y) & 255u);
            p[2] = static_cast<uint8_t>((x * y) & 255u);
            p[3] = 255;
        }
    vk::ImageDesc desc;
    desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    desc.width = extent.width;
    desc.height = extent.height;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    vk::GpuImage image(context.device(), context.allocator(), desc, "raster probe frame texture");
    const std::vector<std::span<const std::byte>> levels{std::as_bytes(std::span(rgba))};
    context.uploader().toImage(image, levels);
    context.uploader().flush();
    return image;
}

} // namespace

std::vector<RasterSetting> rasterSettings(bool quick) {
    std::vector<RasterSetting> settings;
    for (const Probe& probe : kProbes) {
        RasterSetting setting;
        setting.probe = probe.name;
        if (quick) {
            setting.width = 64;
            setting.height = 48;
            setting.passes = 3;
        }
        settings.push_back(setting);
    }
    return settings;
}

RasterResult runRasterSetting(vk::Context& context, render::ShaderLibrary& shaders, const RasterSetting& setting) {
    const Probe& probe = probeNamed(setting.probe);
    const auto& device = context.device();
    const VkExtent2D extent{setting.width, setting.height};

    vk::ImageDesc colourDesc;
    colourDesc.format = VK_FORMAT_R8G8B8A8_SRGB;
    colourDesc.width = setting.width;
    colourDesc.height = setting.height;
    colourDesc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    vk::GpuImage colour(device, context.allocator(), colourDesc, "raster probe colour");
    vk::ImageDesc depthDesc = colourDesc;
    depthDesc.format = VK_FORMAT_D32_SFLOAT;
    depthDesc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depthDesc.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    vk::GpuImage depth(device, context.allocator(), depthDesc, "raster probe depth");
    vk::ImageDesc shadowDesc = depthDesc;
    shadowDesc.width = shadowDesc.height = kShadowSize;
    shadowDesc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    vk::GpuImage shadow(device, context.allocator(), shadowDesc, "raster probe shadow map");
    const vk::GpuImage texture = probe.frameTexture ? makeFrameTexture(context, extent, probe.srgbTexture) : makeTexture(context, probe.srgbTexture);
    const vk::Sampler textureSampler =
        probe.frameTexture ? vk::createClampedSampler(device, probe.frameFilter, "raster probe frame sampler")
                           : render::createSampler(device, scene::Sampler{}, static_cast<float>(texture.desc().mipLevels),
                                                   "raster probe sampler");
    const vk::Sampler shadowSampler = vk::createShadowCompareSampler(device, shadowDesc.format, "raster probe shadow sampler");

    const VkDescriptorSetLayoutBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const vk::SingleSet set(context, bindings, {VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4}, "raster probe set");
    const VkDescriptorImageInfo images[] = {
        {textureSampler.get(), texture.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {shadowSampler.get(), shadow.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    VkWriteDescriptorSet writes[2]{};
    for (uint32_t i = 0; i < 2; ++i)
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set.set, i, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[i], nullptr, nullptr};
    vkUpdateDescriptorSets(device.get(), 2, writes, 0, nullptr);

    const render::FullScreenTriangle triangle(context);
    const VkVertexInputBindingDescription binding = render::FullScreenTriangle::binding();
    const VkVertexInputAttributeDescription attribute = render::FullScreenTriangle::attribute();
    vk::GraphicsPipelineDesc desc;
    desc.layout = set.pipelineLayout.get();
    const std::vector<shader::Define> defines{{"PROBE", std::to_string(probe.shader)}};
    desc.vertex = shaders.get({"bench/raster_probe.vert", shader::Stage::Vertex, defines, tiers::Tier::PS30}).code();
    desc.fragment = shaders.get({"bench/raster_probe.frag", shader::Stage::Fragment, defines, tiers::Tier::PS30}).code();
    desc.bindings = {&binding, 1};
    desc.attributes = {&attribute, 1};
    desc.cull = VK_CULL_MODE_NONE;
    desc.blend = probe.blend;
    desc.color = colourDesc.format;
    desc.depth = depthDesc.format;
    desc.name = probe.name;
    const vk::StoredPipeline pipeline = vk::createGraphicsPipeline(context, desc);

    vk::GpuTimer timer(device, "raster probe timer");
    vk::OneShotCommands commands(device);
    VkClearValue background{};
    background.color = {{0.02f, 0.024f, 0.03f, 1.0f}};
    VkClearValue far{};
    far.depthStencil = {1.0f, 0};
    const VkRenderingAttachmentInfo colourAttachment =
        clearedAttachment(colour.view(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, background);
    const VkRenderingAttachmentInfo depthAttachment =
        clearedAttachment(depth.view(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far);
    const auto recordPasses = [&](VkCommandBuffer cmd, uint32_t count, bool timed) {
        for (uint32_t pass = 0; pass < count; ++pass) {
            vk::imageBarrier(device, cmd, colour.get(), VK_IMAGE_ASPECT_COLOR_BIT, vk::kColorAttachmentBlended,
                             vk::kColorAttachmentBlended);
            vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, vk::kDepthAttachmentTested,
                             vk::kDepthAttachmentTested);
            if (timed) timer.begin(cmd, probe.name);
            beginRendering(device, cmd, extent, &colourAttachment, &depthAttachment);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, set.pipelineLayout.get(), 0, 1, &set.set, 0,
                                    nullptr);
            triangle.bind(cmd);
            vkCmdDraw(cmd, 3, 1, 0, 0);
            device.fn().cmdEndRendering(cmd);
            if (timed) timer.end(cmd);
        }
    };
    // Set-up and one untimed pass: a CPU device compiles the pipeline's code at its first draw.
    commands.run([&](VkCommandBuffer cmd) {
        vk::imageBarrier(device, cmd, shadow.get(), VK_IMAGE_ASPECT_DEPTH_BIT, {}, vk::kDepthAttachmentTested);
        VkClearValue half{};
        half.depthStencil = {0.5f, 0};
        const VkRenderingAttachmentInfo shadowAttachment =
            clearedAttachment(shadow.view(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, half);
        beginRendering(device, cmd, {kShadowSize, kShadowSize}, nullptr, &shadowAttachment);
        device.fn().cmdEndRendering(cmd);
        vk::imageBarrier(device, cmd, shadow.get(), VK_IMAGE_ASPECT_DEPTH_BIT, vk::kDepthAttachmentTested, kSampled);
        vk::imageBarrier(device, cmd, colour.get(), VK_IMAGE_ASPECT_COLOR_BIT, {}, vk::kColorAttachmentBlended);
        vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, {}, vk::kDepthAttachmentTested);
        recordPasses(cmd, 1, false);
    });
    // Timed by the clock from submission to the fence. lavapipe's timestamps do not bracket
    // a pass's rasterisation (its thread takes them as it hands passes on): they are
    // reported beside, not used.
    const auto start = std::chrono::steady_clock::now();
    commands.run([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        recordPasses(cmd, setting.passes, true);
    });
    const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const vk::FrameSummary summary = vk::summarizeFrames({timer.read()});
    RasterResult result;
    result.msPerPass = wallMs / setting.passes;
    if (!summary.passes.empty()) {
        result.timestampMsPerPass = summary.passes.front().milliseconds;
        result.fragments = summary.passes.front().fragments;
    }
    result.nsPerPixel = result.msPerPass * 1e6 / (static_cast<double>(setting.width) * setting.height);
    return result;
}

std::string rasterJson(const RasterSetting& setting, const RasterResult& result) {
    return JsonLine()
        .add("probe", setting.probe)
        .add("width", static_cast<long long>(setting.width))
        .add("height", static_cast<long long>(setting.height))
        .add("ms_per_pass", result.msPerPass)
        .add("timestamp_ms_per_pass", result.timestampMsPerPass)
        .add("ns_per_pixel", result.nsPerPixel)
        .add("fragments", static_cast<long long>(result.fragments))
        .str();
}

std::string rasterTableHeader() {
    return "probe              size        ms/pass   ns/pixel   fragments   timestamps ms/pass";
}

std::string rasterTableRow(const RasterSetting& setting, const RasterResult& result) {
    char row[160];
    std::snprintf(row, sizeof row, "%-18s %4ux%-6u %8.3f %10.2f %11lld %20.3f", setting.probe.c_str(), setting.width,
                  setting.height, result.msPerPass, result.nsPerPixel, static_cast<long long>(result.fragments),
                  result.timestampMsPerPass);
    return row;
}

} // namespace sw::bench
