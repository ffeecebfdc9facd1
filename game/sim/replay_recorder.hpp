#pragma once
// Records a replay while the game is played: the header at once, then the steps,
// appended to the file at least once a second, each time with the world's state hash
// after the last step written, as a comment (`# state STEP HASH`, which readers skip). A
// process killed at any moment leaves a replay of every step up to its last flush, and
// that replay plays to the hash the comment names. A write that fails (a full disk) stops
// the recording with one message, the file cut back to its last whole flush; the game
// goes on. Ten hours (kMaxReplayFrames) end the recording the same way.
#include "sim/input.hpp"
#include "sim/world.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

namespace sw::game {

class ReplayRecorder {
public:
    // Throws ReplayError naming the file when it cannot be created.
    ReplayRecorder(std::filesystem::path path, uint64_t seed, const std::string& levelId,
                   std::chrono::milliseconds flushEvery = std::chrono::seconds(1));
    ~ReplayRecorder(); // drops the steps since the last flush: call flush() at the end
    ReplayRecorder(const ReplayRecorder&) = delete;
    ReplayRecorder& operator=(const ReplayRecorder&) = delete;

    // One step's input, after `world` took it (its hash is taken when a flush is due).
    void record(const InputFrame& input, const World& world);
    // Writes what is pending now, with `world`'s state after the last step recorded.
    void flush(const World& world);
    bool recording() const { return fd_ >= 0; }

private:
    void writePending();
    void stop(const std::string& reason);

    std::filesystem::path path_;
    std::chrono::milliseconds flushEvery_;
    std::chrono::steady_clock::time_point lastFlush_;
    int fd_ = -1;
    std::string pending_; // whole lines not yet written
    InputFrame run_;
    uint64_t runLength_ = 0;
    uint64_t steps_ = 0;      // recorded
    uint64_t committed_ = 0;  // bytes of the file written whole
};

} // namespace sw::game
