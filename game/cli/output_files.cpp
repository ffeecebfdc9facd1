#include "output_files.hpp"

#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace sw::game {

void checkOutputFolder(const std::string& flag, const std::filesystem::path& folder) {
    if (folder.empty()) return;
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error || !std::filesystem::is_directory(folder))
        throw std::runtime_error(flag + " " + folder.string() + ": the folder cannot be made: " +
                                 (error ? error.message() : "a file of that name is in the way"));
    if (::access(folder.c_str(), W_OK) != 0)
        throw std::runtime_error(flag + " " + folder.string() + ": the folder cannot be written to");
}

void checkOutputFile(const std::string& flag, const std::filesystem::path& file) {
    if (file.empty()) return;
    try {
        checkOutputFolder(flag, file.has_parent_path() ? file.parent_path() : std::filesystem::path("."));
    } catch (const std::runtime_error& folder) {
        throw std::runtime_error(flag + " " + file.string() + ": cannot be written (" +
                                 std::string(folder.what()).substr(flag.size() + 1) + ")");
    }
    if (std::filesystem::is_directory(file)) throw std::runtime_error(flag + " " + file.string() + ": is a folder, not a file");
}

} // namespace sw::game
