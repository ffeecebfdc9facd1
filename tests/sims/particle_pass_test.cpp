// The billboard pass at every tier: pipelines build from shaders that fit the tier, and
// an indirect draw of the pool's alive particles lights the pixels under them only.
#include "particle_gpu_fixture.hpp"
#include "particle_pass.hpp"

#include "barrier.hpp"
#include "commands.hpp"

#include <cstring>

namespace sw::sims::testing {
namespace {

constexpr uint32_t kSize = 64;
constexpr VkFormat kColour = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;

// Renders the pool's particles with clip space = world space, returns RGBA8 pixels.
std::vector<uint8_t> render(vk::Context& context, GpuParticles& pool, tiers::Tier tier) {
    const auto& device = context.device();
    render::ShaderLibrary shaders(device, render::sourceRoot() / "shaders", shader::SpirvCache::defaultDirectory());
    render::ParticlePass pass(context, shaders, tier, kColour, kDepth, pool);
    vk::GpuImage colour(device, context.allocator(),
                        {kColour, kSize, kSize, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT}, "particle test colour");
    vk::GpuImage depth(device, context.allocator(),
                       {kDepth, kSize, kSize, 1, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT},
                       "particle test depth");
    vk::GpuBuffer readback(device, context.allocator(), kSize * kSize * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::HostReadback, "particle test readback");
    render::ParticleCamera camera;
    camera.viewProjection = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    vk::OneShotCommands commands(device);
    commands.run([&](VkCommandBuffer cmd) {
        pass.recordPrepare(cmd);
        const vk::ImageState attachment{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                        VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
        vk::imageBarrier(device, cmd, colour.get(), VK_IMAGE_ASPECT_COLOR_BIT, {}, attachment);
        vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, {},
                         {VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
        VkRenderingAttachmentInfo colourInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        colourInfo.imageView = colour.view();
        colourInfo.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        colourInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        colourInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingAttachmentInfo depthInfo = colourInfo;
        depthInfo.imageView = depth.view();
        depthInfo.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depthInfo.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
        info.renderArea = {{0, 0}, {kSize, kSize}};
        info.layerCount = 1;
        info.colorAttachmentCount = 1;
        info.pColorAttachments = &colourInfo;
        info.pDepthAttachment = &depthInfo;
        device.fn().cmdBeginRendering(cmd, &info);
        const VkViewport viewport{0, 0, float{kSize}, float{kSize}, 0, 1};
        const VkRect2D scissor{{0, 0}, {kSize, kSize}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        pass.recordDraw(cmd, camera);
        device.fn().cmdEndRendering(cmd);
        vk::imageBarrier(device, cmd, colour.get(), VK_IMAGE_ASPECT_COLOR_BIT, attachment,
                         {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {kSize, kSize, 1};
        vkCmdCopyImageToBuffer(cmd, colour.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.get(), 1, &region);
        vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    readback.invalidate(device);
    std::vector<uint8_t> pixels(kSize * kSize * 4);
    std::memcpy(pixels.data(), readback.mapped(), pixels.size());
    return pixels;
}

class ParticlePassTest : public ParticleGpuTest, public ::testing::WithParamInterface<tiers::Tier> {};

TEST_P(ParticlePassTest, DrawsTheAliveParticlesWhereTheyAre) {
    GpuParticles pool(*context, 64);
    gpu::ParticleEmitter e = basicEmitter({0.0f, 0.0f, 0.5f}, 0.0f, 10.0f, 1); // at rest mid-depth
    for (float& size : e.size) size = 0.5f; // half a clip unit: a quarter of the target's width
    e.flags = SW_PARTICLE_ADDITIVE;
    pool.advance(1, 1.0f / 60.0f, burstAtStart(e, 4));
    const auto pixels = render(*context, pool, GetParam());
    auto red = [&](uint32_t x, uint32_t y) { return pixels[(y * kSize + x) * 4]; };
    EXPECT_GT(red(kSize / 2, kSize / 2), 200) << "four white additive spots on one pixel";
    EXPECT_EQ(red(2, 2), 0) << "nothing drawn away from the particles";
    EXPECT_EQ(red(kSize / 2 + kSize / 4, kSize / 2), 0) << "the quad ends at its half size";
}

INSTANTIATE_TEST_SUITE_P(Tiers, ParticlePassTest, ::testing::Values(tiers::Tier::PS11, tiers::Tier::PS20, tiers::Tier::PS30));

} // namespace
} // namespace sw::sims::testing
