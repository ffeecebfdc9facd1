#include "particle_pass.hpp"

#include "sims_shaders.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "commands.hpp"
#include "billboard_contract.h"
#include "graphics_pipeline.hpp"
#include "sampler.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstring>
#include <stdexcept>

namespace sw::render {

ParticleCamera particleCameraFor(const View& view) {
    ParticleCamera camera;
    const glm::mat4 viewProjection = view.projection * view.view;
    std::memcpy(camera.viewProjection.data(), &viewProjection, sizeof viewProjection);
    // The camera's right, up and backward are the view matrix's first three rows.
    camera.right = {view.view[0][0], view.view[1][0], view.view[2][0]};
    camera.up = {view.view[0][1], view.view[1][1], view.view[2][1]};
    camera.forward = {-view.view[0][2], -view.view[1][2], -view.view[2][2]};
    camera.eye = {view.position.x, view.position.y, view.position.z};
    camera.depthFromNdc = {view.projection[2][2], view.projection[3][2], view.projection[2][3], view.projection[3][3]};
    return camera;
}

namespace {

static_assert(sizeof(gpu::BillboardPush) == 128, "within the 128 bytes every device has");

// The quad as a 4-vertex strip.
constexpr float kCorners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};

vk::StoredPipeline buildBillboardPipeline(vk::Context& context, VkPipelineLayout layout, vk::ShaderCode vertex,
                                    vk::ShaderCode fragment, VkFormat color, VkFormat depthFormat) {
    const VkVertexInputBindingDescription bindings[] = {
        {0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX},
        {1, sizeof(sims::gpu::ParticleInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, 0},
        {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(sims::gpu::ParticleInstance, x)},
        {2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(sims::gpu::ParticleInstance, r)}};
    vk::GraphicsPipelineDesc desc;
    desc.layout = layout;
    desc.vertex = vertex;
    desc.fragment = fragment;
    desc.bindings = bindings;
    desc.attributes = attributes;
    desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    desc.cull = VK_CULL_MODE_NONE; // a billboard has no back to cull
    desc.depthWrite = false;       // particles never hide each other by depth
    desc.blend = vk::Blend::PremultipliedAlpha; // additive effects carry alpha 0
    desc.color = color;
    desc.depth = depthFormat;
    desc.name = "particle billboards";
    return vk::createGraphicsPipeline(context, desc);
}

} // namespace

ParticlePass::ParticlePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                           VkFormat depthFormat, const sims::GpuParticles& particles, uint32_t framesInFlight)
    : context_(context), particles_(particles), soft_(tier >= tiers::Tier::PS20) {
    const auto& device = context.device();
    // Blending in order asks nothing more of the pixel shader than adding does, and the sort
    // is compute work, which no pixel shader tier limits: every tier sorts (the games of
    // DirectX 8 sorted their smoke on the CPU).
    sort_ = std::make_unique<ParticleSort>(context, particles);
    instances_ = vk::GpuBuffer(device, context.allocator(), VkDeviceSize{particles.capacity()} * sizeof(sims::gpu::ParticleInstance),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               vk::MemoryUse::DeviceLocal, "particle instances");
    corners_ = vk::GpuBuffer(device, context.allocator(), sizeof kCorners,
                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             vk::MemoryUse::DeviceLocal, "particle quad corners");
    vk::OneShotCommands& commands = context.commands();
    commands.run([&](VkCommandBuffer cmd) {
        vkCmdUpdateBuffer(cmd, corners_.get(), 0, sizeof kCorners, kCorners);
        vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
    });

    // Order matches the SW_PARTICLE_EXPAND_BINDING_* numbers.
    std::vector<VkBuffer> expandBuffers{particles.particleBuffer(), particles.aliveBuffer(), particles.countersBuffer(),
                                        particles.emitterBuffer(), instances_.get()};
    expandBuffers.push_back(sort_->order());
    expandSet_ = std::make_unique<vk::StorageBufferSet>(
        context, expandBuffers, static_cast<uint32_t>(sizeof(sims::gpu::ParticleExpandPushConstants)), "particle expand");
    expandPipeline_ = vk::createComputePipeline(context, expandSet_->layout(),
                                                sims::compileSimsShader(context.cacheDirectory(), "particle_expand.comp", {}),
                                                "particle expand");

    const VkDescriptorSetLayoutBinding depthBinding{SW_BILLBOARD_BINDING_SCENE_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                    VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    drawSet_ = vk::SingleSet(context, std::span(&depthBinding, 1),
                             {VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::BillboardPush)},
                             "particle scene depth", {}, framesInFlight);
    depthSampler_ = vk::createClampedSampler(device, VK_FILTER_NEAREST, "particle scene depth sampler");
    const vk::ShaderCode vertex =
        shaders.get({"sims/particle_billboard.vert", shader::Stage::Vertex, {}, tier}).code();
    const vk::ShaderCode fragment =
        shaders.get({"sims/particle_billboard.frag", shader::Stage::Fragment, {}, tier}).code();
    drawPipeline_ = buildBillboardPipeline(context, drawSet_.pipelineLayout.get(), vertex, fragment, colorFormat, depthFormat);
}

ParticlePass::~ParticlePass() = default;

void ParticlePass::recordPrepare(VkCommandBuffer cmd, const ParticleCamera& camera) {
    const auto& device = context_.device();
    sort_->record(cmd, camera.eye, camera.forward);
    // The step's writes before the expand reads them; the last frame's draw before the
    // expand overwrites its instances.
    vk::memoryBarrier(device, cmd,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                      VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    const sims::gpu::ParticleExpandPushConstants push{particles_.currentList(), particles_.capacity()};
    const VkDescriptorSet set = expandSet_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, expandSet_->layout(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, expandSet_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, expandPipeline_.get());
    vkCmdDispatchIndirect(cmd, particles_.countersBuffer(), SW_PARTICLE_NEXT_ARGS_OFFSET);
    vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

void ParticlePass::recordDraw(VkCommandBuffer cmd, uint32_t slot, const ParticleCamera& camera, const SampledDepth& depth) {
    gpu::BillboardPush push{};
    push.viewProjection = glm::make_mat4(camera.viewProjection.data());
    push.right = glm::vec4(camera.right[0], camera.right[1], camera.right[2], 0.0f);
    push.up = glm::vec4(camera.up[0], camera.up[1], camera.up[2], 0.0f);
    push.depthFromNdc = glm::vec4(camera.depthFromNdc[0], camera.depthFromNdc[1], camera.depthFromNdc[2], camera.depthFromNdc[3]);
    const VkPipelineLayout layout = drawSet_.pipelineLayout.get();
    if (readsSceneDepth()) {
        if (!depth.view)
            throw std::logic_error("soft particles drawn without the scene depth: see the transparent pass");
        const VkDescriptorImageInfo image{depthSampler_.get(), depth.view, depth.layout};
        const VkDescriptorSet set = drawSet_.images(context_.device(), slot, std::span(&image, 1));
        push.softness = glm::vec4(1.0f / static_cast<float>(depth.extent.width), 1.0f / static_cast<float>(depth.extent.height),
                                  1.0f / kSoftParticleFadeDistance, 0.0f);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipeline_.get());
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    const VkBuffer buffers[] = {corners_.get(), instances_.get()};
    const VkDeviceSize offsets[] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
    vkCmdDrawIndirect(cmd, particles_.countersBuffer(), SW_PARTICLE_DRAW_ARGS_OFFSET, 1, sizeof(VkDrawIndirectCommand));
}

} // namespace sw::render
