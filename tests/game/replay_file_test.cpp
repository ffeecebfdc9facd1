// The replay text format: round trips, and clear errors for malformed files.
#include "sim/replay_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sw::game {
namespace {

Replay sampleReplay() {
    Replay replay;
    replay.seed = 18446744073709551615ull; // the largest seed survives
    replay.levelId = "test_level";
    InputFrame aimUpLeft;
    aimUpLeft.aim = {-0.123456789f, 0.987654321f};
    aimUpLeft.press(Button::Left).press(Button::Fire);
    InputFrame everything;
    everything.buttons = kAllButtonsMask;
    everything.aim = {1e-7f, -3.5f};
    replay.frames = {InputFrame{}, InputFrame{}, aimUpLeft, everything, everything, InputFrame{}};
    return replay;
}

std::string errorOf(const std::string& text) {
    try {
        parseReplay(text, "bad.replay");
    } catch (const ReplayError& error) {
        return error.what();
    }
    return "";
}

const std::string kHeader = "sweetwater-replay 1\nseed 5\nlevel test_level\n";

TEST(ReplayFile, FormatThenParseGivesBackEveryFrameExactly) {
    const Replay original = sampleReplay();
    const std::string text = formatReplay(original);
    const Replay parsed = parseReplay(text, "memory");
    EXPECT_EQ(parsed.version, original.version);
    EXPECT_EQ(parsed.seed, original.seed);
    EXPECT_EQ(parsed.levelId, original.levelId);
    ASSERT_EQ(parsed.frames.size(), original.frames.size());
    for (std::size_t i = 0; i < original.frames.size(); ++i) {
        EXPECT_EQ(parsed.frames[i].buttons, original.frames[i].buttons) << i;
        EXPECT_EQ(parsed.frames[i].aim.x, original.frames[i].aim.x) << i; // bit-exact, not near
        EXPECT_EQ(parsed.frames[i].aim.y, original.frames[i].aim.y) << i;
    }
    EXPECT_NE(text.find("2 none 0 0\n"), std::string::npos) << "repeats are run-length encoded:\n" << text;
    EXPECT_NE(text.find("left+fire"), std::string::npos) << text;
}

TEST(ReplayFile, WriteThenReadRoundTripsThroughAFile) {
    const auto path = std::filesystem::temp_directory_path() / ("sw_replay_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".replay");
    writeReplay(path, sampleReplay());
    const Replay read = readReplay(path);
    std::filesystem::remove(path);
    EXPECT_EQ(read.frames, sampleReplay().frames);
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp")) << "the temporary was renamed";
}

TEST(ReplayFile, CommentsBlankLinesAndCrlfAreAccepted) {
    const Replay replay = parseReplay("# recorded by hand\r\nsweetwater-replay 1\r\n\r\nseed 5\r\nlevel x\r\n# go\r\n3 right+jump 1 0\r\n", "memory");
    ASSERT_EQ(replay.frames.size(), 3u);
    EXPECT_TRUE(replay.frames[2].held(Button::Jump));
}

TEST(ReplayFile, MalformedFilesNameTheFileTheLineAndTheProblem) {
    struct Case {
        std::string text;
        std::string expected;
    };
    const std::vector<Case> cases{
        {"", "bad.replay: empty file"},
        {"hello\n", "bad.replay:1: not a replay"},
        {"sweetwater-replay 9\n", "bad.replay:1: unsupported replay version 9"},
        {"sweetwater-replay x\n", "bad.replay:1: version 'x' is not an integer"},
        {"sweetwater-replay 1\nlevel a\n", "bad.replay:2: expected 'seed"},
        {"sweetwater-replay 1\nseed -3\nlevel a\n", "bad.replay:2: seed '-3'"},
        {"sweetwater-replay 1\nseed 1\nlevel a/b\n", "bad.replay:3: level id 'a/b'"},
        {kHeader + "1 none 0 0\n2 right+dance 0 0\n", "bad.replay:5: unknown button 'dance'"},
        {kHeader + "0 none 0 0\n", "bad.replay:4: repeat '0' is not a positive integer"},
        {kHeader + "1 none 0\n", "bad.replay:4: expected '<repeat> <buttons> <aim x> <aim y>', got 3 fields"},
        {kHeader + "1 none nan 0\n", "bad.replay:4: aim x 'nan' is not a finite number"},
        {kHeader + "1 none 0 1e99\n", "bad.replay:4: aim y '1e99'"},
        {kHeader + "1 right+ 0 0\n", "bad.replay:4: unknown button ''"},
        {kHeader + "99999999999 none 0 0\n", "bad.replay:4: more than"},
    };
    for (const Case& c : cases) {
        const std::string message = errorOf(c.text);
        EXPECT_EQ(message.rfind(c.expected, 0), 0u) << "input:\n" << c.text << "\ngot: " << message;
    }
}

TEST(ReplayFile, AMissingFileIsAClearError) {
    try {
        readReplay("/nonexistent/run.replay");
        FAIL();
    } catch (const ReplayError& error) {
        EXPECT_STREQ(error.what(), "/nonexistent/run.replay: cannot open the replay for reading");
    }
}

} // namespace
} // namespace sw::game
