#include "blood_gpu.hpp"

#include "fixed_point.hpp"
#include "sims_shaders.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "commands.hpp"
#include "gpu_timer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace sw::sims {
namespace {

// Substeps recorded into one command buffer: long runs are split so one submission stays short.
constexpr uint32_t kSubstepsPerSubmission = 1024;

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

std::vector<shader::Define> storageDefines(BloodStorage storage) {
    if (storage == BloodStorage::Fp32) return {{"BLOOD_STORAGE_FP32", ""}};
    return {};
}

gpu::BloodPushConstants pushConstants(const BloodSurface& surface, const BloodParams& params, double speedTimesDt) {
    gpu::BloodPushConstants push{};
    push.width = surface.width;
    push.height = surface.height;
    push.tilesX = surface.tilesX();
    push.tilesY = surface.tilesY();
    push.gravityX = params.gravityX;
    push.gravityY = params.gravityY;
    push.speedTimesDt = static_cast<float>(speedTimesDt);
    push.thresholdFloat = static_cast<float>(params.threshold);
    push.thresholdFixed = thresholdSteps(params.threshold);
    return push;
}

} // namespace

GpuBlood::GpuBlood(vk::Context& context, const BloodSurface& surface, BloodStorage storage)
    : context_(context), surface_(surface), storage_(storage) {
    if (surface.width == 0 || surface.height == 0) throw std::invalid_argument("blood surface has no texels");
    if (surface.normals.size() != 2 * surface.texels()) throw std::invalid_argument("blood surface: 2 normal components per texel");
    const auto& device = context.device();
    auto& allocator = context.allocator();
    const VkDeviceSize texels = surface.texels();
    const VkDeviceSize tiles = VkDeviceSize{surface.tilesX()} * surface.tilesY();
    using vk::GpuBuffer, vk::MemoryUse;
    amounts_ = GpuBuffer(device, allocator, 4 * texels, kStorage, MemoryUse::DeviceLocal, "blood amounts");
    normals_ = GpuBuffer(device, allocator, 8 * texels, kStorage, MemoryUse::DeviceLocal, "blood normals");
    fluxes_ = GpuBuffer(device, allocator, 8 * texels, kStorage, MemoryUse::DeviceLocal, "blood fluxes");
    moving_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood moving tiles");
    active_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood active tiles");
    tileList_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood tile list");
    dispatch_ = GpuBuffer(device, allocator, sizeof(VkDispatchIndirectCommand), kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                          MemoryUse::DeviceLocal, "blood dispatch");

    // Order matches the SW_BLOOD_BINDING_* numbers.
    set_ = std::make_unique<vk::StorageBufferSet>(
        device,
        std::vector<VkBuffer>{amounts_.get(), normals_.get(), fluxes_.get(), moving_.get(), active_.get(),
                              tileList_.get(), dispatch_.get()},
        static_cast<uint32_t>(sizeof(gpu::BloodPushConstants)), "blood");
    const auto defines = storageDefines(storage);
    const VkPipelineCache cache = context.pipelineCache().get();
    const std::string suffix = std::string(" (") + storageName(storage) + ")";
    tilesPipeline_ = vk::createComputePipeline(device, cache, set_->layout(), compileSimsShader("blood_tiles.comp", defines), "blood tiles" + suffix);
    fluxPipeline_ = vk::createComputePipeline(device, cache, set_->layout(), compileSimsShader("blood_flux.comp", defines), "blood flux" + suffix);
    gatherPipeline_ = vk::createComputePipeline(device, cache, set_->layout(), compileSimsShader("blood_gather.comp", defines), "blood gather" + suffix);
    markPipeline_ = vk::createComputePipeline(device, cache, set_->layout(), compileSimsShader("blood_mark.comp", defines), "blood mark" + suffix);

    vk::OneShotCommands commands(device);
    commands.run([&](VkCommandBuffer cmd) {
        for (const GpuBuffer* buffer : {&amounts_, &fluxes_, &moving_, &active_, &tileList_})
            vkCmdFillBuffer(cmd, buffer->get(), 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, dispatch_.get(), 0, VK_WHOLE_SIZE, 1); // y = z = 1 from now on; x is rewritten per substep
        vk::computeChainBarrier(device, cmd);
    });
    setNormals(surface.normals);
}

