#pragma once
// The comparison scenes of the tier matrix, read from a list file: one "NAME PATH" per
// line, PATH relative to the list file's folder; '#' starts a comment.
#include <filesystem>
#include <string>
#include <vector>

namespace sw::matrix {

struct MatrixScene {
    std::string name;
    std::filesystem::path file;
};

// Throws std::runtime_error naming the list file and line for a malformed entry.
std::vector<MatrixScene> readSceneList(const std::filesystem::path& listFile);

} // namespace sw::matrix
