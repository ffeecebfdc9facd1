// The Vulkan backend on the real device (lavapipe in CI), validation layer on.
#include "context.hpp"
#include "frame_ring.hpp"
#include "resources.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace sw::vk;

namespace {

ContextOptions validated(fs::path cache = {}) {
    ContextOptions options;
    options.validation = true;
    options.cacheDirectory = std::move(cache);
    return options;
}

TEST(Allocator, SubAllocatesManyBuffersFromOneBlock) {
    Context context(validated());
    const auto before = context.allocator().stats().deviceAllocations;
    std::vector<GpuBuffer> buffers;
    for (int i = 0; i < 200; ++i)
        buffers.emplace_back(context.device(), context.allocator(), 4096 + i * 16, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                             MemoryUse::DeviceLocal, "buffer " + std::to_string(i));
    EXPECT_LE(context.allocator().stats().deviceAllocations - before, 1u);
    EXPECT_EQ(context.allocator().stats().liveAllocations, 200u);
    buffers.clear();
    EXPECT_EQ(context.allocator().stats().liveAllocations, 0u);
    EXPECT_EQ(context.validationMessages(), 0);
}

// Freed ranges join their free neighbours: after many small buffers are freed in an
// interleaved order, the block holds one resource as large as itself, with no new device
// allocation. Without coalescing the free list would be sixty-four 16 KiB pieces.
TEST(Allocator, FreedNeighboursCoalesceIntoRoomForOneLargeResource) {
    Context context(validated());
    constexpr VkDeviceSize kBlock = VkDeviceSize{1} << 20, kPiece = kBlock / 64;
    Allocator allocator(context.device(), kBlock);
    std::vector<GpuBuffer> pieces;
    for (int i = 0; i < 64; ++i)
        pieces.emplace_back(context.device(), allocator, kPiece, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostUpload,
                            "piece " + std::to_string(i));
    ASSERT_EQ(allocator.stats().deviceAllocations, 1u) << "the pieces fill one block exactly";
    for (size_t i = 1; i < pieces.size(); i += 2) pieces[i] = GpuBuffer(); // every other piece first
    EXPECT_EQ(allocator.stats().largestFreeRange, kPiece) << "no two free pieces touch yet";
    pieces.clear();
    EXPECT_EQ(allocator.stats().largestFreeRange, kBlock);
    GpuBuffer whole(context.device(), allocator, kBlock, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostUpload, "whole");
    EXPECT_EQ(allocator.stats().deviceAllocations, 1u) << "the whole block was free again in one range";
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST(Allocator, LargeResourceGetsItsOwnBlockAndMappedMemoryWorks) {
    Context context(validated());
    GpuBuffer big(context.device(), context.allocator(), VkDeviceSize{80} << 20, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                  MemoryUse::HostUpload, "big");
    ASSERT_NE(big.mapped(), nullptr);
    static_cast<uint8_t*>(big.mapped())[big.size() - 1] = 7;
    EXPECT_GE(context.allocator().stats().reservedBytes, VkDeviceSize{80} << 20);
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST(Allocator, MovedBufferFreesOnce) {
    Context context(validated());
    GpuBuffer a(context.device(), context.allocator(), 1024, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::HostUpload, "a");
    GpuBuffer b = std::move(a);
    EXPECT_EQ(a.get(), VkBuffer(VK_NULL_HANDLE));
    EXPECT_NE(b.get(), VkBuffer(VK_NULL_HANDLE));
    EXPECT_EQ(context.allocator().stats().liveAllocations, 1u);
}

TEST(PipelineCache, SavedAndReloadedForTheSameDeviceOnly) {
    const fs::path dir = fs::temp_directory_path() / "sw-pipeline-cache-test";
    fs::remove_all(dir);
    { Context context(validated(dir)); EXPECT_FALSE(context.pipelineCache().loadedFromDisk()); }
    ASSERT_TRUE(fs::exists(dir / "pipelines.bin"));
    { Context context(validated(dir)); EXPECT_TRUE(context.pipelineCache().loadedFromDisk()); }
    // Another driver version in our header: the blob must not be handed to the driver.
    {
        std::fstream file(dir / "pipelines.bin", std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(12); // magic, vendorID, deviceID, then driverVersion
        const uint32_t other = 0xdeadbeef;
        file.write(reinterpret_cast<const char*>(&other), sizeof other);
    }
    { Context context(validated(dir)); EXPECT_FALSE(context.pipelineCache().loadedFromDisk()); }
    fs::remove_all(dir);
}

// A damaged cache file (a byte of the driver's blob or of the checksum flipped, cut short)
// is never handed to the driver: it starts empty, with one warning naming the file, and
// the next run finds a good file again.
TEST(PipelineCache, ADamagedFileIsNeverHandedToTheDriver) {
    const fs::path dir = fs::temp_directory_path() / ("sw-pipeline-cache-damage-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const fs::path file = dir / "pipelines.bin";
    { Context context(validated(dir)); }
    ASSERT_TRUE(fs::exists(file));
    const auto size = fs::file_size(file);
    ASSERT_GT(size, 48u); // our header (40 bytes), the blob, the checksum (8)
    const auto flipAt = [&](std::streamoff offset) {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(offset);
        const char byte = static_cast<char>(f.get());
        f.seekp(offset);
        f.put(static_cast<char>(byte ^ 0x20));
    };
    const std::vector<std::pair<const char*, std::function<void()>>> damages{
        {"our header's magic", [&] { flipAt(1); }},
        {"the device UUID in our header", [&] { flipAt(20); }},
        {"the blob", [&] {
             std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
             f.seekp(44);
             f.put('\x5a');
         }},
        {"the checksum", [&] {
             std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
             f.seekg(static_cast<std::streamoff>(size - 1));
             const char last = static_cast<char>(f.get());
             f.seekp(static_cast<std::streamoff>(size - 1));
             f.put(static_cast<char>(last ^ 1));
         }},
        {"cut short", [&] { fs::resize_file(file, size - 3); }},
        {"emptied", [&] { std::ofstream(file, std::ios::binary | std::ios::trunc); }},
    };
    for (const auto& [what, damage] : damages) {
        { Context context(validated(dir)); ASSERT_TRUE(context.pipelineCache().loadedFromDisk()) << what; }
        damage();
        ::testing::internal::CaptureStderr();
        bool loaded = true;
        { Context context(validated(dir)); loaded = context.pipelineCache().loadedFromDisk(); }
        const std::string printed = ::testing::internal::GetCapturedStderr();
        EXPECT_FALSE(loaded) << what;
        EXPECT_NE(printed.find("warning: " + file.string()), std::string::npos) << what << ": " << printed;
    }
    fs::remove_all(dir);
}

TEST(Device, UnknownDeviceNameIsAClearError) {
    ContextOptions options = validated();
    options.deviceName = "no such device 12345";
    try {
        Context context(options);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("no such device 12345"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("devices present"), std::string::npos) << error.what();
    }
}

TEST(Device, ValidationMessagesAreCounted) {
    Context context(validated());
    ASSERT_TRUE(context.instance().validationEnabled());
    // A deliberate misuse: a zero-sized buffer is invalid usage, so the messenger must see it.
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    ::testing::internal::CaptureStderr();
    const VkResult result = vkCreateBuffer(context.device().get(), &info, nullptr, &buffer);
    const std::string printed = ::testing::internal::GetCapturedStderr();
    if (result == VK_SUCCESS) vkDestroyBuffer(context.device().get(), buffer, nullptr);
    EXPECT_GE(context.validationMessages(), 1);
    EXPECT_NE(printed.find("[vulkan error]"), std::string::npos);
}

} // namespace

namespace {

// `frames` frames of one timed pass each, named "frame N", then every one of them waited for.
void submitNamedFrames(FrameRing& ring, size_t frames) {
    for (size_t i = 0; i < frames; ++i) {
        FrameSlot& slot = ring.begin();
        slot.timer->reset(slot.cmd);
        slot.timer->begin(slot.cmd, "frame " + std::to_string(i));
        slot.timer->end(slot.cmd);
        ring.submit(slot);
    }
    ring.waitAll();
}

TEST(FrameRing, KeepsTheLastFramesTimingsNotEveryFramesForEver) {
    // Hours of play must not hold every frame's timings: the ring keeps the window it was
    // asked for (the default's, and a small one that wraps more than once).
    Context context(validated());
    for (const size_t kept : {FrameRing::kHistoryFrames, size_t{3}}) {
        FrameRing ring(context.device(), 2, kept);
        const size_t frames = kept * 2 + 2;
        submitNamedFrames(ring, frames);
        const auto history = ring.history();
        ASSERT_EQ(history.size(), kept);
        // Oldest first, each once: the ring wraps in place and reads back in order.
        for (size_t i = 0; i < history.size(); ++i) {
            ASSERT_EQ(history[i].size(), 1u) << i;
            EXPECT_EQ(history[i].front().name, "frame " + std::to_string(frames - kept + i)) << kept << " kept, " << i;
        }
    }
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST(FrameRing, ARingAskedForNoHistoryKeepsOnlyTheLastFramesTimings) {
    // A window's ring, or the soak's: nobody reads a history, so none is kept.
    Context context(validated());
    FrameRing ring(context.device(), 2);
    submitNamedFrames(ring, 5);
    EXPECT_TRUE(ring.history().empty());
    ASSERT_EQ(ring.lastTimes().size(), 1u);
    EXPECT_EQ(ring.lastTimes().front().name, "frame 4");
    EXPECT_EQ(context.validationMessages(), 0);
}

} // namespace

namespace {

TEST(Allocator, AResourceThatDoesNotFitTheHeapIsRefusedByName) {
    // Never asked of the driver: a clear error naming the resource, the sizes and the heap.
    Context context(validated());
    const VkDeviceSize heap = context.device().memoryProperties().memoryHeaps[0].size;
    const VkDeviceSize part = heap / 8 * 3; // two fit, a third does not
    std::vector<GpuBuffer> held;
    for (int i = 0; i < 2; ++i)
        held.emplace_back(context.device(), context.allocator(), part, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                          MemoryUse::DeviceLocal, "part " + std::to_string(i));
    try {
        GpuBuffer third(context.device(), context.allocator(), part, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal,
                        "the third part");
        FAIL() << "three eighths of the heap three times over were allocated";
    } catch (const DeviceMemoryError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("the third part: "), std::string::npos) << message;
        EXPECT_NE(message.find("does not fit"), std::string::npos) << message;
        EXPECT_NE(message.find("heap 0 holds"), std::string::npos) << message;
    }
    held.clear();
    GpuBuffer again(context.device(), context.allocator(), part, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal,
                    "after the others were freed");
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST(Allocator, ADeviceMemoryLimitMakesEveryHeapLookThatSmall) {
    // --device-memory: a card with 8 MiB; blocks shrink to what is left, then a resource is refused.
    ContextOptions options = validated();
    options.deviceMemoryLimit = VkDeviceSize{8} << 20;
    Context context(options);
    const VkDeviceSize mib = VkDeviceSize{1} << 20;
    GpuBuffer first(context.device(), context.allocator(), 5 * mib, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal,
                    "five of the eight");
    EXPECT_LE(context.allocator().stats().reservedBytes, 8 * mib) << "a block larger than the limit was taken";
    try {
        GpuBuffer second(context.device(), context.allocator(), 4 * mib, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                         MemoryUse::DeviceLocal, "four more");
        FAIL() << "9 MiB were allocated under an 8 MiB limit";
    } catch (const DeviceMemoryError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("four more: 4.0 MiB of device memory does not fit (heap 0 holds 8.0 MiB under the limit"),
                  std::string::npos)
            << message;
    }
    GpuBuffer small(context.device(), context.allocator(), 2 * mib, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal,
                    "two that fit");
    EXPECT_EQ(context.validationMessages(), 0);
}

} // namespace
