#include "particle_sort.hpp"

#include "sims_shaders.hpp"

#include "barrier.hpp"
#include "commands.hpp"

#include <bit>

namespace sw::render {

std::vector<SortDispatch> sortSchedule(uint32_t capacity) {
    const uint32_t padded = std::max(SW_PARTICLE_SORT_BLOCK, std::bit_ceil(capacity));
    std::vector<SortDispatch> schedule{{SortDispatch::Kind::Block, 0, 0}};
    for (uint32_t k = 2 * SW_PARTICLE_SORT_BLOCK; k <= padded; k *= 2) {
        for (uint32_t j = k / 2; j >= SW_PARTICLE_SORT_BLOCK; j /= 2) schedule.push_back({SortDispatch::Kind::Step, k, j});
        schedule.push_back({SortDispatch::Kind::Block, k, 0});
    }
    return schedule;
}

ParticleSort::ParticleSort(vk::Context& context, const sims::GpuParticles& particles)
    : context_(context), particles_(particles), schedule_(sortSchedule(particles.capacity())) {
    const auto& device = context.device();
    const uint32_t padded = std::max(SW_PARTICLE_SORT_BLOCK, std::bit_ceil(particles.capacity()));
    pairs_ = vk::GpuBuffer(device, context.allocator(), VkDeviceSize{padded} * sizeof(sims::gpu::ParticleSortPair),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, // swbench checks it
                           vk::MemoryUse::DeviceLocal, "particle sort pairs");
    args_ = vk::GpuBuffer(device, context.allocator(), schedule_.size() * sizeof(VkDispatchIndirectCommand),
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                          vk::MemoryUse::DeviceLocal, "particle sort dispatch arguments");
    std::vector<sims::gpu::ParticleSortStage> stages;
    for (const SortDispatch& dispatch : schedule_)
        stages.push_back(dispatch.kind == SortDispatch::Kind::Block
                             ? sims::gpu::ParticleSortStage{std::max(dispatch.k, SW_PARTICLE_SORT_BLOCK), SW_PARTICLE_SORT_BLOCK}
                             : sims::gpu::ParticleSortStage{dispatch.k, 2 * SW_PARTICLE_SORT_STEP_PAIRS});
    const VkDeviceSize stageBytes = stages.size() * sizeof(stages[0]);
    stages_ = vk::GpuBuffer(device, context.allocator(), stageBytes,
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            vk::MemoryUse::DeviceLocal, "particle sort stages");
    vk::OneShotCommands& commands = context.commands();
    commands.run([&](VkCommandBuffer cmd) {
        vkCmdUpdateBuffer(cmd, stages_.get(), 0, stageBytes, stages.data());
        vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT);
    });

    // Order matches the SW_PARTICLE_SORT_BINDING_* numbers.
    set_ = std::make_unique<vk::StorageBufferSet>(
        context,
        std::vector<VkBuffer>{particles.particleBuffer(), particles.aliveBuffer(), particles.countersBuffer(), pairs_.get(),
                              args_.get(), stages_.get()},
        static_cast<uint32_t>(sizeof(sims::gpu::ParticleSortPushConstants)), "particle sort");
    const auto build = [&](const char* file, const char* name) {
        return vk::createComputePipeline(context, set_->layout(),
                                         sims::compileSimsShader(context.cacheDirectory(), file, {}), name);
    };
    argsPipeline_ = build("particle_sort_args.comp", "particle sort arguments");
    blockPipeline_ = build("particle_sort_block.comp", "particle sort block");
    stepPipeline_ = build("particle_sort_step.comp", "particle sort step");
}

ParticleSort::~ParticleSort() = default;

void ParticleSort::record(VkCommandBuffer cmd, std::array<float, 3> eye, std::array<float, 3> forward) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "particle sort");
    sims::gpu::ParticleSortPushConstants push{};
    push.eyeX = eye[0];
    push.eyeY = eye[1];
    push.eyeZ = eye[2];
    push.list = particles_.currentList();
    push.forwardX = forward[0];
    push.forwardY = forward[1];
    push.forwardZ = forward[2];
    push.capacity = particles_.capacity();
    push.stageCount = static_cast<uint32_t>(schedule_.size());
    const VkDescriptorSet set = set_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set_->layout(), 0, 1, &set, 0, nullptr);
    // The step's counters (and the last frame's reads of the pairs and arguments) first.
    vk::computeChainBarrier(device, cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, argsPipeline_.get());
    vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, 1, 1, 1);
    VkPipeline bound = argsPipeline_.get();
    for (size_t i = 0; i < schedule_.size(); ++i) {
        vk::computeChainBarrier(device, cmd);
        const SortDispatch& dispatch = schedule_[i];
        push.k = dispatch.k;
        push.j = dispatch.j;
        const VkPipeline pipeline = dispatch.kind == SortDispatch::Kind::Block ? blockPipeline_.get() : stepPipeline_.get();
        if (pipeline != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        bound = pipeline;
        vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        vkCmdDispatchIndirect(cmd, args_.get(), i * sizeof(VkDispatchIndirectCommand));
    }
    vk::computeChainBarrier(device, cmd);
}

} // namespace sw::render
