// Effect files: every shipped effect parses; each kind of mistake names its file and
// field; an edited file reloads, a broken edit keeps the last good effect.
#include "particle_effect.hpp"
#include "particle_effect_file.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

namespace sw::sims::testing {
namespace {

std::filesystem::path effectsDir() {
    const char* root = std::getenv("SW_SOURCE_ROOT");
    return std::filesystem::path(root && *root ? root : SW_TEST_SOURCE_ROOT) / "assets" / "effects";
}

const char* kGood = R"({"name": "test", "blend": "additive", "rate": 10, "lifetime": [1, 2], "speed": [1, 2],
  "size_over_life": [0.1, 0.1, 0.1, 0.1],
  "colour_over_life": [[1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 0]]})";

std::string errorOf(const std::string& text) {
    try {
        parseParticleEffect(text, "edited.json");
    } catch (const EffectError& error) {
        return error.what();
    }
    return "";
}

// kGood with `field` replaced (or added) by `value`.
std::string with(const std::string& field, const std::string& value) {
    std::string text = kGood;
    const std::string key = "\"" + field + "\": ";
    const auto at = text.find(key);
    if (at == std::string::npos) return text.substr(0, text.size() - 1) + ", " + key + value + "}";
    auto end = at + key.size();
    int depth = 0;
    for (; end < text.size(); ++end) {
        const char c = text[end];
        if (c == '[') ++depth;
        if (c == ']') --depth;
        if (depth == 0 && (c == ',' || c == '}')) break;
        if (depth == 0 && c == ']') { ++end; break; }
    }
    return text.substr(0, at) + key + value + text.substr(end);
}

TEST(ParticleEffects, EveryShippedEffectParses) {
    const std::set<std::string> expected = {"fire", "sparks", "smoke", "blood_spray", "blood_burst", "blood_splatter",
                                            "muzzle_flash"};
    std::set<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(effectsDir())) {
        if (entry.path().extension() != ".json") continue;
        const ParticleEffect effect = loadParticleEffect(entry.path());
        EXPECT_EQ(effect.name, entry.path().stem().string()) << entry.path();
        found.insert(effect.name);
    }
    EXPECT_EQ(found, expected);
    EXPECT_GT(loadParticleEffect(effectsDir() / "blood_spray.json").depositBlood, 0.0f);
    EXPECT_GT(loadParticleEffect(effectsDir() / "blood_burst.json").depositBlood, 0.0f);
    EXPECT_EQ(loadParticleEffect(effectsDir() / "smoke.json").blend, ParticleBlend::Alpha);
}

TEST(ParticleEffects, EmitterTableEntryFollowsTheEffect) {
    const ParticleEffect effect = parseParticleEffect(with("cone_degrees", "60"), "x.json");
    const gpu::ParticleEmitter e = emitterFor(effect, {1, 2, 3}, 4);
    EXPECT_NEAR(e.coneCos, 0.5f, 1e-6f);
    EXPECT_EQ(e.originZ, 3.0f);
    EXPECT_EQ(e.lifetimeMax, 2.0f);
    EXPECT_EQ(e.flags, SW_PARTICLE_ADDITIVE);
}

TEST(ParticleEffects, ErrorsNameTheFileAndTheField) {
    EXPECT_EQ(errorOf(kGood), "");
    struct Case { std::string text, mention; };
    const Case cases[] = {
        {"{not json", "edited.json: not JSON"},
        {with("drag", "1e999"), "edited.json: not JSON"}, // past double: nlohmann's out_of_range (ci/fuzz found it)
        {with("drag", "-1"), "edited.json: field 'drag': must be in [0"},
        {with("blend", "\"glow\""), "field 'blend': must be \"additive\" or \"alpha\""},
        {with("lifetime", "[2, 1]"), "field 'lifetime': min is above max"},
        {with("speed", "[1]"), "field 'speed': must be an array of 2"},
        {with("colour_over_life", "[[1, 1, 1, 1]]"), "field 'colour_over_life': must be an array of 4"},
        {with("size_over_life", "[0.1, \"big\", 0.1, 0.1]"), "field 'size_over_life[1]': must be a number"},
        {with("gravty", "[0, 1, 0]"), "field 'gravty': unknown field"},
        {with("deposit_blood", "0.1"), "field 'deposit_blood': blood spray must have"},
        {with("rate", "0"), "field 'rate': rate and burst are both 0"},
        {std::string(R"({"name": "x"})"), "field 'blend': missing"},
    };
    for (const auto& c : cases) EXPECT_NE(errorOf(c.text).find(c.mention), std::string::npos) << errorOf(c.text);
}

class EffectFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("sw_effect_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::create_directories(dir);
        path = dir / "edited.json";
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    // Writes and moves the modification time on, as a later save would.
    void save(const std::string& text) {
        std::ofstream(path) << text;
        std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(++saves));
    }
    std::filesystem::path dir, path;
    int saves = 0;
};

TEST_F(EffectFileTest, ReloadsWhenTheFileChanges) {
    save(with("drag", "0.5"));
    ParticleEffectFile file(path);
    EXPECT_EQ(file.effect().drag, 0.5f);
    EXPECT_FALSE(file.poll()) << "unchanged";
    save(with("drag", "2"));
    EXPECT_TRUE(file.poll());
    EXPECT_EQ(file.effect().drag, 2.0f);
    EXPECT_TRUE(file.error().empty());
}

TEST_F(EffectFileTest, ABrokenEditKeepsTheLastGoodEffectAndSaysWhy) {
    save(with("drag", "0.5"));
    ParticleEffectFile file(path);
    save(with("drag", "\"lots\""));
    EXPECT_FALSE(file.poll());
    EXPECT_EQ(file.effect().drag, 0.5f);
    EXPECT_NE(file.error().find("edited.json: field 'drag'"), std::string::npos) << file.error();
    save(with("drag", "1"));
    EXPECT_TRUE(file.poll()) << "fixed again";
    EXPECT_EQ(file.effect().drag, 1.0f);
    EXPECT_TRUE(file.error().empty());
}

TEST_F(EffectFileTest, ABrokenFileAtStartIsAnError) {
    save("{");
    EXPECT_THROW(ParticleEffectFile{path}, EffectError);
}

} // namespace
} // namespace sw::sims::testing
