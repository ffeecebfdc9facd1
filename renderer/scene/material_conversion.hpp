#pragma once
// Images, samplers, textures and materials, with every cross reference checked.
#include "load_context.hpp"

#include <map>
#include <string>

namespace sw::scene::detail {

// `parseWarnings` is tinygltf's warning text: it explains why an external image
// has no pixels (tinygltf only warns when the file is missing).
// An image in `undecodable` (index -> why) becomes one white texel, with a warning.
std::vector<Image> convertImages(const LoadContext& context, const std::string& parseWarnings,
                                 const std::map<int, std::string>& undecodable);
std::vector<Sampler> convertSamplers(const LoadContext& context);
// A texture's image is its EXT_texture_webp source where it has one, unless that image is
// in `undecodable` and a core source exists to fall back on.
std::vector<Texture> convertTextures(const LoadContext& context, const std::map<int, std::string>& undecodable);
std::vector<Material> convertMaterials(const LoadContext& context);

} // namespace sw::scene::detail
