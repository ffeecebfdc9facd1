#include "blood_gpu.hpp"

#include "seam_table.hpp"

#include "fixed_point.hpp"
#include "half_float.hpp"
#include "sims_shaders.hpp"
#include "sims/particle_shared.h"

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

uint32_t bytesPerAmount(BloodStorage storage) { return storage == BloodStorage::Fp16 ? 2u : 4u; }

std::vector<shader::Define> storageDefines(BloodStorage storage) {
    if (storage == BloodStorage::Fp32) return {{"BLOOD_STORAGE_FP32", ""}};
    if (storage == BloodStorage::Fp16) return {{"BLOOD_STORAGE_FP16", ""}};
    return {};
}

gpu::BloodPushConstants pushConstants(const BloodSurface& surface, const BloodParams& params, double speedTimesDt,
                                      uint32_t dryFraction) {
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
    push.dryFraction32 = dryFraction;
    push.rounding = params.rounding == BloodRounding::Nearest ? SW_BLOOD_ROUNDING_NEAREST : SW_BLOOD_ROUNDING_HASHED;
    return push;
}

} // namespace

GpuBlood::GpuBlood(vk::Context& context, const BloodSurface& surface, BloodStorage storage)
    : context_(context), surface_(surface), storage_(storage) {
    if (surface.width == 0 || surface.height == 0) throw std::invalid_argument("blood surface has no texels");
    if (surface.normals.size() != 2 * surface.texels()) throw std::invalid_argument("blood surface: 2 normal components per texel");
    if (storage == BloodStorage::Fp16 && !context.device().supportsStorage16Bit())
        throw std::runtime_error(std::string(context.device().properties().deviceName) +
                                 ": fp16 blood storage needs storageBuffer16BitAccess");
    const auto& device = context.device();
    auto& allocator = context.allocator();
    const VkDeviceSize texels = surface.texels();
    const VkDeviceSize tiles = VkDeviceSize{surface.tilesX()} * surface.tilesY();
    using vk::GpuBuffer, vk::MemoryUse;
    // Rounded up to whole words: vkCmdFillBuffer clears whole words.
    const VkDeviceSize amountBytes = (VkDeviceSize{bytesPerAmount(storage)} * texels + 3) / 4 * 4;
    amounts_ = GpuBuffer(device, allocator, amountBytes, kStorage, MemoryUse::DeviceLocal, "blood amounts");
    normals_ = GpuBuffer(device, allocator, 8 * texels, kStorage, MemoryUse::DeviceLocal, "blood normals");
    fluxes_ = GpuBuffer(device, allocator, 8 * texels, kStorage, MemoryUse::DeviceLocal, "blood fluxes");
    moving_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood moving tiles");
    active_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood active tiles");
    tileList_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood tile list");
    dispatch_ = GpuBuffer(device, allocator, sizeof(VkDispatchIndirectCommand), kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                          MemoryUse::DeviceLocal, "blood dispatch");
    stains_ = GpuBuffer(device, allocator, amountBytes, kStorage, MemoryUse::DeviceLocal, "blood stains");
    wet_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood wet tiles");
    frameList_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood frame list");
    frameDispatch_ = GpuBuffer(device, allocator, sizeof(VkDispatchIndirectCommand), kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                               MemoryUse::DeviceLocal, "blood frame dispatch");
    dirty_ = GpuBuffer(device, allocator, 4 * tiles, kStorage, MemoryUse::DeviceLocal, "blood dirty tiles");
    display_ = GpuBuffer(device, allocator, 4 * texels, kStorage, MemoryUse::DeviceLocal, "blood display");
    deposits_ = GpuBuffer(device, allocator, sizeof(gpu::BloodDepositHeader) + VkDeviceSize{SW_BLOOD_MAX_DEPOSITS} * sizeof(gpu::BloodDeposit),
                          kStorage, MemoryUse::DeviceLocal, "blood deposits");
    wetTileCount_ = GpuBuffer(device, allocator, sizeof(uint32_t), kStorage, MemoryUse::DeviceLocal, "blood wet tile count");
    activity_ = GpuBuffer(device, allocator, sizeof(Activity) * kActivitySlots, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          MemoryUse::HostReadback, "blood activity readback");
    std::memset(activity_.mapped(), 0, sizeof(Activity) * kActivitySlots);
    // The edge table, where the surface has seams; else one-word stand-ins that the
    // shaders, built without HAS_SEAMS, never read.
    const BloodSeamTable seams = buildSeamTable(surface);
    const auto tableBuffer = [&](const std::vector<uint32_t>& words, const char* name) {
        return GpuBuffer(device, allocator, std::max<VkDeviceSize>(16, 4 * words.size()), kStorage, MemoryUse::DeviceLocal, name);
    };
    seamSlots_ = tableBuffer(seams.texelSlots, "blood seam slots");
    seamSides_ = tableBuffer(seams.slotSides, "blood seam sides");
    tileSeams_ = tableBuffer(seams.tileSeams, "blood tile seams");
    vk::ImageDesc displayDesc;
    displayDesc.format = VK_FORMAT_R8G8B8A8_UNORM;
    displayDesc.width = surface.width;
    displayDesc.height = surface.height;
    displayDesc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    displayImage_ = vk::GpuImage(device, allocator, displayDesc, "blood display image");

    // Order matches the SW_BLOOD_BINDING_* numbers.
    set_ = std::make_unique<vk::StorageBufferSet>(
        context_,
        std::vector<VkBuffer>{amounts_.get(), normals_.get(), fluxes_.get(), moving_.get(), active_.get(),
                              tileList_.get(), dispatch_.get(), stains_.get(), wet_.get(), frameList_.get(),
                              frameDispatch_.get(), display_.get(), deposits_.get(), dirty_.get(), seamSlots_.get(),
                              seamSides_.get(), tileSeams_.get()},
        static_cast<uint32_t>(sizeof(gpu::BloodPushConstants)), "blood");
    auto defines = storageDefines(storage);
    if (!seams.empty()) defines.push_back({"HAS_SEAMS", ""});
    const std::string suffix = std::string(" (") + storageName(storage) + ")";
    tilesPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_tiles.comp", defines), "blood tiles" + suffix);
    fluxPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_flux.comp", defines), "blood flux" + suffix);
    gatherPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_gather.comp", defines), "blood gather" + suffix);
    markPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_mark.comp", defines), "blood mark" + suffix);
    wetTilesPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_frame_tiles.comp", defines), "blood wet tiles" + suffix);
    auto dirtyDefines = defines;
    dirtyDefines.push_back({"LIST_DIRTY", ""});
    dirtyTilesPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_frame_tiles.comp", dirtyDefines), "blood dirty tiles" + suffix);
    dryPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_dry.comp", defines), "blood dry" + suffix);
    displayPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_display.comp", defines), "blood display" + suffix);
    if (storage == BloodStorage::Fixed32) {
        depositPipeline_ = vk::createComputePipeline(context_, set_->layout(), compileSimsShader(context_.cacheDirectory(), "blood_deposit.comp", {}), "blood deposit");
        depositFlagsPipeline_ = vk::createComputePipeline(context_, set_->layout(),
                                                            compileSimsShader(context_.cacheDirectory(), "blood_deposit.comp", {{"DEPOSIT_FLAGS", ""}}),
                                                            "blood deposit flags");
    }

    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) {
        for (const GpuBuffer* buffer : {&amounts_, &fluxes_, &moving_, &active_, &tileList_, &stains_, &wet_, &frameList_,
                                        &display_, &deposits_, &dirty_, &wetTileCount_})
            vkCmdFillBuffer(cmd, buffer->get(), 0, VK_WHOLE_SIZE, 0);
        // y = z = 1 from now on; x is rewritten per substep (per frame pass for the frame list).
        vkCmdFillBuffer(cmd, dispatch_.get(), 0, VK_WHOLE_SIZE, 1);
        vkCmdFillBuffer(cmd, frameDispatch_.get(), 0, VK_WHOLE_SIZE, 1);
        vk::computeChainBarrier(device, cmd);
        // The display starts empty and readable, so a renderer may sample it before the first copy.
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vk::imageBarrier(device, cmd, displayImage_.get(), VK_IMAGE_ASPECT_COLOR_BIT, {},
                         {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
        const VkClearColorValue clear{};
        vkCmdClearColorImage(cmd, displayImage_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
        vk::imageBarrier(device, cmd, displayImage_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                         {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                         {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    });
    displayImage_.history().layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL; // and nothing pending: the commands finished
    setNormals(surface.normals);
    if (!seams.empty()) {
        upload(seams.texelSlots.data(), 4 * seams.texelSlots.size(), seamSlots_);
        upload(seams.slotSides.data(), 4 * seams.slotSides.size(), seamSides_);
        upload(seams.tileSeams.data(), 4 * seams.tileSeams.size(), tileSeams_);
    }
}

GpuBlood::~GpuBlood() = default;

void GpuBlood::upload(const void* data, VkDeviceSize bytes, const vk::GpuBuffer& target) {
    const auto& device = context_.device();
    vk::GpuBuffer staging(device, context_.allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::HostUpload,
                          "blood upload staging");
    std::memcpy(staging.mapped(), data, bytes);
    staging.flush(device);
    vk::OneShotCommands& commands = context_.commands();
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
    vk::OneShotCommands& commands = context_.commands();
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
    } else if (storage_ == BloodStorage::Fp16) {
        if (units.size() != surface_.texels()) throw std::invalid_argument("blood amounts: one per texel");
        std::vector<uint16_t> halves(units.size());
        std::transform(units.begin(), units.end(), halves.begin(),
                       [](double u) { return floatToHalf(static_cast<float>(u)); });
        upload(halves.data(), halves.size() * 2, amounts_);
        flagsStale_ = true;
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

// A per-texel field (the amounts or the stains) in units, whatever the storage.
std::vector<double> GpuBlood::unitsIn(const vk::GpuBuffer& field) {
    std::vector<double> units(surface_.texels());
    if (storage_ == BloodStorage::Fixed32) {
        std::vector<uint32_t> steps(units.size());
        download(steps.data(), steps.size() * 4, field);
        std::transform(steps.begin(), steps.end(), units.begin(), fromFixed);
    } else if (storage_ == BloodStorage::Fp16) {
        std::vector<uint16_t> halves(units.size());
        download(halves.data(), halves.size() * 2, field);
        std::transform(halves.begin(), halves.end(), units.begin(), [](uint16_t h) { return double{halfToFloat(h)}; });
    } else {
        std::vector<float> amounts(units.size());
        download(amounts.data(), amounts.size() * 4, field);
        std::copy(amounts.begin(), amounts.end(), units.begin());
    }
    return units;
}

std::vector<double> GpuBlood::amountsInUnits() { return unitsIn(amounts_); }

std::vector<uint32_t> GpuBlood::fixedStains() {
    if (storage_ != BloodStorage::Fixed32) throw std::logic_error("fixedStains of a float field");
    std::vector<uint32_t> steps(surface_.texels());
    download(steps.data(), steps.size() * 4, stains_);
    return steps;
}

std::vector<double> GpuBlood::stainsInUnits() { return unitsIn(stains_); }

BloodTotals GpuBlood::totals() {
    BloodTotals totals;
    for (double units : amountsInUnits()) totals.wet += units;
    for (double units : stainsInUnits()) totals.stain += units;
    return totals;
}

std::vector<uint32_t> GpuBlood::displayTexels() {
    vk::OneShotCommands& commands = context_.commands();
    commands.run([&](VkCommandBuffer cmd) { recordDisplayUpdate(cmd); });
    std::vector<uint32_t> texels(surface_.texels());
    download(texels.data(), texels.size() * 4, display_);
    return texels;
}

uint32_t GpuBlood::activeTileCount() {
    VkDispatchIndirectCommand command{};
    download(&command, sizeof command, dispatch_);
    return command.x;
}

void GpuBlood::recordSubstep(VkCommandBuffer cmd) {
    const auto& device = context_.device();
    const uint32_t tiles = surface_.tilesX() * surface_.tilesY();
    // The substep's number, for the hashed rounding: counted as recorded, so that the
    // CPU model, counting from the same start, draws the same bits.
    const uint32_t substep = substepsRecorded_++;
    vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, offsetof(gpu::BloodPushConstants, substep),
                       sizeof substep, &substep);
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

// The set and this pass's push constants, for the passes recorded after it.
void GpuBlood::bind(VkCommandBuffer cmd, const gpu::BloodPushConstants& push) const {
    const VkDescriptorSet descriptorSet = set_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set_->layout(), 0, 1, &descriptorSet, 0, nullptr);
    vkCmdPushConstants(cmd, set_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
}

// The flags follow the host's amounts and the threshold in use: stale after the host
// wrote amounts or the threshold changed.
bool GpuBlood::needsMark(double threshold) const { return flagsStale_ || threshold != markedThreshold_; }

void GpuBlood::marked(double threshold) {
    flagsStale_ = false;
    markedThreshold_ = threshold;
}

void GpuBlood::recordMark(VkCommandBuffer cmd) {
    // The flags and the display follow the host's amounts and this threshold.
    const auto& device = context_.device();
    vk::computeChainBarrier(device, cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, markPipeline_.get());
    vkCmdDispatch(cmd, surface_.tilesX(), surface_.tilesY(), 1);
    vk::computeChainBarrier(device, cmd);
}

// A once-a-frame pass: `lister` fills the frame list, `pass` runs over it indirectly.
void GpuBlood::recordFrameListPass(VkCommandBuffer cmd, VkPipeline lister, VkPipeline pass) {
    const auto& device = context_.device();
    const uint32_t tiles = surface_.tilesX() * surface_.tilesY();
    vkCmdFillBuffer(cmd, frameDispatch_.get(), 0, sizeof(uint32_t), 0);
    vk::computeChainBarrier(device, cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, lister);
    vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);
    vk::computeChainBarrier(device, cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass);
    vkCmdDispatchIndirect(cmd, frameDispatch_.get(), 0);
    vk::computeChainBarrier(device, cmd);
}

void GpuBlood::recordDrying(VkCommandBuffer cmd) {
    recordFrameListPass(cmd, wetTilesPipeline_.get(), dryPipeline_.get());
    // The list's length, before the next frame list overwrites it: recordActivity reports it.
    const VkBufferCopy count{0, 0, sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, frameDispatch_.get(), wetTileCount_.get(), 1, &count);
    vk::computeChainBarrier(context_.device(), cmd);
}

void GpuBlood::recordDisplayUpdate(VkCommandBuffer cmd) {
    vk::computeChainBarrier(context_.device(), cmd);
    bind(cmd, pushConstants(surface_, BloodParams{}, 0.0, 0));
    // Host amounts not yet marked: the mark pass writes the whole display (the next step
    // marks again, with its own threshold).
    if (flagsStale_) recordMark(cmd);
    recordFrameListPass(cmd, dirtyTilesPipeline_.get(), displayPipeline_.get());
}

// One frame: its substeps, then drying once (when on). The set is bound already.
void GpuBlood::recordFrameWork(VkCommandBuffer cmd, uint32_t substeps, bool dry) {
    for (uint32_t i = 0; i < substeps; ++i) recordSubstep(cmd);
    if (dry) recordDrying(cmd);
}

// A frame in a caller's command buffer: bound, marked where the flags are stale, then
// `substeps` substeps and drying by `dryFraction` (0: none).
void GpuBlood::recordFrameInto(VkCommandBuffer cmd, const BloodParams& params, double speedTimesDt, uint32_t substeps,
                               uint32_t dryFraction) {
    vk::computeChainBarrier(context_.device(), cmd); // after the last frame's passes and copies
    bind(cmd, pushConstants(surface_, params, speedTimesDt, dryFraction));
    if (needsMark(params.threshold)) recordMark(cmd);
    recordFrameWork(cmd, substeps, dryFraction != 0);
    marked(params.threshold);
}

void GpuBlood::recordFrame(VkCommandBuffer cmd, double dt, const BloodParams& params) {
    validate(params);
    const SubstepPlan plan = planSubsteps(dt, params.speed);
    recordFrameInto(cmd, params, plan.speedTimesDt, plan.count, dryFraction32(params.dryRate, dt));
}

bool GpuBlood::recordDryingFrame(VkCommandBuffer cmd, double dt, const BloodParams& params) {
    validate(params);
    const uint32_t dryFraction = dryFraction32(params.dryRate, dt);
    if (dryFraction == 0) return false;
    recordFrameInto(cmd, params, 0.0, 0, dryFraction);
    return true;
}

void GpuBlood::recordDeposits(VkCommandBuffer cmd, const BloodDepositSource& source, const BloodParams& params) {
    if (storage_ != BloodStorage::Fixed32)
        throw std::runtime_error("GpuBlood::recordDeposits: only the fixed-point storage conserves deposits exactly");
    validate(params);
    const auto& device = context_.device();
    const uint32_t capacity = std::min(source.capacity, SW_BLOOD_MAX_DEPOSITS);
    if (capacity == 0) return;
    gpu::BloodPushConstants push = pushConstants(surface_, params, 0.0, 0);
    push.surface = source.surface;
    push.depositCapacity = capacity;
    vk::computeChainBarrier(device, cmd); // the particle step's writes before the copies read them
    const VkBufferCopy count{source.countOffset, offsetof(gpu::BloodDepositHeader, count), sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, source.counts, deposits_.get(), 1, &count);
    const VkBufferCopy list{0, sizeof(gpu::BloodDepositHeader), VkDeviceSize{capacity} * sizeof(gpu::BloodDeposit)};
    vkCmdCopyBuffer(cmd, source.deposits, deposits_.get(), 1, &list);
    vk::computeChainBarrier(device, cmd);
    bind(cmd, push);
    if (needsMark(params.threshold)) recordMark(cmd);
    marked(params.threshold);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, depositPipeline_.get());
    vkCmdDispatch(cmd, (capacity + 63) / 64, 1, 1);
    vk::computeChainBarrier(device, cmd); // every deposit landed before the flags read the texels
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, depositFlagsPipeline_.get());
    vkCmdDispatch(cmd, (capacity + 63) / 64, 1, 1);
    vk::computeChainBarrier(device, cmd);
}

void GpuBlood::recordDisplayCopy(VkCommandBuffer cmd) {
    recordDisplayUpdate(cmd);
    vk::computeChainBarrier(context_.device(), cmd); // the display pass's writes before the copy reads them
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {surface_.width, surface_.height, 1};
    vkCmdCopyBufferToImage(cmd, display_.get(), displayImage_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void GpuBlood::recordActivity(VkCommandBuffer cmd, uint32_t slot) {
    if (slot >= kActivitySlots) throw std::out_of_range("GpuBlood::recordActivity: slot " + std::to_string(slot));
    const auto& device = context_.device();
    vk::computeChainBarrier(device, cmd); // the last tile pass counted into dispatch_
    const VkDeviceSize entry = sizeof(Activity) * slot;
    const VkBufferCopy moving{0, entry + offsetof(Activity, movingTiles), sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, dispatch_.get(), activity_.get(), 1, &moving);
    const VkBufferCopy wet{0, entry + offsetof(Activity, wetTiles), sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, wetTileCount_.get(), activity_.get(), 1, &wet);
    vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
}

GpuBlood::Activity GpuBlood::activityAt(uint32_t slot) const {
    if (slot >= kActivitySlots) throw std::out_of_range("GpuBlood::activityAt: slot " + std::to_string(slot));
    activity_.invalidate(context_.device());
    Activity activity;
    std::memcpy(&activity, static_cast<const char*>(activity_.mapped()) + sizeof(Activity) * slot, sizeof activity);
    return activity;
}

BloodRun GpuBlood::advance(double dt, const BloodParams& params, uint32_t frames) {
    validate(params);
    const SubstepPlan plan = planSubsteps(dt, params.speed);
    const uint32_t dryFraction = dryFraction32(params.dryRate, dt);
    const bool dry = dryFraction != 0;
    BloodRun run;
    const uint32_t totalFrames = (plan.count > 0 || dry) ? frames : 0;
    const auto& device = context_.device();
    const gpu::BloodPushConstants push = pushConstants(surface_, params, plan.speedTimesDt, dryFraction);
    const bool mark = needsMark(params.threshold);
    if (totalFrames == 0 && !mark) return run;

    // Whole frames per submission, about kSubstepsPerSubmission substeps each.
    const uint32_t framesPerSubmission = std::max(1u, kSubstepsPerSubmission / std::max(plan.count, 1u));
    vk::OneShotCommands& commands = context_.commands();
    vk::GpuTimer timer(device, "blood timer");
    uint32_t done = 0;
    bool first = true;
    while (first || done < totalFrames) {
        const uint32_t count = std::min(framesPerSubmission, totalFrames - done);
        commands.run([&](VkCommandBuffer cmd) {
            bind(cmd, push);
            if (first && mark) recordMark(cmd);
            timer.reset(cmd);
            timer.begin(cmd, "blood substeps");
            for (uint32_t i = 0; i < count; ++i) recordFrameWork(cmd, plan.count, dry);
            timer.end(cmd);
        });
        for (const auto& time : timer.read()) run.gpuMilliseconds += time.milliseconds;
        done += count;
        first = false;
    }
    marked(params.threshold);
    run.substeps = plan.count * totalFrames;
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
        // Held below the texel capacity like every other inflow, so no amount can wrap.
        const uint32_t room = texel < SW_BLOOD_TEXEL_CAPACITY - 1 ? SW_BLOOD_TEXEL_CAPACITY - 1 - texel : 0u;
        const uint32_t steps = std::min(toFixed(deposit.amount), room);
        texel += steps;
        added += steps;
    }
    setFixedAmounts(field);
    return added;
}

} // namespace sw::sims
