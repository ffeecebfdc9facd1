#pragma once
// A small tmpfs of a test's own, for faults a real disk makes (full, read-only) without
// touching the machine's: mounted in a mount namespace private to the process that calls
// it (a death test's child), so nothing outside sees it and it goes when the process does.
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sw::test {

// True when the system lets us (root, or CAP_SYS_ADMIN in a container), so the disk-full
// and read-only cases run for real instead of pretending.
inline bool mountPrivateTmpfs(const std::filesystem::path& dir, const char* size) {
    if (::unshare(CLONE_NEWNS) != 0) return false;
    if (::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return false;
    const std::string options = std::string("size=") + size;
    return ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
}

// Whether a child can mount one at `probe` (an empty folder): the test skips when not.
inline bool privateMountsAllowed(const std::filesystem::path& probe) {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(mountPrivateTmpfs(probe, "16k") ? 0 : 1);
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Fills the file system holding `dir` until a write fails (ENOSPC), with `dir`/filler.
inline void fillTheDisk(const std::filesystem::path& dir) {
    std::ofstream filler(dir / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), static_cast<std::streamsize>(block.size()))) {}
}

} // namespace sw::test
