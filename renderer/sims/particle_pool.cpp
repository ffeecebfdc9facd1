#include "particle_pool.hpp"

#include "sims_shaders.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "commands.hpp"
#include "gpu_timer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sw::sims {
namespace {

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

uint32_t groupsFor(uint32_t threads) { return (threads + SW_PARTICLE_GROUP_SIZE - 1) / SW_PARTICLE_GROUP_SIZE; }

} // namespace

uint32_t assignRequestRanges(std::vector<gpu::ParticleEmitter>& emitters) {
    uint32_t total = 0;
    for (auto& emitter : emitters) {
        emitter.firstRequest = total;
        total += emitter.requested;
    }
    return total;
}

GpuParticles::GpuParticles(vk::Context& context, uint32_t capacity, uint32_t depositCapacity)
    : context_(context), capacity_(capacity), depositCapacity_(std::max(1u, depositCapacity)) {
    if (capacity == 0) throw std::invalid_argument("particle pool: capacity 0");
    const auto& device = context.device();
    auto& allocator = context.allocator();
    using vk::GpuBuffer, vk::MemoryUse;
    const VkDeviceSize slots = capacity;
    particles_ = GpuBuffer(device, allocator, slots * sizeof(gpu::Particle), kStorage, MemoryUse::DeviceLocal, "particles");
    dead_ = GpuBuffer(device, allocator, slots * 4, kStorage, MemoryUse::DeviceLocal, "particle dead list");
    alive_ = GpuBuffer(device, allocator, 2 * slots * 4, kStorage, MemoryUse::DeviceLocal, "particle alive lists");
    counters_ = GpuBuffer(device, allocator, sizeof(gpu::ParticleCounters), kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                          MemoryUse::DeviceLocal, "particle counters");
    emitters_ = GpuBuffer(device, allocator, ParticleLimits::maxEmitters * sizeof(gpu::ParticleEmitter), kStorage,
                          MemoryUse::DeviceLocal, "particle emitters");
    boxes_ = GpuBuffer(device, allocator, ParticleLimits::maxBoxes * sizeof(gpu::ParticleBox), kStorage,
                       MemoryUse::DeviceLocal, "particle boxes");
    deposits_ = GpuBuffer(device, allocator, VkDeviceSize{depositCapacity_} * sizeof(gpu::BloodDeposit), kStorage,
                          MemoryUse::DeviceLocal, "particle blood deposits");

    // Order matches the SW_PARTICLE_BINDING_* numbers.
    set_ = std::make_unique<vk::StorageBufferSet>(
        context_,
        std::vector<VkBuffer>{particles_.get(), dead_.get(), alive_.get(), counters_.get(), emitters_.get(), boxes_.get(),
                              deposits_.get()},
        static_cast<uint32_t>(sizeof(gpu::ParticlePushConstants)), "particles");
    auto make = [&](const char* file, const char* name) {
        return vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), file, {}), name);
    };
    initPipeline_ = make("particle_init.comp", "particle init");
    beginPipeline_ = make("particle_begin.comp", "particle begin");
    emitPipeline_ = make("particle_emit.comp", "particle emit");
    simulatePipeline_ = make("particle_simulate.comp", "particle simulate");
    finishPipeline_ = make("particle_finish.comp", "particle finish");

    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) {
        // Unused table entries and boxes are read by nobody, but start defined.
        for (const GpuBuffer* buffer : {&particles_, &alive_, &emitters_, &boxes_, &deposits_})
            vkCmdFillBuffer(cmd, buffer->get(), 0, VK_WHOLE_SIZE, 0);
        vk::computeChainBarrier(device, cmd);
    });
    reset();
}

GpuParticles::~GpuParticles() = default;

gpu::ParticlePushConstants GpuParticles::push(float dt, uint32_t requested, uint32_t emitterCount) const {
    gpu::ParticlePushConstants push{};
    push.dt = dt;
    push.capacity = capacity_;
    push.current = current_;
    push.requested = requested;
    push.emitterCount = emitterCount;
    push.boxCount = boxCount_;
    push.depositCapacity = depositCapacity_;
    return push;
}

void GpuParticles::reset() {
    const auto& device = context_.device();
    const VkDescriptorSet descriptorSet = set_->set();
    const gpu::ParticlePushConstants constants = push(0.0f, 0, 0);
    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) {
        vk::computeChainBarrier(device, cmd);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set_->layout(), 0, 1, &descriptorSet, 0, nullptr);
        vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof constants, &constants);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, initPipeline_.get());
        vkCmdDispatch(cmd, groupsFor(capacity_), 1, 1);
        vk::computeChainBarrier(device, cmd);
    });
    current_ = 0;
}

void GpuParticles::setBoxes(const std::vector<gpu::ParticleBox>& boxes) {
    if (boxes.size() > ParticleLimits::maxBoxes)
        throw std::invalid_argument("particle boxes: " + std::to_string(boxes.size()) + " boxes, at most " +
                                    std::to_string(ParticleLimits::maxBoxes));
    boxCount_ = static_cast<uint32_t>(boxes.size());
    if (boxes.empty()) return;
    const auto& device = context_.device();
    const VkDeviceSize bytes = boxes.size() * sizeof(gpu::ParticleBox);
    vk::GpuBuffer staging(device, context_.allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::HostUpload,
                          "particle boxes staging");
    std::memcpy(staging.mapped(), boxes.data(), bytes);
    staging.flush(device);
    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) {
        vk::computeChainBarrier(device, cmd);
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.get(), boxes_.get(), 1, &region);
        vk::computeChainBarrier(device, cmd);
    });
}

