#include "compute_pipeline.hpp"

#include "barrier.hpp"
#include "check.hpp"

namespace sw::vk {

StorageBufferSet::StorageBufferSet(Context& context, const std::vector<VkBuffer>& buffers, uint32_t pushConstantBytes,
                                   const std::string& name) {
    const Device& device = context.device();
    const auto count = static_cast<uint32_t>(buffers.size());
    std::vector<VkDescriptorSetLayoutBinding> bindings(count);
    for (uint32_t i = 0; i < count; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    setLayout_ = context.pipelines().setLayout(bindings, name + " set layout");
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
    const std::span<const VkPushConstantRange> push(&range, pushConstantBytes > 0 ? 1 : 0);
    layout_ = context.pipelines().pipelineLayout({&setLayout, 1}, push, name + " pipeline layout");

    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, count};
    set_ = PooledSets(device, {&size, 1}, {&setLayout, 1}, name + " descriptor pool");
    device.setName(set_[0], name + " descriptor set");

    std::vector<VkDescriptorBufferInfo> infos(count);
    std::vector<VkWriteDescriptorSet> writes(count);
    for (uint32_t i = 0; i < count; ++i) {
        infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = set_[0];
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(device.get(), count, writes.data(), 0, nullptr);
}

namespace {

VkPipeline buildComputePipeline(Context& context, VkPipelineLayout layout, const std::vector<uint32_t>& spirv) {
    const Device& device = context.device();
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = spirv.size() * sizeof(uint32_t);
    moduleInfo.pCode = spirv.data();
    VkShaderModule rawModule = VK_NULL_HANDLE;
    check(vkCreateShaderModule(device.get(), &moduleInfo, nullptr, &rawModule), "vkCreateShaderModule");
    const ShaderModule module(device.get(), rawModule); // only needed until the pipeline exists

    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = rawModule;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateComputePipelines(device.get(), context.pipelineCache().get(), 1, &info, nullptr, &pipeline),
          "vkCreateComputePipelines");
    return pipeline;
}

} // namespace

StoredPipeline createComputePipeline(Context& context, VkPipelineLayout layout, const std::vector<uint32_t>& spirv,
                                     const std::string& name) {
    StoreKey key("compute");
    key.add(layout).add(spirvHash(spirv));
    return context.pipelines().pipeline(key, name, [&] { return buildComputePipeline(context, layout, spirv); });
}

void computeChainBarrier(const Device& device, VkCommandBuffer cmd) {
    memoryBarrier(device, cmd,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT |
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                  VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT |
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
                      VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

} // namespace sw::vk
