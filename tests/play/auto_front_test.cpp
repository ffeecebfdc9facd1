// The auto tier's front: the candidates it measures, which entries are dominated, what it
// chooses within a budget and without one, and its cache on disk, damaged in each way a
// file can be.
#include "cli/auto_front.hpp"
#include "cli/auto_front_cache.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace sw::game {
namespace {

using render::Ps11Lighting;
using tiers::Tier;

FrontEntry entry(Tier tier, float scale, double ms, double error, Ps11Lighting lighting = Ps11Lighting::SinglePass) {
    return {{tier, lighting, scale}, ms, error, false};
}

TEST(AutoFront, CandidatesCoverEveryAxisWithTheReferenceFirst) {
    const auto all = autoCandidates(Tier::PS30, std::nullopt, std::nullopt);
    ASSERT_EQ(all.size(), 12u); // (ps3.0, ps2.0, ps1.1 single, ps1.1 multipass) x 3 scales
    EXPECT_EQ(all.front(), (Configuration{Tier::PS30, Ps11Lighting::SinglePass, 1.0f}));
    for (size_t i = 0; i < all.size(); ++i)
        for (size_t j = i + 1; j < all.size(); ++j) EXPECT_FALSE(all[i] == all[j]) << describe(all[i]);
    const auto pinned = autoCandidates(Tier::PS30, Ps11Lighting::Multipass, 0.5f);
    ASSERT_EQ(pinned.size(), 3u);
    for (const Configuration& c : pinned) EXPECT_EQ(c.renderScale, 0.5f);
    EXPECT_EQ(pinned.back().ps11Lighting, Ps11Lighting::Multipass);
    const auto geforce4 = autoCandidates(Tier::PS11, std::nullopt, std::nullopt);
    ASSERT_EQ(geforce4.size(), 6u);
    for (const Configuration& c : geforce4) EXPECT_EQ(c.tier, Tier::PS11);
}

TEST(AutoFront, DescribesAConfigurationByItsAxes) {
    EXPECT_EQ(describe({Tier::PS30, Ps11Lighting::SinglePass, 1.0f}), "ps3.0");
    EXPECT_EQ(describe({Tier::PS11, Ps11Lighting::Multipass, 0.75f}), "ps1.1 multipass @0.75");
    EXPECT_EQ(describe({Tier::PS20, Ps11Lighting::Multipass, 0.5f}), "ps2.0 @0.5");
}

TEST(AutoFront, MarksWhatAnotherEntryBeatsOnBothTimeAndError) {
    std::vector<FrontEntry> entries{entry(Tier::PS30, 1.0f, 50, 0.0), entry(Tier::PS20, 1.0f, 30, 0.05),
                                    entry(Tier::PS11, 1.0f, 35, 0.12), // slower and worse than ps2.0
                                    entry(Tier::PS11, 0.5f, 10, 0.2), entry(Tier::PS20, 0.5f, 30, 0.08)}; // ties ps2.0's time, worse
    markDominated(entries);
    EXPECT_FALSE(entries[0].dominated);
    EXPECT_FALSE(entries[1].dominated);
    EXPECT_TRUE(entries[2].dominated);
    EXPECT_FALSE(entries[3].dominated);
    EXPECT_TRUE(entries[4].dominated);
    // Two equal entries do not dominate each other.
    std::vector<FrontEntry> twins{entry(Tier::PS20, 1.0f, 30, 0.05), entry(Tier::PS20, 0.75f, 30, 0.05)};
    markDominated(twins);
    EXPECT_FALSE(twins[0].dominated || twins[1].dominated);
}

TEST(AutoFront, ChoosesTheLowestErrorWithinTheBudgetElseTheFastest) {
    std::vector<FrontEntry> entries{entry(Tier::PS30, 1.0f, 50, 0.0), entry(Tier::PS20, 1.0f, 30, 0.05),
                                    entry(Tier::PS11, 1.0f, 35, 0.12), entry(Tier::PS11, 0.5f, 10, 0.2)};
    markDominated(entries);
    EXPECT_EQ(chooseFromFront(entries, 60.0), 0u);
    EXPECT_EQ(chooseFromFront(entries, 40.0), 1u); // not ps1.1 at 35 ms: ps2.0 is faster and better
    EXPECT_EQ(chooseFromFront(entries, 20.0), 3u);
    EXPECT_EQ(chooseFromFront(entries, 5.0), 3u); // nothing fits: the fastest
    // Two as fast: the fastest that is not dominated, the better one.
    std::vector<FrontEntry> tied{entry(Tier::PS11, 0.5f, 10, 0.3), entry(Tier::PS11, 0.75f, 10, 0.2)};
    markDominated(tied);
    EXPECT_EQ(chooseFromFront(tied, 5.0), 1u);
}

TEST(AutoFront, WritesEachEntryWithTheSummaryKeys) {
    AutoFront front;
    front.entries = {entry(Tier::PS30, 1.0f, 50.12345, 0.0), entry(Tier::PS11, 0.75f, 20.5, 0.1234567, Ps11Lighting::Multipass)};
    markDominated(front.entries);
    front.chosen = 1;
    const nlohmann::json json = frontJson(front);
    ASSERT_EQ(json["front"].size(), 2u);
    EXPECT_EQ(json["chosen"]["tier"], "ps1.1");
    EXPECT_EQ(json["chosen"]["ps11_lighting"], "multipass");
    EXPECT_DOUBLE_EQ(json["chosen"]["render_scale"].get<double>(), 0.75);
    // Full precision: what decided the dominance.
    EXPECT_DOUBLE_EQ(json["front"][0]["ms"].get<double>(), 50.12345);
    EXPECT_DOUBLE_EQ(json["chosen"]["error"].get<double>(), 0.1234567);
    std::string problem;
    const auto back = entryFromJson(json["chosen"], problem);
    ASSERT_TRUE(back.has_value()) << problem;
    EXPECT_EQ(back->configuration, front.entries[1].configuration);
    EXPECT_EQ(json["chosen"]["dominated"], false);
    EXPECT_EQ(json["cached"], false);
}

class AutoFrontCache : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::path(::testing::TempDir()) / ("auto-front-" + std::to_string(::getpid()));
        std::filesystem::remove_all(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }
    std::filesystem::path folder_;
    const std::vector<Configuration> candidates_ = autoCandidates(Tier::PS20, std::nullopt, 1.0f);
    std::vector<FrontEntry> measured() const {
        std::vector<FrontEntry> entries;
        for (size_t i = 0; i < candidates_.size(); ++i) entries.push_back({candidates_[i], 10.0 + double(i), 0.01 * double(i), false});
        return entries;
    }
    static void rewrite(const std::filesystem::path& file, const std::function<void(nlohmann::json&)>& change) {
        nlohmann::json json = nlohmann::json::parse(std::ifstream(file));
        change(json);
        std::ofstream(file) << json.dump();
    }
};

