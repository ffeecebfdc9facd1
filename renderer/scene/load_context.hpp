#pragma once
// What every conversion step shares: the file name that prefixes each error and
// warning, and the parsed tinygltf model.
#include "scene.hpp"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace sw::scene::detail {

struct LoadContext {
    std::string file; // the path as the caller gave it
    const tinygltf::Model* model = nullptr;
    std::vector<std::string>* warnings = nullptr; // where warn() appends; nullptr drops them
    bool meshQuantization = false; // the file declares KHR_mesh_quantization: integer attributes allowed

    // Throws LoadError("<file>: <element>: <problem>").
    [[noreturn]] void fail(const std::string& element, const std::string& problem) const;
    // For what the loader skips or trims and still draws the rest: "<file>: <element>: <problem>".
    void warn(const std::string& element, const std::string& problem) const;
};

// For the steps that run on the tinygltf model before a LoadContext exists (decoding
// compressed views and primitives): fail("problem") throws "<path>: <element>: problem".
struct ElementFailure {
    std::string path;
    std::string element;
    [[noreturn]] void operator()(const std::string& problem) const;
};

// "accessors[3]" — the element names in messages follow the glTF JSON paths.
std::string elementName(const char* array, std::size_t index);

} // namespace sw::scene::detail
