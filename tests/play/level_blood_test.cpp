// LevelBlood on the blood wall, frame by frame through the frame graph: asleep and dry it
// records nothing; a splatter wakes it for its few seconds; asleep and wet it dries every
// few seconds; a drying pass whose readback (a frame-ring turn later) finds nothing wet
// stops it for good.
#include "play_gpu.hpp"

#include "play/level_blood.hpp"

#include <gtest/gtest.h>

namespace sw::game {
namespace {

constexpr float kFrameSeconds = 0.1f;

struct BloodFrames : render::FrameContributor {
    explicit BloodFrames(LevelBlood& levelBlood) : blood(levelBlood) {}
    void beforeScene(render::FrameState& frame) override { blood.declare(frame, nullptr, kFrameSeconds); }
    LevelBlood& blood;
};

class LevelBloodFrames : public ::testing::Test {
protected:
    test::PlayGpu gpu;
    scene::Scene scene = scene::loadGltf((std::filesystem::path(SW_SOURCE_DIR) / "assets/scenes/blood_wall.gltf").string());
    render::RenderWorld world{scene};
    render::SceneRenderer renderer{gpu.context, gpu.shaders, world, test::smallSettings(tiers::Tier::PS20)};
    LevelBlood blood{gpu.context, scene};
    BloodFrames frames{blood};
    render::HeadlessPresenter presenter{gpu.context, renderer.outputExtent(), renderer.framesInFlight()};

    void SetUp() override {
        ASSERT_TRUE(blood.hasField());
        blood.setFramesInFlight(renderer.framesInFlight());
        renderer.addContributor(&frames);
    }
    void TearDown() override {
        presenter.waitIdle();
        renderer.removeContributor(&frames);
        EXPECT_EQ(gpu.context.validationMessages(), 0);
    }
    // Runs `count` frames; returns how many had the field's pass.
    int run(int count) {
        int withPass = 0;
        for (int i = 0; i < count; ++i) {
            presenter.frame(renderer, false);
            withPass += test::ranPass(presenter, "blood field") ? 1 : 0;
        }
        return withPass;
    }
};

TEST_F(LevelBloodFrames, AnEmptyFieldWokenBySplatterRunsItsSecondsThenStopsForGood) {
    EXPECT_EQ(run(10), 0) << "dry and asleep: no work at all";
    blood.noteSplatter({0.0f, 1.5f, 0.0f});
    const int awake = run(40);
    EXPECT_GE(awake, 30) << "kLevelBloodSettings.awakeSeconds of frames, and the drying pass after";
    EXPECT_LE(awake, 32);
    EXPECT_EQ(blood.framesSimulated(), static_cast<uint64_t>(std::min(awake, 31)));
    // Asleep: one drying pass after sleepingDryingSeconds; its readback says nothing is wet.
    run(100);
    EXPECT_EQ(blood.dryingPasses(), 1u);
    EXPECT_EQ(run(100), 0) << "nothing wet: nothing more to do";
}

TEST_F(LevelBloodFrames, AWetFieldAsleepDriesEveryFewSecondsOnly) {
    // A film thinner than the threshold: wet, but it never moves.
    sims::GpuBlood* field = blood.field();
    ASSERT_NE(field, nullptr);
    field->setAmounts(std::vector<double>(field->surface().texels(), kLevelBloodSettings.threshold * 0.5));
    blood.noteSplatter({0.0f, 1.5f, 0.0f});
    run(static_cast<int>(kLevelBloodSettings.awakeSeconds / kFrameSeconds) + 1); // awake, then asleep
    const uint64_t before = blood.dryingPasses();
    const int sleepingFrames = 105; // 10.5 s
    const int passes = run(sleepingFrames);
    const auto every = static_cast<int>(kLevelBloodSettings.sleepingDryingSeconds / kFrameSeconds);
    EXPECT_EQ(blood.dryingPasses() - before, static_cast<uint64_t>(passes));
    EXPECT_GE(passes, sleepingFrames / every - 1);
    EXPECT_LE(passes, sleepingFrames / every + 1) << "not every frame: only every few seconds";
    EXPECT_GT(field->totals().stain, 0.0) << "and it dried";
}

} // namespace
} // namespace sw::game
