#pragma once
// EXT_meshopt_compression: a buffer view may hold its bytes compressed in another
// buffer. Each one is decoded here (libmeshoptimizer) into the range of its own buffer
// that the view names, so every accessor reads it like any other view. That buffer is
// often a fallback with no data of its own (gltfpack -cc writes one), which
// gltf_document gives bytes to before this runs.
#include <string>

namespace tinygltf {
class Model;
}

namespace sw::scene::detail {

inline constexpr const char* kMeshoptExtension = "EXT_meshopt_compression";

// Throws LoadError("<path>: bufferViews[i].extensions.EXT_meshopt_compression: ...")
// for a range outside its buffer, a stride or count the mode forbids, or damaged data.
void decodeMeshoptViews(const std::string& path, tinygltf::Model& model);

} // namespace sw::scene::detail
