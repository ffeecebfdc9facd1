#pragma once
// Replays: the seed, the level and every step's input; running them through a fresh
// World reproduces the game exactly. The text format is described in docs/game-core.md:
//
//   sweetwater-replay 1
//   seed 1234
//   level test_level
//   # comment lines and blank lines are ignored
//   <repeat> <buttons> <aim x> <aim y>      e.g.  "30 right+fire 1 0"
//
// Aim components are written with 9 significant digits, which round-trips any float.
#include "sim/input.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sw::game {

inline constexpr int kReplayFormatVersion = 1;
// Ten hours at 60 Hz: a replay longer than this is a corrupt file, not a game.
inline constexpr std::uint64_t kMaxReplayFrames = 10ull * 3600ull * 60ull;

struct Replay {
    int version = kReplayFormatVersion;
    std::uint64_t seed = 0;
    std::string levelId;
    std::vector<InputFrame> frames; // one per simulation step
};

// The message names the file, the line and what is wrong.
class ReplayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

Replay parseReplay(std::string_view text, const std::string& sourceName);
Replay readReplay(const std::filesystem::path& path);
std::string formatReplay(const Replay& replay);
// One input line: `repeat` steps of `frame`, newline included.
std::string formatReplayRun(std::uint64_t repeat, const InputFrame& frame);
// Writes to a temporary beside the target and renames it: a crash leaves the old file.
void writeReplay(const std::filesystem::path& path, const Replay& replay);

} // namespace sw::game
