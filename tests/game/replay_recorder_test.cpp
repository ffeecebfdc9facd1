// A replay recorded while it is played: killed with SIGKILL at a random moment, the file
// still holds every step up to its last flush, and replays to the hash it recorded there.
#include "test_support.hpp"

#include "sim/replay_file.hpp"
#include "sim/replay_recorder.hpp"
#include "sim/test_level.hpp"
#include "../private_tmpfs.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace sw::game {
namespace {

namespace fs = std::filesystem;

fs::path freshFile(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("sw-recorder-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / name;
    fs::remove(file);
    return file;
}

std::string readAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct StateLine {
    uint64_t step = 0, hash = 0;
};

// The last `# state STEP HASH` comment.
std::optional<StateLine> lastState(const std::string& text) {
    const auto at = text.rfind("# state ");
    if (at == std::string::npos) return std::nullopt;
    std::istringstream line(text.substr(at + 8));
    StateLine state;
    std::string hash;
    line >> state.step >> hash;
    std::from_chars(hash.data(), hash.data() + hash.size(), state.hash, 16);
    return state;
}

uint64_t replayedHash(const Replay& replay) {
    World world(makeTestLevel(), test::shippedWeapons(), replay.seed);
    for (const InputFrame& input : replay.frames) world.step(input);
    return world.stateHash();
}

// Back and forth near the spawn, jumping and firing: a game that never ends (the world
// stops counting steps at the exit), recorded as it is played until the process is killed.
InputFrame restless(uint64_t step) {
    InputFrame input;
    input.press((step / 40) % 2 == 0 ? Button::Right : Button::Left);
    if (step % 25 == 0) input.press(Button::Jump);
    if ((step / 7) % 3 == 0) input.press(Button::Fire);
    input.aim = {1.0f, static_cast<float>(step % 11) * 0.1f - 0.5f};
    return input;
}

// In the forked child: never returns into the test runner, whatever happens.
[[noreturn]] void recordForEver(const fs::path& file) {
    try {
        World world(makeTestLevel(), test::shippedWeapons(), 77);
        ReplayRecorder recorder(file, 77, makeTestLevel().id, std::chrono::milliseconds(20));
        for (uint64_t i = 0;; ++i) {
            const InputFrame input = restless(i);
            world.step(input);
            recorder.record(input, world);
            if (i % 64 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1)); // a game's pace, roughly
        }
    } catch (...) {
    }
    ::_exit(2);
}

// Waits (up to 30 s, for a loaded machine) until `file` holds a first flush.
bool firstFlushIn(const fs::path& file) {
    for (int i = 0; i < 3000; ++i) {
        if (readAll(file).find("# state ") != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

TEST(ReplayRecorder, AKillAtAnyMomentLeavesAReplayOfEveryFlushedStep) {
    for (const int milliseconds : {0, 130, 370}) {
        const fs::path file = freshFile("killed.replay");
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) recordForEver(file);
        const bool flushed = firstFlushIn(file);
        std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds)); // then a kill at some other moment
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the recording process ended by itself";
        ASSERT_TRUE(flushed) << "no flush within 30 s";

        const std::string text = readAll(file);
        ASSERT_FALSE(text.empty());
        EXPECT_EQ(text.back(), '\n') << "a flush writes whole lines";
        const Replay replay = parseReplay(text, file.string());
        const auto state = lastState(text);
        ASSERT_TRUE(state);
        // Steps after the last flush were never written: the file ends at that flush.
        EXPECT_EQ(replay.frames.size(), state->step) << milliseconds << " ms";
        EXPECT_EQ(replayedHash(replay), state->hash) << "the replay plays to the state recorded with it";
    }
}

TEST(ReplayRecorder, AFinishedRecordingHoldsEveryStepAndReadsBackAsTheGameWasPlayed) {
    const fs::path file = freshFile("finished.replay");
    const Replay demo = makeTestLevelDemo();
    World world(makeTestLevel(), test::shippedWeapons(), demo.seed);
    {
        ReplayRecorder recorder(file, demo.seed, demo.levelId, std::chrono::hours(1)); // no flush until the end
        for (const InputFrame& input : demo.frames) {
            world.step(input);
            recorder.record(input, world);
        }
        recorder.flush(world);
    }
    const Replay read = readReplay(file);
    EXPECT_EQ(read.frames, demo.frames);
    EXPECT_EQ(read.seed, demo.seed);
    EXPECT_EQ(lastState(readAll(file))->hash, world.stateHash());
}

TEST(ReplayRecorder, AFileThatCannotBeCreatedIsRefusedByName) {
    const fs::path file = freshFile("dir") / "no" / "such" / "folder.replay";
    try {
        ReplayRecorder recorder(file, 1, "test_level");
        FAIL() << "created " << file;
    } catch (const ReplayError& error) {
        EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
    }
}

// In the death test's child: a recording on a 32 KiB tmpfs, flushed once, then the disk
// filled. The replay's last page still has room, so the next flush is cut short part-way
// (a partial write), not refused: the file must go back to its first flush, whole.
[[noreturn]] void recordOntoAFullDisk(const fs::path& dir) {
    if (!sw::test::mountPrivateTmpfs(dir, "32k")) {
        std::fprintf(stderr, "cannot mount a tmpfs at %s\n", dir.c_str());
        std::_Exit(2);
    }
    const fs::path file = dir / "full.replay";
    World world(makeTestLevel(), test::shippedWeapons(), 77);
    ReplayRecorder recorder(file, 77, makeTestLevel().id, std::chrono::hours(1)); // flushes only when asked
    uint64_t step = 0;
    const auto play = [&](uint64_t steps) {
        for (const uint64_t end = step + steps; step < end; ++step) {
            const InputFrame input = restless(step);
            world.step(input);
            recorder.record(input, world);
        }
    };
    play(200);
    recorder.flush(world);
    const std::string flushed = readAll(file);
    sw::test::fillTheDisk(dir);
    play(5000); // far more than a page of lines
    recorder.flush(world);
    const std::string text = readAll(file);
    const auto state = lastState(text);
    const Replay replay = parseReplay(text, file.string());
    const bool stopped = !recorder.recording(), kept = text == flushed;
    const bool replays = state && replay.frames.size() == state->step && replayedHash(replay) == state->hash;
    std::fprintf(stderr, "stopped %d, the first flush kept whole %d (%zu bytes, %zu before), replays %d\n", stopped, kept,
                 text.size(), flushed.size(), replays);
    std::_Exit(stopped && kept && replays ? 0 : 1);
}

} // namespace

TEST(ReplayRecorderFaults, AFullDiskEndsTheRecordingAtItsLastWholeFlush) {
    const fs::path dir = freshFile("full-disk");
    fs::create_directories(dir);
    if (!sw::test::privateMountsAllowed(dir)) GTEST_SKIP() << "no mount namespace here (needs root): the disk cannot be filled safely";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(recordOntoAFullDisk(dir), ::testing::ExitedWithCode(0), "recording stopped: .*full.replay: .*No space left");
}

} // namespace sw::game
