#pragma once
// Skins and animations: joints, inverse bind matrices and every skinned primitive's
// joint indices checked against each other; animation samplers proven well formed
// (increasing finite key times, the right number of values) before anything samples them.
#include "load_context.hpp"

namespace sw::scene::detail {

// Needs scene.nodes and scene.meshes.
std::vector<Skin> convertSkins(const LoadContext& context, const Scene& scene);
// Needs scene.nodes.
std::vector<Animation> convertAnimations(const LoadContext& context, const Scene& scene);

} // namespace sw::scene::detail
