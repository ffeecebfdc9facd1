// GameEffects: a frame with nothing alive and nothing asked for has no particle pass; a
// shot makes one (its muzzle flash) for as long as the longest lifetime, then none again.
#include "play_gpu.hpp"

#include "play/game_effects.hpp"
#include "play/level_scene.hpp"

#include <gtest/gtest.h>

namespace sw::game {
namespace {

TEST(GameEffects, AShotStepsParticlesUntilTheyDieAndIdleFramesRecordNothing) {
    test::PlayGpu gpu;
    const PlayableLevel playable = loadPlayableLevel("test_level");
    World world(playable.level, loadShippedWeapons(), 7);
    const CharacterRigs rigs = loadCharacterRigs();
    const LevelScene level = buildLevelScene(world, playable, rigs);
    render::RenderWorld view(level.scene);
    render::SceneRenderer renderer(gpu.context, gpu.shaders, view, test::smallSettings(tiers::Tier::PS30));
    GameEffects effects(gpu.context, gpu.shaders, renderer, world, nullptr);
    render::HeadlessPresenter presenter(gpu.context, renderer.outputExtent(), renderer.framesInFlight());
    const auto frame = [&](float seconds) {
        effects.beginFrame(seconds);
        presenter.frame(renderer, false);
        return test::ranPass(presenter, "particles");
    };
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(frame(1.0f / 30.0f)) << "idle frame " << i;
    EXPECT_EQ(effects.framesSimulated(), 0u);
    world.step(InputFrame{}.press(Button::Fire));
    effects.observeStep(world);
    ASSERT_GT(effects.emitted(), 0u) << "the shot's muzzle flash";
    EXPECT_TRUE(frame(1.0f / 30.0f));
    EXPECT_TRUE(test::ranPass(presenter, "transparent")) << "the billboards are drawn";
    int alive = 1;
    while (frame(0.25f) && alive < 100) ++alive;
    EXPECT_LT(alive, 100) << "the particles die and the pass stops";
    EXPECT_FALSE(frame(0.25f));
    EXPECT_FALSE(test::ranPass(presenter, "transparent")) << "nothing left to draw";
    presenter.waitIdle();
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

} // namespace
} // namespace sw::game
