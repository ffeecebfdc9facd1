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

    // Adds a pass that copies `color` into the host-visible `readback`, and exports it.
    static void copyToHost(GraphBuilder& builder, ImageRef color, vk::GpuBuffer& readback, VkExtent2D size) {
        PassBuilder copy = builder.addPass("copy", PassKind::Transfer);
        copy.read(color, Use::TransferSource);
        BufferRef host = builder.importBuffer("readback", {readback.get(), readback.size(), &readback.history()});
        host = copy.write(host, Use::TransferDestination);
        copy.record([color, host, size](PassContext& pass) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {size.width, size.height, 1};
            vkCmdCopyImageToBuffer(pass.cmd(), pass.image(color), pass.layout(color), pass.buffer(host), 1, &region);
        });
        builder.exportBuffer(host, Use::HostRead);
    }
};

TEST_F(GraphRecord, AClearThenACopyReachTheHostWithoutAValidationMessage) {
    const VkExtent2D size{8, 4};
    vk::GpuBuffer readback(context.device(), context.allocator(), size.width * size.height * 4,
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "readback");
    for (int frame = 0; frame < 3; ++frame) { // later frames reuse the transient, from the state the last left
        GraphBuilder& builder = graph.begin(size);
        ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
        PassBuilder clear = builder.addPass("clear", PassKind::Graphics);
        const VkClearColorValue value{{0.0f, 0.5f, 1.0f, float(frame) / 4.0f}};
        color = clear.color(color, Load::Clear, value);
        copyToHost(builder, color, readback, size);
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

// More passes than a query block holds, in one rendering (their queries reset before it
// begins) and each in its own (reset where a block is first reached).
TEST_F(GraphRecord, EveryPassIsTimedHoweverManyThereAre) {
    constexpr int kPasses = 3 * vk::GpuTimer::kPassesPerBlock + 5;
    for (const bool shared : {true, false}) {
        GraphBuilder& builder = graph.begin({4, 4});
        ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
        for (int p = 0; p < kPasses; ++p) {
            PassBuilder pass = builder.addPass("pass " + std::to_string(p), PassKind::Graphics);
            color = pass.color(color, p == 0 || !shared ? Load::Clear : Load::Keep);
            pass.hasSideEffects();
        }
        builder.exportImage(color, Use::TransferSource);
        run();
        const std::string listing = graph.describe();
        EXPECT_EQ(listing.find("continues the rendering") != std::string::npos, shared) << listing;
        const std::vector<vk::PassTime>& times = ring.lastTimes();
        ASSERT_EQ(times.size(), size_t(kPasses));
        for (int p = 0; p < kPasses; ++p) EXPECT_EQ(times[size_t(p)].name, "pass " + std::to_string(p));
    }
    EXPECT_EQ(context.validationMessages(), 0);
}

TEST_F(GraphRecord, ATimerWithoutReserveResetsEachBlockWhereItIsFirstReached) {
    constexpr int kPasses = 2 * vk::GpuTimer::kPassesPerBlock + 3;
    vk::FrameSlot& slot = ring.begin();
    for (int p = 0; p < kPasses; ++p) {
        slot.timer->begin(slot.cmd, "step " + std::to_string(p));
        slot.timer->end(slot.cmd);
    }
    ring.submit(slot);
    ring.waitAll(); // and reads the frame's times
    const std::vector<vk::PassTime>& times = ring.lastTimes();
    ASSERT_EQ(times.size(), size_t(kPasses));
    EXPECT_EQ(times.back().name, "step " + std::to_string(kPasses - 1));
    EXPECT_EQ(context.validationMessages(), 0);
}

// After a shared rendering that wrote depth, another rendering tests it. The core
// layer checks at submission that every attachment is in the layout its rendering
// says, with the depth kept in its drawing layout through the shared rendering; the
// listing shows the wait for the depth writes. (This layer's synchronisation validation
// does not follow dynamic rendering's load and store ops: the plan test checks the
// barrier exactly.)
TEST_F(GraphRecord, ARenderingAfterASharedOneWaitsForItsDepthWrites) {
    for (int frame = 0; frame < 2; ++frame) {
        GraphBuilder& builder = graph.begin({8, 8});
        ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
        ImageRef depth = builder.createImage("depth", {VK_FORMAT_D32_SFLOAT});
        ImageRef hud = builder.createImage("hud", {VK_FORMAT_R8G8B8A8_UNORM});
        PassBuilder lit = builder.addPass("lit", PassKind::Graphics);
        color = lit.color(color, Load::Clear);
        depth = lit.depth(depth, Load::Clear, 0.25f);
        PassBuilder film = builder.addPass("film", PassKind::Graphics);
        color = film.color(color);
        film.depthReadOnly(depth);
        PassBuilder overlay = builder.addPass("overlay", PassKind::Graphics);
        overlay.sample(color);
        overlay.depthReadOnly(depth);
        hud = overlay.color(hud, Load::Clear);
        builder.exportImage(hud, Use::TransferSource);
        run();
        const std::string listing = graph.describe();
        EXPECT_NE(listing.find("continues the rendering 'lit' began"), std::string::npos) << listing;
        const std::string overlayPart = listing.substr(listing.find("overlay (graphics)"));
        EXPECT_NE(overlayPart.find("barrier depth: depth tests (depth write) -> depth tests (depth read)"), std::string::npos)
            << listing;
    }
    EXPECT_EQ(context.validationMessages(), 0);
}

// Three passes in one rendering, each clearing its own band: all three arrive, each
// timed, with no barrier and no end of the rendering between them.
TEST_F(GraphRecord, PassesThatShareARenderingEachDrawIntoIt) {
    const VkExtent2D size{6, 2};
    vk::GpuBuffer readback(context.device(), context.allocator(), size.width * size.height * 4,
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "readback");
    GraphBuilder& builder = graph.begin(size);
    ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
    ImageRef depth = builder.createImage("depth", {VK_FORMAT_D32_SFLOAT});
    PassBuilder first = builder.addPass("first", PassKind::Graphics);
    color = first.color(color, Load::Clear);
    depth = first.depth(depth, Load::Clear);
    for (uint32_t band = 1; band < 3; ++band) {
        PassBuilder pass = builder.addPass("band " + std::to_string(band), PassKind::Graphics);
        color = pass.color(color);
        pass.depthReadOnly(depth);
        pass.record([band](PassContext& recording) {
            VkClearAttachment clear{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
            clear.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
            clear.clearValue.color.float32[band - 1] = 1.0f;
            const VkClearRect rect{{{int32_t(band * 2), 0}, {2, 2}}, 0, 1};
            vkCmdClearAttachments(recording.cmd(), 1, &clear, 1, &rect);
        });
    }
    copyToHost(builder, color, readback, size);
    run();
    EXPECT_NE(graph.describe().find("continues the rendering 'first' began"), std::string::npos) << graph.describe();
    readback.invalidate(context.device());
    const auto* pixels = static_cast<const uint8_t*>(readback.mapped());
    const auto red = [&](uint32_t x) { return pixels[4 * (size.width + x)]; }; // the second row
    const auto green = [&](uint32_t x) { return pixels[4 * (size.width + x) + 1]; };
    EXPECT_EQ(red(0), 0);
    EXPECT_EQ(red(2), 255);
    EXPECT_EQ(green(4), 255);
    EXPECT_EQ(green(2), 0);
    ASSERT_EQ(ring.lastTimes().size(), 4u);
    EXPECT_EQ(ring.lastTimes()[1].name, "band 1");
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

TEST_F(GraphRecord, ATransientNoFrameAsksForAnyMoreIsReleased) {
    // A post effect switched off: its image is not declared again, and its memory returns
    // once no frame in flight can use it; switched on again, it is made anew.
    const auto frame = [&](bool withGlow) {
        GraphBuilder& builder = graph.begin({64, 64});
        ImageRef color = builder.createImage("colour", {VK_FORMAT_R8G8B8A8_UNORM});
        color = builder.addPass("lit", PassKind::Graphics).color(color, Load::Clear);
        if (withGlow) {
            ImageRef glow = builder.createImage("glow", {VK_FORMAT_R8G8B8A8_UNORM});
            PassBuilder bright = builder.addPass("glow", PassKind::Graphics);
            bright.sample(color);
            builder.exportImage(bright.color(glow, Load::Clear), Use::TransferSource);
        }
        builder.exportImage(color, Use::TransferSource);
        run();
    };
    frame(true);
    ASSERT_EQ(graph.transientImagesHeld(), 2u);
    const VkDeviceSize withGlow = context.allocator().stats().usedBytes;
    for (uint64_t i = 0; i < TransientPool::kReleaseAfterUnusedFrames; ++i) frame(false);
    EXPECT_EQ(graph.transientImagesHeld(), 2u) << "kept while a pass may skip a few frames";
    for (uint32_t i = 0; i < 4; ++i) frame(false);
    EXPECT_EQ(graph.transientImagesHeld(), 1u);
    EXPECT_LT(context.allocator().stats().usedBytes, withGlow) << "its memory went back";
    frame(true);
    EXPECT_EQ(graph.transientImagesHeld(), 2u);
    EXPECT_EQ(graph.transientImagesCreated(), 3u);
    EXPECT_EQ(context.validationMessages(), 0);
}

} // namespace
} // namespace sw::graph
