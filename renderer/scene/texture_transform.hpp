#pragma once
// KHR_texture_transform: an offset, rotation and scale of a texture's UVs. Every
// texture of one of our materials reads the primitive's one UV set, so a material
// gets one map, which the mesh conversion applies to its primitives' UVs.
#include "load_context.hpp"

#include <glm/glm.hpp>

namespace tinygltf {
struct Material;
}

namespace sw::scene::detail {

// The base colour texture's transform (else the normal map's, else the emissive
// texture's); a warning for each other texture whose transform differs, since it is
// drawn with this one. Identity where none has the extension.
glm::mat3 materialUvTransform(const LoadContext& context, const std::string& element, const tinygltf::Material& material);

} // namespace sw::scene::detail
