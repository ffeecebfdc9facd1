// The render world the application owns: a node's children follow it, hiding a node hides
// what is below it, every change bumps the versions a renderer follows, and a light is
// where the world puts its node.
#include "render_world.hpp"
#include "view.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace sw::render {
namespace {

// root -> arm -> lamp (a point light), and a loose node.
scene::Scene tree() {
    scene::Scene s;
    s.lights.push_back(scene::Light{});
    s.lights[0].type = scene::LightType::Point;
    s.lights[0].intensity = 10.0f;
    for (int i = 0; i < 4; ++i) s.nodes.emplace_back();
    s.nodes[1].parent = 0;
    s.nodes[0].children = {1};
    s.nodes[2].parent = 1;
    s.nodes[1].children = {2};
    s.nodes[1].local = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
    s.nodes[2].local = glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0));
    s.nodes[2].light = 0;
    s.nodes[1].world = s.nodes[1].local;
    s.nodes[2].world = s.nodes[1].local * s.nodes[2].local;
    s.roots = {0, 3};
    return s;
}

glm::vec3 position(const RenderWorld& world, int node) { return glm::vec3(world.nodeWorld(node)[3]); }

TEST(RenderWorld, ChildrenFollowTheirParentAndVersionsSayWhatMoved) {
    const scene::Scene scene = tree();
    RenderWorld world(scene);
    EXPECT_EQ(world.nodeVersion(2), 0u) << "where the scene put it";
    world.setNodeWorld(0, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5)));
    EXPECT_EQ(position(world, 2), glm::vec3(1, 2, 5));
    EXPECT_GT(world.nodeVersion(2), 0u);
    EXPECT_EQ(world.nodeVersion(3), 0u) << "the loose node did not move";
    const uint64_t before = world.nodeVersion(0);
    world.setNodeWorld(0, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5)));
    EXPECT_EQ(world.nodeVersion(0), before) << "the same place is no change";
}

TEST(RenderWorld, HidingANodeHidesWhatIsBelowItAndShowingItBack) {
    const scene::Scene scene = tree();
    RenderWorld world(scene);
    world.setVisible(2, false); // the lamp alone
    world.setVisible(0, false); // then everything under the root
    EXPECT_FALSE(world.visible(1));
    EXPECT_FALSE(world.visible(2));
    EXPECT_TRUE(world.visible(3));
    world.setVisible(0, true);
    EXPECT_TRUE(world.visible(1));
    EXPECT_FALSE(world.visible(2)) << "hidden on its own, it stays hidden";
    world.setVisible(2, true);
    EXPECT_TRUE(world.visible(2));
}

TEST(RenderWorld, ALightIsWhereTheWorldPutsItsNodeAndOffWhenHidden) {
    const scene::Scene scene = tree();
    RenderWorld world(scene);
    View view;
    view.view = glm::lookAtRH(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
    const scene::Bounds bounds{glm::vec3(-5), glm::vec3(5)};
    EXPECT_EQ(glm::vec3(frameUniforms(world, bounds, view).lights.pointLights[0].positionRange), glm::vec3(1, 2, 0));
    world.setNodeWorld(1, glm::translate(glm::mat4(1.0f), glm::vec3(-3, 0, 0)));
    EXPECT_EQ(glm::vec3(frameUniforms(world, bounds, view).lights.pointLights[0].positionRange), glm::vec3(-3, 2, 0))
        << "moving the arm moves the lamp on it";
    world.setVisible(1, false);
    EXPECT_EQ(frameUniforms(world, bounds, view).lights.lightCount.x, 0.0f);
}

TEST(RenderWorld, APoseMustFitTheSkin) {
    scene::Scene scene = tree();
    scene.skins.push_back(scene::Skin{});
    scene.skins[0].joints = {0, 1};
    scene.nodes[3].skin = 0;
    RenderWorld world(scene);
    EXPECT_THROW(world.setSkinPose(3, std::vector<glm::mat4>(3)), std::invalid_argument);
    EXPECT_THROW(world.setSkinPose(1, std::vector<glm::mat4>(2)), std::invalid_argument) << "no skin on node 1";
    EXPECT_THROW(world.setNodeWorld(9, glm::mat4(1.0f)), std::out_of_range);
    world.setSkinPose(3, std::vector<glm::mat4>(2));
    ASSERT_NE(world.skinPose(3), nullptr);
    EXPECT_GT(world.nodeVersion(3), 0u);
}

} // namespace
} // namespace sw::render
