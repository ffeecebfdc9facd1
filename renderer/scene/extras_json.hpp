#pragma once
// tinygltf keeps "extras" as a tinygltf::Value tree; the Scene carries it as JSON text.
#include <tiny_gltf.h>

#include <string>

namespace sw::scene::detail {

// "" for an absent (null) value, otherwise compact JSON.
std::string extrasToJson(const tinygltf::Value& extras);

} // namespace sw::scene::detail
