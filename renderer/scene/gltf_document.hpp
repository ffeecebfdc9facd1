#pragma once
// Turns a file on disk into a tinygltf::Model, or a LoadError naming the file.
// Everything tinygltf itself does not guard against (GLB header fields, nesting
// depth, image buffer views, decoded image size, which files it may read) is
// checked here before tinygltf sees it.
#include <tiny_gltf.h>

#include <map>
#include <string>
#include <vector>

namespace sw::scene::detail {

struct ParsedDocument {
    tinygltf::Model model;
    std::string warnings; // tinygltf's warnings, one per line; used to explain a missing image
    std::map<int, std::string> undecodableImages; // index -> why: drawn white (ImageLoadState)
    std::vector<std::string> loaderWarnings;      // "<path>: <element>: ...", for Scene::warnings
};

ParsedDocument parseGltfDocument(const std::string& path);

} // namespace sw::scene::detail
