#pragma once
// The files a run writes when it ends (--summary, --screenshot, --record, ...), checked
// before it starts: a long run must not end by losing what it measured to a folder that
// cannot be made or written.
#include <filesystem>
#include <string>

namespace sw::game {

// Makes the file's folder when missing; std::runtime_error naming the flag, the file and
// the reason when it cannot be made or written. An empty path is no file: nothing to check.
void checkOutputFile(const std::string& flag, const std::filesystem::path& file);
// The same for a folder the run writes files into.
void checkOutputFolder(const std::string& flag, const std::filesystem::path& folder);

} // namespace sw::game