void GpuParticles::recordStep(VkCommandBuffer cmd, std::vector<gpu::ParticleEmitter> emitters, float dt) {
    if (emitters.size() > ParticleLimits::maxEmitters)
        throw std::invalid_argument("particle step: " + std::to_string(emitters.size()) + " emitters, at most " +
                                    std::to_string(ParticleLimits::maxEmitters));
    const auto& device = context_.device();
    const uint32_t requested = assignRequestRanges(emitters);
    const auto emitterCount = static_cast<uint32_t>(emitters.size());
    const gpu::ParticlePushConstants constants = push(dt, requested, emitterCount);
    const VkDescriptorSet descriptorSet = set_->set();

    if (!emitters.empty()) // at most 256 * 160 bytes: within vkCmdUpdateBuffer's 65536
        vkCmdUpdateBuffer(cmd, emitters_.get(), 0, emitters.size() * sizeof(gpu::ParticleEmitter), emitters.data());
    vk::computeChainBarrier(device, cmd);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set_->layout(), 0, 1, &descriptorSet, 0, nullptr);
    vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof constants, &constants);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, beginPipeline_.get());
    vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeChainBarrier(device, cmd);
    if (requested > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, emitPipeline_.get());
        vkCmdDispatch(cmd, groupsFor(requested), 1, 1); // threads past min(requested, dead) return
        vk::computeChainBarrier(device, cmd);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, simulatePipeline_.get());
    vkCmdDispatchIndirect(cmd, counters_.get(), SW_PARTICLE_SIMULATE_ARGS_OFFSET);
    vk::computeChainBarrier(device, cmd); // every simulate workgroup's counts before the finish pass reads them
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, finishPipeline_.get());
    vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeChainBarrier(device, cmd);
    current_ = 1 - current_;
}

ParticleRun GpuParticles::advance(uint32_t steps, float dt, const EmitterSchedule& schedule) {
    ParticleRun run;
    const auto& device = context_.device();
    vk::OneShotCommands& commands = context_.commands();
    vk::GpuTimer timer(device, "particle timer");
    uint32_t done = 0;
    while (done < steps) {
        const uint32_t count = std::min(ParticleLimits::stepsPerSubmission, steps - done);
        // The schedule runs on the host while recording, so build every table first.
        std::vector<std::vector<gpu::ParticleEmitter>> tables;
        tables.reserve(count);
        for (uint32_t i = 0; i < count; ++i) tables.push_back(schedule(done + i));
        commands.run([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            timer.begin(cmd, "particle steps");
            for (uint32_t i = 0; i < count; ++i) recordStep(cmd, std::move(tables[i]), dt);
            timer.end(cmd);
        });
        for (const auto& time : timer.read()) run.gpuMilliseconds += time.milliseconds;
        done += count;
    }
    run.steps = steps;
    return run;
}

void GpuParticles::download(void* data, VkDeviceSize offset, VkDeviceSize bytes, const vk::GpuBuffer& source) {
    if (bytes == 0) return;
    const auto& device = context_.device();
    vk::GpuBuffer staging(device, context_.allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          vk::MemoryUse::HostReadback, "particle readback staging");
    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) {
        vk::computeChainBarrier(device, cmd);
        const VkBufferCopy region{offset, 0, bytes};
        vkCmdCopyBuffer(cmd, source.get(), staging.get(), 1, &region);
        vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    staging.invalidate(device);
    std::memcpy(data, staging.mapped(), bytes);
}

gpu::ParticleCounters GpuParticles::counters() {
    gpu::ParticleCounters result{};
    download(&result, 0, sizeof result, counters_);
    return result;
}

std::vector<gpu::Particle> GpuParticles::aliveParticles() {
    const gpu::ParticleCounters count = counters();
    const uint32_t alive = count.alive[current_];
    std::vector<uint32_t> list(alive);
    download(list.data(), aliveListOffset(), VkDeviceSize{alive} * 4, alive_);
    std::vector<gpu::Particle> all(capacity_);
    download(all.data(), 0, all.size() * sizeof(gpu::Particle), particles_);
    std::vector<gpu::Particle> result;
    result.reserve(alive);
    for (uint32_t slot : list) result.push_back(all.at(slot));
    return result;
}

std::vector<gpu::BloodDeposit> GpuParticles::deposits() {
    const uint32_t written = std::min(counters().deposits, depositCapacity_);
    std::vector<gpu::BloodDeposit> result(written);
    download(result.data(), 0, VkDeviceSize{written} * sizeof(gpu::BloodDeposit), deposits_);
    return result;
}

void GpuParticles::clearDeposits() {
    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) { recordClearDeposits(cmd); });
}

void GpuParticles::recordClearDeposits(VkCommandBuffer cmd) {
    const auto& device = context_.device();
    vk::computeChainBarrier(device, cmd);
    vkCmdFillBuffer(cmd, counters_.get(), offsetof(gpu::ParticleCounters, deposits), sizeof(uint32_t), 0);
    vk::computeChainBarrier(device, cmd);
}

} // namespace sw::sims
