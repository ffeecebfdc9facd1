// GameSession: the game goes on untouched through a switch of its presentation, and what
// it shows follows the world (a taken pickup is hidden, not moved).
#include "play_gpu.hpp"

#include "play/game_assets.hpp"
#include "play/game_session.hpp"
#include "play/playable_level.hpp"
#include "sim/replay_file.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace sw::game {
namespace {

const Replay& testReplay() {
    static const Replay replay =
        readReplay(std::filesystem::path(SW_SOURCE_DIR) / "assets" / "data" / "demos" / "test_level.replay");
    return replay;
}

// Plays the test level's replay two steps a frame; at `switchAt` (0: never) the
// presentation is rebuilt at ps1.1 with the edge effect. Returns the state hash.
uint64_t play(test::PlayGpu& gpu, size_t switchAt, uint32_t* pickupsHidden = nullptr) {
    const Replay& replay = testReplay();
    GameSession session(gpu.context, gpu.shaders, replay.levelId, replay.seed);
    session.applySettings(test::smallSettings(tiers::Tier::PS20));
    render::HeadlessPresenter presenter(gpu.context, session.renderer().outputExtent(), session.renderer().framesInFlight());
    for (size_t input = 0; input < replay.frames.size();) {
        for (int step = 0; step < 2 && input < replay.frames.size(); ++step) session.step(replay.frames[input++]);
        if (switchAt && input >= switchAt && input < switchAt + 2) {
            presenter.waitIdle();
            render::RenderSettings next = test::smallSettings(tiers::Tier::PS11);
            next.post = {{"edges", ""}};
            session.applySettings(next);
            EXPECT_EQ(session.renderer().tier(), tiers::Tier::PS11);
        }
        session.prepareFrame(1.0f, 2.0f / 60.0f, nullptr);
        presenter.frame(session.renderer(), false);
    }
    presenter.waitIdle();
    if (pickupsHidden) {
        *pickupsHidden = 0;
        const LevelScene& level = session.level();
        for (size_t i = 0; i < session.world().pickups().size(); ++i) {
            const bool taken = session.world().pickups()[i].taken;
            EXPECT_EQ(session.view().visible(level.pickupNodes[i]), !taken) << "pickup " << i;
            *pickupsHidden += taken ? 1u : 0u;
        }
    }
    return session.world().stateHash();
}

TEST(GameSession, ASwitchOfTierAndPostEffectsLeavesTheGameAlone) {
    test::PlayGpu gpu;
    const uint64_t plain = play(gpu, 0);
    const uint64_t switched = play(gpu, testReplay().frames.size() / 2);
    EXPECT_EQ(switched, plain);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

TEST(GameSession, ATakenPickupIsHiddenInTheRenderWorld) {
    test::PlayGpu gpu;
    uint32_t hidden = 0;
    play(gpu, 0, &hidden);
    EXPECT_GT(hidden, 0u) << "the test level's replay takes a pickup";
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

// A switch back to a tier played before, and the level started again as a new session
// (as after a death), build no pipeline: the context's store holds every one, the blood
// field's and the particles' compute pipelines and those a frame makes when it first
// needs them too.
TEST(GameSession, ASwitchBackAndARestartBuildNoPipeline) {
    test::PlayGpu gpu;
    const Replay& replay = testReplay();
    const auto built = [&] { return gpu.context.pipelines().counts().pipelinesBuilt; };
    // The game's level: its hull takes blood (the test level has no receivers).
    const std::shared_ptr<const GameAssets> assets = loadGameAssets(kDefaultLevelId);
    auto session = std::make_unique<GameSession>(gpu.context, gpu.shaders, assets, replay.seed);
    ASSERT_NE(session->blood().field(), nullptr);
    const auto present = [&](const render::RenderSettings& settings) {
        session->applySettings(settings);
        render::HeadlessPresenter presenter(gpu.context, session->renderer().outputExtent(),
                                            session->renderer().framesInFlight());
        for (size_t input = 0; input < 8; ++input) {
            session->step(replay.frames[input]);
            session->prepareFrame(1.0f, 1.0f / 60.0f, nullptr);
            presenter.frame(session->renderer(), false);
        }
        presenter.waitIdle();
    };
    present(test::smallSettings(tiers::Tier::PS20));
    const uint32_t atPs20 = built();
    render::RenderSettings ps11 = test::smallSettings(tiers::Tier::PS11);
    ps11.post = {{"edges", ""}};
    present(ps11);
    const uint32_t afterPs11 = built();
    EXPECT_GT(afterPs11, atPs20);
    present(test::smallSettings(tiers::Tier::PS20));
    EXPECT_EQ(built(), afterPs11) << "back at ps2.0";
    session.reset();
    session = std::make_unique<GameSession>(gpu.context, gpu.shaders, assets, replay.seed);
    present(test::smallSettings(tiers::Tier::PS20));
    EXPECT_EQ(built(), afterPs11) << "a new session at ps2.0";
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

TEST(GameSession, NoFrameBeforeAPresentation) {
    test::PlayGpu gpu;
    GameSession session(gpu.context, gpu.shaders, testReplay().levelId, testReplay().seed);
    EXPECT_THROW(session.renderer(), std::logic_error);
    EXPECT_THROW(session.step(InputFrame{}), std::logic_error);
}

} // namespace
} // namespace sw::game
