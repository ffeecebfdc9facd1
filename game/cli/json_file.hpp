#pragma once
// A JSON file written whole or not at all (a temp file renamed over it), as the summaries
// and the auto tier's cache are: a reader never sees half of one.
#include <nlohmann/json_fwd.hpp>

#include <filesystem>

namespace sw::game {

// A float setting as the summaries write it: to 3 decimals (0.7, not 0.69999998).
double settingForJson(float value);

// Creates the folder if needed; std::runtime_error naming the file when it cannot be written
// (the temp file is removed, an earlier file left as it was).
void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& json);

} // namespace sw::game
