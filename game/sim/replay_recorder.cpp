#include "sim/replay_recorder.hpp"

#include "sim/replay_file.hpp"

#include <sys/types.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>

namespace sw::game {

ReplayRecorder::ReplayRecorder(std::filesystem::path path, uint64_t seed, const std::string& levelId,
                               std::chrono::milliseconds flushEvery)
    : path_(std::move(path)), flushEvery_(flushEvery), lastFlush_(std::chrono::steady_clock::now()) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw ReplayError(path_.string() + ": cannot be created: " + std::strerror(errno));
    Replay header;
    header.seed = seed;
    header.levelId = levelId;
    pending_ = formatReplay(header);
    writePending();
}

// Steps after the last flush are dropped, as a kill would drop them: the file always ends
// at a state line (an exception ends the game before its flush).
ReplayRecorder::~ReplayRecorder() {
    if (fd_ >= 0) ::close(fd_);
}

void ReplayRecorder::record(const InputFrame& input, const World& world) {
    if (fd_ < 0) return;
    if (runLength_ > 0 && !(input == run_)) {
        pending_ += formatReplayRun(runLength_, run_);
        runLength_ = 0;
    }
    run_ = input;
    ++runLength_;
    if (++steps_ == kMaxReplayFrames) { // what a reader takes at most
        flush(world);
        if (fd_ >= 0) stop("ten hours recorded, the most a replay holds");
        return;
    }
    if (std::chrono::steady_clock::now() - lastFlush_ >= flushEvery_) flush(world);
}

void ReplayRecorder::flush(const World& world) {
    lastFlush_ = std::chrono::steady_clock::now();
    if (fd_ < 0) return;
    if (runLength_ == 0 && pending_.empty()) return;
    if (runLength_ > 0) pending_ += formatReplayRun(runLength_, run_);
    runLength_ = 0;
    char state[64];
    std::snprintf(state, sizeof state, "# state %" PRIu64 " %016" PRIx64 "\n", world.stepCount(),
                  world.stateHash());
    pending_ += state;
    writePending();
}

// One write() of whole lines: a kill between two flushes leaves the file at a line's end.
// A write that fails part-way is cut back to the last flush, so the file still parses.
void ReplayRecorder::writePending() {
    size_t written = 0;
    while (fd_ >= 0 && written < pending_.size()) {
        const ssize_t n = ::write(fd_, pending_.data() + written, pending_.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string reason = n < 0 ? std::strerror(errno) : "nothing could be written";
            if (::ftruncate(fd_, static_cast<off_t>(committed_)) != 0) {} // best effort: the flushes before stay whole
            stop(reason);
            break;
        }
        written += static_cast<size_t>(n);
    }
    if (fd_ >= 0) committed_ += pending_.size();
    pending_.clear();
}

void ReplayRecorder::stop(const std::string& reason) {
    std::fprintf(stderr, "sweetwater: recording stopped: %s: %s\n", path_.c_str(), reason.c_str());
    ::close(fd_);
    fd_ = -1;
}

} // namespace sw::game
