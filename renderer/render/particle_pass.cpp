#include "particle_pass.hpp"

#include "sims_shaders.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "commands.hpp"

#include <cstring>

namespace sw::render {
namespace {

struct BillboardPush {
    std::array<float, 16> viewProjection;
    std::array<float, 4> right;
    std::array<float, 4> up;
};

// The quad as a 4-vertex strip.
constexpr float kCorners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};

vk::Pipeline buildBillboardPipeline(vk::Context& context, VkPipelineLayout layout, VkShaderModule vertex,
                                    VkShaderModule fragment, bool premultipliedAlpha, VkFormat color, VkFormat depthFormat) {
    const VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vertex, "main", nullptr},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fragment, "main", nullptr}};
    const VkVertexInputBindingDescription bindings[] = {
        {0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX},
        {1, sizeof(sims::gpu::ParticleInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, 0},
        {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(sims::gpu::ParticleInstance, x)},
        {2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(sims::gpu::ParticleInstance, r)}};
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = 2;
    vertexInput.pVertexBindingDescriptions = bindings;
    vertexInput.vertexAttributeDescriptionCount = 3;
    vertexInput.pVertexAttributeDescriptions = attributes;
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE; // a billboard has no back to cull
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_FALSE; // particles never hide each other by depth
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.blendEnable = VK_TRUE;
    blendAttachment.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
    blendAttachment.dstColorBlendFactor = premultipliedAlpha ? VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
    blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blendAttachment.colorBlendOp = blendAttachment.alphaBlendOp = VK_BLEND_OP_ADD;
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                                     VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &color;
    rendering.depthAttachmentFormat = depthFormat;
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    vk::check(vkCreateGraphicsPipelines(context.device().get(), context.pipelineCache().get(), 1, &info, nullptr, &pipeline),
              "vkCreateGraphicsPipelines");
    context.device().setName(pipeline, "particle billboards");
    return vk::Pipeline(context.device().get(), pipeline);
}

} // namespace

ParticlePass::ParticlePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                           VkFormat depthFormat, const sims::GpuParticles& particles)
    : context_(context), particles_(particles) {
    const auto& device = context.device();
    instances_ = vk::GpuBuffer(device, context.allocator(), VkDeviceSize{particles.capacity()} * sizeof(sims::gpu::ParticleInstance),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                               vk::MemoryUse::DeviceLocal, "particle instances");
    corners_ = vk::GpuBuffer(device, context.allocator(), sizeof kCorners,
                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             vk::MemoryUse::DeviceLocal, "particle quad corners");
    vk::OneShotCommands commands(device);
    commands.run([&](VkCommandBuffer cmd) {
        vkCmdUpdateBuffer(cmd, corners_.get(), 0, sizeof kCorners, kCorners);
        vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
    });

    // Order matches the SW_PARTICLE_EXPAND_BINDING_* numbers.
    expandSet_ = std::make_unique<vk::StorageBufferSet>(
        device,
        std::vector<VkBuffer>{particles.particleBuffer(), particles.aliveBuffer(), particles.countersBuffer(),
                              particles.emitterBuffer(), instances_.get()},
        static_cast<uint32_t>(sizeof(sims::gpu::ParticleExpandPushConstants)), "particle expand");
    expandPipeline_ = vk::createComputePipeline(device, context.pipelineCache().get(), expandSet_->layout(),
                                                sims::compileSimsShader("particle_expand.comp", {}), "particle expand");

    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(BillboardPush)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    vk::check(vkCreatePipelineLayout(device.get(), &layoutInfo, nullptr, &layout), "vkCreatePipelineLayout");
    drawLayout_ = vk::PipelineLayout(device.get(), layout);
    const VkShaderModule vertex =
        shaders.get({"sims/particle_billboard.vert", shader::Stage::Vertex, {}, tier}).module.get();
    const VkShaderModule fragment =
        shaders.get({"sims/particle_billboard.frag", shader::Stage::Fragment, {}, tier}).module.get();
    drawPipeline_ = buildBillboardPipeline(context, layout, vertex, fragment, tier == tiers::Tier::PS30, colorFormat,
                                           depthFormat);
}

ParticlePass::~ParticlePass() = default;

void ParticlePass::recordPrepare(VkCommandBuffer cmd) {
    const auto& device = context_.device();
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

void ParticlePass::recordDraw(VkCommandBuffer cmd, const ParticleCamera& camera) {
    BillboardPush push{};
    push.viewProjection = camera.viewProjection;
    push.right = {camera.right[0], camera.right[1], camera.right[2], 0.0f};
    push.up = {camera.up[0], camera.up[1], camera.up[2], 0.0f};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipeline_.get());
    vkCmdPushConstants(cmd, drawLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
    const VkBuffer buffers[] = {corners_.get(), instances_.get()};
    const VkDeviceSize offsets[] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
    vkCmdDrawIndirect(cmd, particles_.countersBuffer(), SW_PARTICLE_DRAW_ARGS_OFFSET, 1, sizeof(VkDrawIndirectCommand));
}

} // namespace sw::render
