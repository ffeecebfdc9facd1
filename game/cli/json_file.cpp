#include "json_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace sw::game {

double settingForJson(float value) { return std::round(double(value) * 1000.0) / 1000.0; }

void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& json) {
    std::error_code error;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
    // A name of this process's own: processes may share the folder.
    const std::filesystem::path temp = file.string() + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp);
        out << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n"; // a path need not be UTF-8
        out.close();
        if (!out) {
            std::filesystem::remove(temp, error);
            throw std::runtime_error(file.string() + ": cannot be written");
        }
    }
    std::filesystem::rename(temp, file, error);
    if (error) {
        const std::string reason = error.message();
        std::filesystem::remove(temp, error);
        throw std::runtime_error(file.string() + ": cannot be written: " + reason);
    }
}

} // namespace sw::game