GpuBlood::~GpuBlood() = default;

void GpuBlood::upload(const void* data, VkDeviceSize bytes, const vk::GpuBuffer& target) {
    const auto& device = context_.device();
    vk::GpuBuffer staging(device, context_.allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::HostUpload,
                          "blood upload staging");
    std::memcpy(staging.mapped(), data, bytes);
    staging.flush(device);
    vk::OneShotCommands commands(device);
    commands.run([&](VkCommandBuffer cmd) {
        vk::computeChainBarrier(device, cmd); // after the last step's reads and writes
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.get(), target.get(), 1, &region);
        vk::computeChainBarrier(device, cmd);
    });
}

void GpuBlood::download(void* data, VkDeviceSize bytes, const vk::GpuBuffer& source) {
    const auto& device = context_.device();
    vk::GpuBuffer staging(device, context_.allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback,
                          "blood readback staging");
    vk::OneShotCommands commands(device);
    commands.run([&](VkCommandBuffer cmd) {
        vk::computeChainBarrier(device, cmd);
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, source.get(), staging.get(), 1, &region);
        vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    staging.invalidate(device);
    std::memcpy(data, staging.mapped(), bytes);
}

void GpuBlood::setNormals(const std::vector<float>& normals) {
    if (normals.size() != 2 * surface_.texels()) throw std::invalid_argument("blood normals: 2 components per texel");
    surface_.normals = normals;
    upload(normals.data(), normals.size() * sizeof(float), normals_);
}

void GpuBlood::setAmounts(const std::vector<double>& units) {
    if (storage_ == BloodStorage::Fixed32) {
        std::vector<uint32_t> steps(units.size());
        std::transform(units.begin(), units.end(), steps.begin(), toFixed);
        setFixedAmounts(steps);
    } else {
        setFp32Amounts(std::vector<float>(units.begin(), units.end()));
    }
}

void GpuBlood::setFixedAmounts(const std::vector<uint32_t>& steps) {
    if (storage_ != BloodStorage::Fixed32) throw std::logic_error("setFixedAmounts on a float field");
    if (steps.size() != surface_.texels()) throw std::invalid_argument("blood amounts: one per texel");
    upload(steps.data(), steps.size() * 4, amounts_);
    flagsStale_ = true;
}

void GpuBlood::setFp32Amounts(const std::vector<float>& amounts) {
    if (storage_ != BloodStorage::Fp32) throw std::logic_error("setFp32Amounts on a fixed-point field");
    if (amounts.size() != surface_.texels()) throw std::invalid_argument("blood amounts: one per texel");
    upload(amounts.data(), amounts.size() * 4, amounts_);
    flagsStale_ = true;
}

std::vector<uint32_t> GpuBlood::fixedAmounts() {
    if (storage_ != BloodStorage::Fixed32) throw std::logic_error("fixedAmounts of a float field");
    std::vector<uint32_t> steps(surface_.texels());
    download(steps.data(), steps.size() * 4, amounts_);
    return steps;
}

std::vector<float> GpuBlood::fp32Amounts() {
    if (storage_ != BloodStorage::Fp32) throw std::logic_error("fp32Amounts of a fixed-point field");
    std::vector<float> amounts(surface_.texels());
    download(amounts.data(), amounts.size() * 4, amounts_);
    return amounts;
}

std::vector<double> GpuBlood::amountsInUnits() {
    if (storage_ == BloodStorage::Fixed32) {
        const auto steps = fixedAmounts();
        std::vector<double> units(steps.size());
        std::transform(steps.begin(), steps.end(), units.begin(), fromFixed);
        return units;
    }
    const auto amounts = fp32Amounts();
    return {amounts.begin(), amounts.end()};
}

uint32_t GpuBlood::activeTileCount() {
    VkDispatchIndirectCommand command{};
    download(&command, sizeof command, dispatch_);
    return command.x;
}

void GpuBlood::recordSubstep(VkCommandBuffer cmd) {
    const auto& device = context_.device();
    const uint32_t tiles = surface_.tilesX() * surface_.tilesY();
    vkCmdFillBuffer(cmd, dispatch_.get(), 0, sizeof(uint32_t), 0); // groupsX: the tile pass counts into it
    vk::computeChainBarrier(device, cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tilesPipeline_.get());
    vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);
    vk::computeChainBarrier(device, cmd); // every workgroup's count before the indirect reads it
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fluxPipeline_.get());
    vkCmdDispatchIndirect(cmd, dispatch_.get(), 0);
    vk::computeChainBarrier(device, cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gatherPipeline_.get());
    vkCmdDispatchIndirect(cmd, dispatch_.get(), 0);
    vk::computeChainBarrier(device, cmd);
}

