// The frame graph recorded on the device (lavapipe in CI) with validation and
// synchronisation validation on: what it draws arrives, every pass is timed however
// many there are, and transients follow the output's size.
#include "frame_graph.hpp"

#include "context.hpp"
#include "frame_ring.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace sw::graph {
namespace {

vk::ContextOptions validated() {
    vk::ContextOptions options;
    options.validation = true;
    return options;
}

class GraphRecord : public ::testing::Test {
protected:
    vk::Context context{validated()};
    vk::FrameRing ring{context.device(), 2};
    FrameGraph graph{context, 2};

    // Records the declared frame into the next slot, submits it and waits.
    void run() {
        vk::FrameSlot& slot = ring.begin();
        graph.execute(slot.cmd, ring.index(), slot.timer.get());
        ring.submit(slot);
        ring.waitAll();
    }
};

TEST_F(GraphRecord, AClearThenACopyReachTheHostWithoutAValidationMessage) {
    const VkExtent2D size{8, 4};
    vk::GpuBuffer readback(context.device(), context.allocator(), size.width * size.height * 4,
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "readback");
    for (int frame = 0; frame < 3; ++frame) { // later frames reuse the transient, from the state the last left
        GraphBuilder& builder = graph.begin(size);
        ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
        BufferRef host = builder.importBuffer("readback", {readback.get(), readback.size(), &readback.history()});
        PassBuilder clear = builder.addPass("clear", PassKind::Graphics);
        const VkClearColorValue value{{0.0f, 0.5f, 1.0f, float(frame) / 4.0f}};
        color = clear.color(color, Load::Clear, value);
        PassBuilder copy = builder.addPass("copy", PassKind::Transfer);
        copy.read(color, Use::TransferSource);
        host = copy.write(host, Use::TransferDestination);
        copy.record([color, host, size](PassContext& pass) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {size.width, size.height, 1};
            vkCmdCopyImageToBuffer(pass.cmd(), pass.image(color), pass.layout(color), pass.buffer(host), 1, &region);
        });
        builder.exportBuffer(host, Use::HostRead);
        run();
        readback.invalidate(context.device());
        const auto* pixels = static_cast<const uint8_t*>(readback.mapped());
        EXPECT_EQ(pixels[0], 0);
        EXPECT_EQ(pixels[1], 128);
        EXPECT_EQ(pixels[2], 255);
        EXPECT_EQ(pixels[3], static_cast<uint8_t>(frame * 64));
        EXPECT_EQ(std::memcmp(pixels, pixels + 4 * (size.width * size.height - 1), 4), 0);
    }
    EXPECT_EQ(graph.transientImagesCreated(), 1u);
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST_F(GraphRecord, EveryPassIsTimedHoweverManyThereAre) {
    constexpr int kPasses = 3 * vk::GpuTimer::kPassesPerBlock + 5;
    GraphBuilder& builder = graph.begin({4, 4});
    ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
    for (int p = 0; p < kPasses; ++p)
        color = builder.addPass("pass " + std::to_string(p), PassKind::Graphics).color(color, p == 0 ? Load::Clear : Load::Keep);
    builder.exportImage(color, Use::TransferSource);
    run();
    const std::vector<vk::PassTime>& times = ring.lastTimes();
    ASSERT_EQ(times.size(), size_t(kPasses));
    for (int p = 0; p < kPasses; ++p) EXPECT_EQ(times[size_t(p)].name, "pass " + std::to_string(p));
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST_F(GraphRecord, TransientsFollowTheOutputSize) {
    for (uint32_t width : {16u, 16u, 32u, 32u, 8u}) {
        GraphBuilder& builder = graph.begin({width, width / 2});
        ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
        ImageRef half = builder.createImage("half", {VK_FORMAT_R8G8B8A8_UNORM, 0.5f});
        color = builder.addPass("lit", PassKind::Graphics).color(color, Load::Clear);
        PassBuilder down = builder.addPass("down", PassKind::Graphics);
        down.sample(color);
        half = down.color(half, Load::Clear);
        down.record([half, width](PassContext& pass) {
            EXPECT_EQ(pass.area().width, width / 2);
            EXPECT_EQ(pass.extent(half).height, width / 4);
            EXPECT_EQ(pass.layout(half), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        });
        builder.exportImage(half, Use::TransferSource);
        run();
    }
    EXPECT_EQ(graph.transientImagesCreated(), 6u); // two per size: 16, 32, 8
    EXPECT_EQ(context.validationMessages(), 0);
}

} // namespace
} // namespace sw::graph