TEST_F(AutoFrontCache, ReadsBackWhatItWrote) {
    const FrontCache cache(folder_, "key one");
    EXPECT_FALSE(cache.read(candidates_).has_value()); // nothing yet
    cache.write(measured());
    const auto read = cache.read(candidates_);
    ASSERT_TRUE(read.has_value());
    ASSERT_EQ(read->size(), candidates_.size());
    for (size_t i = 0; i < read->size(); ++i) {
        EXPECT_EQ((*read)[i].configuration, candidates_[i]);
        EXPECT_EQ((*read)[i].ms, measured()[i].ms);
        EXPECT_EQ((*read)[i].error, measured()[i].error);
    }
    EXPECT_NE(FrontCache(folder_, "key two").file(), cache.file()); // another key, another file
    EXPECT_TRUE(FrontCache({}, "key").file().empty());                 // no folder, no cache
}

TEST_F(AutoFrontCache, MeasuresAgainForAnyDamage) {
    const FrontCache cache(folder_, "key");
    const std::vector<std::pair<const char*, std::function<void(const std::filesystem::path&)>>> damages{
        {"empty", [](const auto& file) { std::ofstream{file}; }},
        {"garbage", [](const auto& file) { std::ofstream(file) << "\x01\x02 not json {"; }},
        {"truncated", [](const auto& file) { std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2); }},
        {"another key", [](const auto& file) { rewrite(file, [](auto& j) { j["key"] = "other"; }); }},
        {"an entry short", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"].erase(j["entries"].size() - 1); }); }},
        {"reordered", [](const auto& file) { rewrite(file, [](auto& j) { std::swap(j["entries"][0], j["entries"][1]); }); }},
        {"negative ms", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][0]["ms"] = -3.0; }); }},
        {"error above 1", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][1]["error"] = 7.0; }); }},
        {"unknown tier", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][0]["tier"] = "ps4.0"; }); }},
        {"scale out of range", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][0]["render_scale"] = 2.0; }); }},
        {"entries not an array", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"] = 5; }); }},
        // A field of another type is a bad entry, never an exception out of the reader.
        {"ms a string", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][0]["ms"] = "fast"; }); }},
        {"ms null", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][0]["ms"] = nullptr; }); }},
        {"tier a number", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][0]["tier"] = 3; }); }},
        {"key a number", [](const auto& file) { rewrite(file, [](auto& j) { j["key"] = 5; }); }},
        {"an entry a list", [](const auto& file) { rewrite(file, [](auto& j) { j["entries"][1] = nlohmann::json::array(); }); }},
    };
    for (const auto& [name, damage] : damages) {
        cache.write(measured());
        ASSERT_TRUE(cache.read(candidates_).has_value()) << name;
        damage(cache.file());
        EXPECT_FALSE(cache.read(candidates_).has_value()) << name;
    }
}

TEST_F(AutoFrontCache, AFolderItCannotWriteCostsAMeasurementNotTheRun) {
    std::filesystem::create_directories(folder_);
    std::ofstream(folder_ / "auto-front") << "a file where the folder should be";
    const FrontCache cache(folder_, "key");
    EXPECT_NO_THROW(cache.write(measured()));
    EXPECT_FALSE(cache.read(candidates_).has_value());
}

TEST(AutoFrontKey, AFileFingerprintFollowsItsBytes) {
    const auto file = std::filesystem::path(::testing::TempDir()) / ("fingerprint-" + std::to_string(::getpid()));
    std::ofstream(file) << "one";
    const std::string first = fileFingerprint(file);
    std::ofstream(file) << "two";
    EXPECT_NE(fileFingerprint(file), first);
    std::filesystem::remove(file);
    EXPECT_EQ(fileFingerprint(file), "missing");
}

} // namespace
} // namespace sw::game
