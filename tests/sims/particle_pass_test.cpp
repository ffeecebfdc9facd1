// The billboard pass at every tier: pipelines build from shaders that fit the tier, and
// an indirect draw of the pool's alive particles lights the pixels under them only. The
// billboards are sorted back to front on the GPU; at ps2.0 and ps3.0 they fade into the
// scene's depth.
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

// Clip space = world space, and depth-buffer values = view distances.
render::ParticleCamera clipSpaceCamera() {
    render::ParticleCamera camera;
    camera.viewProjection = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    return camera;
}

// Renders the pool's particles in front of a wall at depth `wall` (1: nothing but the far
// plane), returns RGBA8 pixels. The depth is cleared by a copy and bound as the tier's
// pass binds it: written at ps1.1, read-only and sampled at ps2.0 and ps3.0.
std::vector<uint8_t> render(vk::Context& context, GpuParticles& pool, tiers::Tier tier, float wall = 1.0f) {
    const auto& device = context.device();
    render::ShaderLibrary shaders(device, render::sourceRoot() / "shaders", shader::SpirvCache::defaultDirectory());
    render::ParticlePass pass(context, shaders, tier, kColour, kDepth, pool);
    vk::GpuImage colour(device, context.allocator(),
                        {kColour, kSize, kSize, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT}, "particle test colour");
    vk::GpuImage depth(device, context.allocator(),
                       {kDepth, kSize, kSize, 1,
                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                        VK_IMAGE_ASPECT_DEPTH_BIT},
                       "particle test depth");
    vk::GpuBuffer readback(device, context.allocator(), kSize * kSize * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::HostReadback, "particle test readback");
    const render::ParticleCamera camera = clipSpaceCamera();
    const bool readOnlyDepth = pass.readsSceneDepth();
    const VkImageLayout depthLayout =
        readOnlyDepth ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    vk::OneShotCommands commands(device);
    commands.run([&](VkCommandBuffer cmd) {
        pass.recordPrepare(cmd, camera);
        const vk::ImageState& attachment = vk::kColorAttachmentBlended;
        vk::imageBarrier(device, cmd, colour.get(), VK_IMAGE_ASPECT_COLOR_BIT, {}, attachment);
        const vk::ImageState cleared{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                     VK_ACCESS_2_TRANSFER_WRITE_BIT};
        vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, {}, cleared);
        const VkClearDepthStencilValue wallDepth{wall, 0};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, depth.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &wallDepth, 1, &range);
        vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, cleared,
                         {depthLayout,
                          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        VkRenderingAttachmentInfo colourInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        colourInfo.imageView = colour.view();
        colourInfo.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        colourInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        colourInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingAttachmentInfo depthInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depthInfo.imageView = depth.view();
        depthInfo.imageLayout = depthLayout;
        depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        depthInfo.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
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
        pass.recordDraw(cmd, 0, camera,
                        readOnlyDepth ? render::SampledDepth{depth.view(), depthLayout, {kSize, kSize}} : render::SampledDepth{});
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

// One white additive spot of half a clip unit at rest mid-depth, `count` times over.
void spotsAtMidDepth(GpuParticles& pool, uint32_t count, float brightness) {
    gpu::ParticleEmitter e = basicEmitter({0.0f, 0.0f, 0.5f}, 0.0f, 10.0f, 1);
    for (float& size : e.size) size = 0.5f; // a quarter of the target's width
    for (uint32_t c = 0; c < std::size(e.colour); ++c) e.colour[c] = c % 4 == 3 ? 1.0f : brightness;
    e.flags = SW_PARTICLE_ADDITIVE;
    pool.advance(1, 1.0f / 60.0f, burstAtStart(e, count));
}

uint8_t red(const std::vector<uint8_t>& pixels, uint32_t x, uint32_t y) { return pixels[(y * kSize + x) * 4]; }

class ParticlePassTest : public ParticleGpuTest, public ::testing::WithParamInterface<tiers::Tier> {};

TEST_P(ParticlePassTest, DrawsTheAliveParticlesWhereTheyAre) {
    GpuParticles pool(*context, 64);
    spotsAtMidDepth(pool, 4, 1.0f);
    const auto pixels = render(*context, pool, GetParam());
    EXPECT_GT(red(pixels, kSize / 2, kSize / 2), 200) << "four white additive spots on one pixel";
    EXPECT_EQ(red(pixels, 2, 2), 0) << "nothing drawn away from the particles";
    EXPECT_EQ(red(pixels, kSize / 2 + kSize / 4, kSize / 2), 0) << "the quad ends at its half size";
}

TEST_P(ParticlePassTest, AbovePs11ABillboardFadesIntoTheWallBehindIt) {
    GpuParticles pool(*context, 8);
    spotsAtMidDepth(pool, 1, 0.5f);
    const float gap = 0.1f; // a third of kSoftParticleFadeDistance in front of the wall
    const auto open = render(*context, pool, GetParam());
    const auto nearWall = render(*context, pool, GetParam(), 0.5f + gap);
    const auto behindIt = render(*context, pool, GetParam(), 0.4f);
    const int free = red(open, kSize / 2, kSize / 2);
    EXPECT_NEAR(free, 128, 2) << "half-bright white at the spot's centre";
    EXPECT_EQ(red(behindIt, kSize / 2, kSize / 2), 0) << "the depth test hides a billboard behind the wall";
    if (GetParam() != tiers::Tier::PS11) {
        EXPECT_NEAR(red(nearWall, kSize / 2, kSize / 2), free * gap / render::kSoftParticleFadeDistance, 3);
    } else {
        EXPECT_EQ(red(nearWall, kSize / 2, kSize / 2), free) << "ps1.1's quad cuts the wall with a hard edge";
    }
}

INSTANTIATE_TEST_SUITE_P(Tiers, ParticlePassTest, ::testing::Values(tiers::Tier::PS11, tiers::Tier::PS20, tiers::Tier::PS30));

} // namespace
} // namespace sw::sims::testing
