// The HUD read from a world: health, ammunition, the reload bar, messages; and the
// overlay font and quad list it is drawn with.
#include "ui/hud.hpp"

#include "overlay_font.hpp"
#include "overlay_list.hpp"
#include "sim/test_level.hpp"

#include <gtest/gtest.h>

using namespace sw::game;
using sw::render::OverlayList;

namespace {

World testWorld() { return World(makeTestLevel(), loadWeaponTable(SW_WEAPONS_JSON), 7); }

// The widest solid quad in the HUD's health row: the bar's fill.
float healthFill(const OverlayList& list, sw::render::OverlayColor fill) {
    float width = 0.0f;
    for (const auto& quad : list.quads())
        if (quad.r == fill.r && quad.g == fill.g && quad.b == fill.b) width = std::max(width, quad.width);
    return width;
}

} // namespace

TEST(Hud, ReadsHealthAndAmmunitionFromTheWorld) {
    World world = testWorld();
    world.mutablePlayer().health = 40;
    const Hud hud;
    const HudState state = hud.state(world);
    EXPECT_EQ(state.health, 40);
    EXPECT_EQ(state.weapon, world.player().arsenal.current);
    EXPECT_EQ(state.magazine, world.player().arsenal.currentSlot().magazine);
    EXPECT_EQ(state.magazineSize, world.weapons()[state.weapon].magazine);
    EXPECT_LT(state.reloadProgress, 0.0f);
    EXPECT_TRUE(state.owned[static_cast<size_t>(state.weapon)]);
}

TEST(Hud, HealthBarIsProportional) {
    const Hud hud;
    HudState state;
    state.maxHealth = 100;
    OverlayList full, half;
    state.health = 100;
    hud.draw(full, state, 640, 480);
    state.health = 50;
    hud.draw(half, state, 640, 480);
    const sw::render::OverlayColor red{0.72f, 0.04f, 0.03f, 1.0f};
    ASSERT_GT(healthFill(full, red), 0.0f);
    EXPECT_FLOAT_EQ(healthFill(half, red), healthFill(full, red) * 0.5f);
}

TEST(Hud, ReloadShowsProgressAndMessagesExpire) {
    World world = testWorld();
    Arsenal& arsenal = world.mutablePlayer().arsenal;
    const int reloadSteps = world.weapons()[arsenal.current].reloadSteps;
    ASSERT_GT(reloadSteps, 0);
    arsenal.reloadStepsLeft = reloadSteps / 4;
    Hud hud;
    EXPECT_NEAR(hud.state(world).reloadProgress, 0.75f, 1.0f / static_cast<float>(reloadSteps));
    OverlayList list;
    hud.draw(list, hud.state(world), 640, 480);
    const size_t withReload = list.quads().size();
    arsenal.reloadStepsLeft = 0;
    list.clear();
    hud.draw(list, hud.state(world), 640, 480);
    EXPECT_NE(list.quads().size(), withReload);

    // A checkpoint shows a message for two seconds of steps.
    World walking = testWorld();
    int steps = 0;
    bool reached = false;
    InputFrame right;
    right.press(Button::Right);
    while (!reached && steps++ < 60 * 60) {
        walking.step(right);
        hud.observe(walking);
        for (const GameEvent& event : walking.events()) reached = reached || event.kind == EventKind::CheckpointReached;
    }
    ASSERT_TRUE(reached) << "the test level has a checkpoint on the walk right";
    EXPECT_EQ(hud.state(walking).message, "CHECKPOINT");
    for (int i = 0; i < 121; ++i) hud.observe(testWorld()); // a world with no events this step
    EXPECT_EQ(hud.state(walking).message, "");
}

TEST(OverlayFont, GlyphsAreDistinctAndLowerCaseBorrowsCapitals) {
    using sw::render::glyphCovers;
    using sw::render::glyphCell;
    EXPECT_EQ(glyphCell('a'), glyphCell('A'));
    EXPECT_EQ(glyphCell('\x01'), glyphCell('?'));
    EXPECT_FALSE(glyphCovers(' ', 2, 3));
    EXPECT_TRUE(glyphCovers('I', 2, 3));    // the stem
    EXPECT_FALSE(glyphCovers('I', 0, 3));
    EXPECT_FALSE(glyphCovers('A', 5, 0));   // outside the 5-wide glyph
    for (char a = '0'; a <= 'Z'; ++a)
        for (char b = static_cast<char>(a + 1); b <= 'Z'; ++b) {
            bool differ = false;
            for (uint32_t y = 0; y < 7 && !differ; ++y)
                for (uint32_t x = 0; x < 5 && !differ; ++x) differ = glyphCovers(a, x, y) != glyphCovers(b, x, y);
            EXPECT_TRUE(differ) << a << " and " << b << " look the same";
        }
    const auto texels = sw::render::fontAtlasTexels();
    using L = sw::render::FontAtlasLayout;
    ASSERT_EQ(texels.size(), size_t{L::kWidth} * L::kHeight * 4);
    const uint32_t solidX = (L::kSolidCell % L::kColumns) * 8 + 3, solidY = (L::kSolidCell / L::kColumns) * 8 + 3;
    EXPECT_EQ(texels[(size_t{solidY} * L::kWidth + solidX) * 4 + 3], 255);
}

TEST(OverlayList, TextAdvancesAndPremultiplies) {
    OverlayList list;
    const float width = list.text(10, 20, 2, "A B", {1.0f, 0.5f, 0.0f, 0.5f});
    EXPECT_FLOAT_EQ(width, OverlayList::textWidth("A B", 2));
    ASSERT_EQ(list.quads().size(), 2u); // the space draws nothing
    EXPECT_FLOAT_EQ(list.quads()[1].x - list.quads()[0].x, 2 * OverlayList::textWidth("A", 2));
    EXPECT_FLOAT_EQ(list.quads()[0].g, 0.25f);
    EXPECT_FLOAT_EQ(list.quads()[0].a, 0.5f);
    list.rect(0, 0, 0, 10, {});
    EXPECT_EQ(list.quads().size(), 2u); // an empty rectangle adds nothing
}
