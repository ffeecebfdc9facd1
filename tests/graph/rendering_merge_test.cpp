// Consecutive graphics passes over the same attachments share one rendering: which ones
// may, where their barriers go, and what the shared rendering stores.
#include "graph_builder.hpp"
#include "graph_plan.hpp"

#include <gtest/gtest.h>

namespace sw::graph {
namespace {

constexpr ImageInfo kColor{VK_FORMAT_R8G8B8A8_SRGB};
constexpr ImageInfo kDepth{VK_FORMAT_D32_SFLOAT};

const PlannedPass& planned(const GraphDecl& decl, const FramePlan& plan, const std::string& name) {
    for (const PlannedPass& pass : plan.passes)
        if (decl.passes[pass.pass].name == name) return pass;
    throw std::runtime_error("no planned pass " + name);
}

bool hasBarrierFor(const PlannedPass& pass, uint32_t resource) {
    for (const PlannedBarrier& barrier : pass.barriers)
        if (barrier.resource == resource) return true;
    return false;
}

// A compute pass fills a display image and an instance buffer; lit clears colour and
// depth; a film samples the display and tests depth; blended draws read the instances.
struct SceneFrame {
    GraphBuilder graph{{64, 32}};
    ImageRef color, depth, display;
    BufferRef instances;
    explicit SceneFrame(bool softParticles = false) {
        display = graph.createImage("blood display", kColor);
        instances = graph.createBuffer("instances", 1024);
        PassBuilder simulate = graph.addPass("simulate", PassKind::Compute);
        display = simulate.write(display, Use::StorageWrite);
        instances = simulate.write(instances, Use::StorageWrite);
        color = graph.createImage("scene colour", kColor);
        depth = graph.createImage("scene depth", kDepth);
        PassBuilder lit = graph.addPass("lit", PassKind::Graphics);
        color = lit.color(color, Load::Clear);
        depth = lit.depth(depth, Load::Clear);
        PassBuilder film = graph.addPass("film", PassKind::Graphics);
        color = film.color(color);
        film.depthReadOnly(depth);
        film.sample(display);
        PassBuilder blended = graph.addPass("transparent", PassKind::Graphics);
        color = blended.color(color);
        blended.depthReadOnly(depth);
        if (softParticles) blended.sample(depth);
        blended.read(instances, Use::VertexInput);
    }
};

TEST(RenderingMerge, TheFilmAndTheBlendedDrawsContinueTheLitRendering) {
    SceneFrame frame;
    frame.graph.exportImage(frame.color, Use::TransferSource);
    const GraphDecl& decl = frame.graph.decl();
    const FramePlan plan = planFrame(decl);
    const PlannedPass& lit = planned(decl, plan, "lit");
    const PlannedPass& film = planned(decl, plan, "film");
    const PlannedPass& blended = planned(decl, plan, "transparent");
    EXPECT_FALSE(lit.continuesRendering);
    EXPECT_TRUE(film.continuesRendering);
    EXPECT_TRUE(blended.continuesRendering);
    // Nothing inside the rendering: the display's and the instances' barriers come before it.
    EXPECT_TRUE(film.barriers.empty());
    EXPECT_TRUE(blended.barriers.empty());
    ASSERT_TRUE(hasBarrierFor(lit, frame.display.resource));
    ASSERT_TRUE(hasBarrierFor(lit, frame.instances.resource));
    for (const PlannedBarrier& barrier : lit.barriers)
        if (barrier.resource == frame.display.resource) {
            EXPECT_EQ(barrier.newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            EXPECT_EQ(barrier.dstStages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
        }
    // The depth stays in the layout lit drew it in, and the film finds the display readable.
    ASSERT_TRUE(film.depth);
    EXPECT_EQ(film.depth->layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(film.depth->layout, lit.depth->layout);
    bool displayReadable = false;
    for (const auto& [resource, layout] : film.layouts)
        if (resource == frame.display.resource) displayReadable = layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    EXPECT_TRUE(displayReadable);
    // The rendering's end: the colour is copied afterwards, the depth read by nothing after it.
    EXPECT_EQ(lit.colors[0].load, VK_ATTACHMENT_LOAD_OP_CLEAR);
    EXPECT_EQ(lit.colors[0].store, VK_ATTACHMENT_STORE_OP_STORE);
    EXPECT_EQ(lit.depth->store, VK_ATTACHMENT_STORE_OP_DONT_CARE);
}

TEST(RenderingMerge, ADepthReadAfterTheGroupIsStored) {
    SceneFrame frame;
    ImageRef post = frame.graph.createImage("post colour", kColor);
    PassBuilder edges = frame.graph.addPass("edges", PassKind::Graphics);
    edges.sample(frame.color);
    edges.sample(frame.depth);
    post = edges.color(post, Load::Discard);
    frame.graph.exportImage(post, Use::TransferSource);
    const GraphDecl& decl = frame.graph.decl();
    const FramePlan plan = planFrame(decl);
    const PlannedPass& lit = planned(decl, plan, "lit");
    EXPECT_EQ(lit.depth->store, VK_ATTACHMENT_STORE_OP_STORE);
    EXPECT_EQ(lit.colors[0].store, VK_ATTACHMENT_STORE_OP_STORE);
    // Other attachments: a rendering of its own, after the barriers that end the group's writes.
    const PlannedPass& edgePass = planned(decl, plan, "edges");
    EXPECT_FALSE(edgePass.continuesRendering);
    EXPECT_TRUE(hasBarrierFor(edgePass, frame.color.resource));
    EXPECT_TRUE(hasBarrierFor(edgePass, frame.depth.resource));
}

TEST(RenderingMerge, SoftParticlesThatSampleTheDepthRenderApart) {
    SceneFrame frame(true);
    frame.graph.exportImage(frame.color, Use::TransferSource);
    const GraphDecl& decl = frame.graph.decl();
    const FramePlan plan = planFrame(decl);
    EXPECT_TRUE(planned(decl, plan, "film").continuesRendering);
    const PlannedPass& blended = planned(decl, plan, "transparent");
    EXPECT_FALSE(blended.continuesRendering); // the depth must change layout to be sampled
    EXPECT_EQ(blended.depth->layout, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    EXPECT_TRUE(hasBarrierFor(blended, frame.depth.resource));
    EXPECT_TRUE(hasBarrierFor(blended, frame.color.resource));
    // lit + film end before it: they store the depth it tests and samples.
    EXPECT_EQ(planned(decl, plan, "lit").depth->store, VK_ATTACHMENT_STORE_OP_STORE);
}

TEST(RenderingMerge, AClearOtherAttachmentsOrAWaitOnTheGroupEachStartARendering) {
    GraphBuilder graph({16, 16});
    ImageRef color = graph.createImage("colour", kColor);
    ImageRef other = graph.createImage("other", kColor);
    BufferRef written = graph.createBuffer("written by lit", 256);
    PassBuilder lit = graph.addPass("lit", PassKind::Graphics);
    color = lit.color(color, Load::Clear);
    written = lit.write(written, Use::StorageWrite, VK_SHADER_STAGE_FRAGMENT_BIT);
    PassBuilder reader = graph.addPass("reads lit's buffer", PassKind::Graphics);
    color = reader.color(color);
    reader.read(written, Use::StorageRead, VK_SHADER_STAGE_FRAGMENT_BIT); // a barrier on the group itself
    reader.hasSideEffects(); // (kept, though the clear below replaces what it draws)
    PassBuilder keeps = graph.addPass("keeps", PassKind::Graphics);
    color = keeps.color(color);
    keeps.hasSideEffects();
    PassBuilder clears = graph.addPass("clears", PassKind::Graphics);
    color = clears.color(color, Load::Clear);
    PassBuilder elsewhere = graph.addPass("elsewhere", PassKind::Graphics);
    elsewhere.sample(color);
    other = elsewhere.color(other, Load::Discard);
    graph.exportImage(other, Use::TransferSource);
    const FramePlan plan = planFrame(graph.decl());
    const GraphDecl& decl = graph.decl();
    EXPECT_FALSE(planned(decl, plan, "reads lit's buffer").continuesRendering);
    EXPECT_TRUE(planned(decl, plan, "keeps").continuesRendering);
    EXPECT_FALSE(planned(decl, plan, "clears").continuesRendering);
    EXPECT_FALSE(planned(decl, plan, "elsewhere").continuesRendering);
    // What the second rendering leaves, the clear replaces: nothing keeps it.
    EXPECT_EQ(planned(decl, plan, "reads lit's buffer").colors[0].store, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    EXPECT_EQ(planned(decl, plan, "clears").colors[0].store, VK_ATTACHMENT_STORE_OP_STORE);
}

TEST(RenderingMerge, AGroupThatOnlyTestsDepthStoresNone) {
    GraphBuilder graph({16, 16});
    ImageRef color = graph.createImage("colour", kColor);
    ResourceHistory kept;
    kept.layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    kept.writeStages = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    kept.writeAccess = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    ImageRef depth = graph.importImage("kept depth", {reinterpret_cast<VkImage>(uintptr_t{1}), VK_NULL_HANDLE,
                                                      VK_FORMAT_D32_SFLOAT, {16, 16}, &kept});
    PassBuilder first = graph.addPass("first", PassKind::Graphics);
    color = first.color(color, Load::Clear);
    first.depthReadOnly(depth);
    PassBuilder second = graph.addPass("second", PassKind::Graphics);
    color = second.color(color);
    second.depthReadOnly(depth);
    graph.exportImage(color, Use::TransferSource);
    const FramePlan plan = planFrame(graph.decl());
    ASSERT_EQ(plan.passes.size(), 2u);
    EXPECT_TRUE(plan.passes[1].continuesRendering);
    EXPECT_EQ(plan.passes[0].depth->store, VK_ATTACHMENT_STORE_OP_NONE);
    EXPECT_EQ(plan.passes[0].depth->layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
}

// The film's depth test needs no barrier inside the rendering, but the write it would
// have waited for is still not visible afterwards: a later rendering that tests the
// depth waits for it.
TEST(RenderingMerge, AReadAfterTheGroupStillWaitsForTheGroupsWrites) {
    SceneFrame frame;
    ImageRef hud = frame.graph.createImage("hud", kColor);
    PassBuilder overlay = frame.graph.addPass("overlay", PassKind::Graphics);
    overlay.sample(frame.color);
    overlay.depthReadOnly(frame.depth);
    hud = overlay.color(hud, Load::Discard);
    frame.graph.exportImage(hud, Use::TransferSource);
    const GraphDecl& decl = frame.graph.decl();
    const FramePlan plan = planFrame(decl);
    const PlannedPass& after = planned(decl, plan, "overlay");
    EXPECT_FALSE(after.continuesRendering);
    bool waitsForDepthWrites = false;
    for (const PlannedBarrier& barrier : after.barriers)
        if (barrier.resource == frame.depth.resource)
            waitsForDepthWrites = (barrier.srcAccess & VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT) != 0 &&
                                  (barrier.dstAccess & VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT) != 0;
    EXPECT_TRUE(waitsForDepthWrites);
    EXPECT_EQ(planned(decl, plan, "lit").depth->store, VK_ATTACHMENT_STORE_OP_STORE);
}

// A write into an attachment the group has only read waits for accesses before the
// group (here a depth test in another rendering): rasterization order inside the
// rendering does not cover those, so the writer starts a rendering of its own.
TEST(RenderingMerge, AWriteOverWhatTheGroupOnlyReadRendersApart) {
    GraphBuilder graph({16, 16});
    ImageRef depth = graph.createImage("depth", kDepth);
    ImageRef other = graph.createImage("other colour", kColor);
    ImageRef color = graph.createImage("colour", kColor);
    PassBuilder prepass = graph.addPass("depth prepass", PassKind::Graphics);
    depth = prepass.depth(depth, Load::Clear);
    PassBuilder elsewhere = graph.addPass("tests elsewhere", PassKind::Graphics);
    elsewhere.color(other, Load::Clear);
    elsewhere.depthReadOnly(depth);
    elsewhere.hasSideEffects();
    PassBuilder head = graph.addPass("head", PassKind::Graphics);
    color = head.color(color, Load::Clear);
    head.depthReadOnly(depth);
    PassBuilder writer = graph.addPass("writer", PassKind::Graphics);
    color = writer.color(color);
    writer.depth(depth);
    graph.exportImage(color, Use::TransferSource);
    const GraphDecl& decl = graph.decl();
    const FramePlan plan = planFrame(decl);
    ASSERT_EQ(plan.passes.size(), 4u);
    EXPECT_EQ(decl.passes[plan.passes[3].pass].name, "writer");
    EXPECT_FALSE(plan.passes[3].continuesRendering);
    EXPECT_TRUE(hasBarrierFor(plan.passes[3], depth.resource));
}

} // namespace
} // namespace sw::graph
