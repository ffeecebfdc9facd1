#pragma once
// What every conversion step shares: the file name that prefixes each error and
// the parsed tinygltf model.
#include "scene.hpp"

#include <string>

namespace tinygltf {
class Model;
}

namespace sw::scene::detail {

struct LoadContext {
    std::string file; // the path as the caller gave it
    const tinygltf::Model* model = nullptr;

    // Throws LoadError("<file>: <element>: <problem>").
    [[noreturn]] void fail(const std::string& element, const std::string& problem) const;
};

// "accessors[3]" — the element names in messages follow the glTF JSON paths.
std::string elementName(const char* array, std::size_t index);

} // namespace sw::scene::detail