BloodRun GpuBlood::advance(double dt, const BloodParams& params, uint32_t frames) {
    validate(params);
    const SubstepPlan plan = planSubsteps(dt, params.speed);
    BloodRun run;
    const uint64_t total = uint64_t{plan.count} * frames;
    const auto& device = context_.device();
    const gpu::BloodPushConstants push = pushConstants(surface_, params, plan.speedTimesDt);
    const bool mark = flagsStale_ || params.threshold != markedThreshold_;
    if (total == 0 && !mark) return run;

    const VkDescriptorSet descriptorSet = set_->set();
    vk::OneShotCommands commands(device);
    vk::GpuTimer timer(device, 1, "blood timer");
    uint64_t done = 0;
    bool first = true;
    while (first || done < total) {
        const auto count = static_cast<uint32_t>(std::min<uint64_t>(kSubstepsPerSubmission, total - done));
        commands.run([&](VkCommandBuffer cmd) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set_->layout(), 0, 1, &descriptorSet, 0, nullptr);
            vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
            if (first && mark) {
                // The moving flags follow the host's amounts and this threshold.
                vk::computeChainBarrier(device, cmd);
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, markPipeline_.get());
                vkCmdDispatch(cmd, surface_.tilesX(), surface_.tilesY(), 1);
                vk::computeChainBarrier(device, cmd);
            }
            timer.reset(cmd);
            timer.begin(cmd, "blood substeps");
            for (uint32_t i = 0; i < count; ++i) recordSubstep(cmd);
            timer.end(cmd);
        });
        for (const auto& time : timer.read()) run.gpuMilliseconds += time.milliseconds;
        done += count;
        first = false;
    }
    flagsStale_ = false;
    markedThreshold_ = params.threshold;
    run.substeps = static_cast<uint32_t>(total);
    return run;
}

uint64_t GpuBlood::addDeposits(const std::vector<BloodDepositAt>& deposits) {
    if (deposits.empty()) return 0;
    if (storage_ != BloodStorage::Fixed32)
        throw std::runtime_error("GpuBlood::addDeposits: only the fixed-point storage conserves deposits exactly");
    std::vector<uint32_t> field = fixedAmounts();
    uint64_t added = 0;
    for (const BloodDepositAt& deposit : deposits) {
        if (!(deposit.u >= 0.0f && deposit.u < 1.0f && deposit.v >= 0.0f && deposit.v < 1.0f)) continue; // NaN too
        const uint32_t x = std::min(static_cast<uint32_t>(deposit.u * static_cast<float>(surface_.width)), surface_.width - 1);
        const uint32_t y = std::min(static_cast<uint32_t>(deposit.v * static_cast<float>(surface_.height)), surface_.height - 1);
        uint32_t& texel = field[size_t{y} * surface_.width + x];
        // Held below the accept limit like every other inflow, so no amount can wrap.
        const uint32_t room = texel < SW_BLOOD_ACCEPT_LIMIT - 1 ? SW_BLOOD_ACCEPT_LIMIT - 1 - texel : 0u;
        const uint32_t steps = std::min(toFixed(deposit.amount), room);
        texel += steps;
        added += steps;
    }
    setFixedAmounts(field);
    return added;
}

} // namespace sw::sims
