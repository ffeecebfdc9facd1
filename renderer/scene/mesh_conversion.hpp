#pragma once
// glTF meshes to Scene meshes: attributes read and validated, every topology
// turned into a triangle list, quantized ones dequantized, UVs mapped by the
// material's texture transform, missing normals and tangents generated.
#include "load_context.hpp"

namespace sw::scene::detail {

// Points and lines (modes 0-3) are skipped without error: the renderer draws
// triangles only, and a file mixing lines (e.g. a wireframe helper) with real
// geometry should still load. Such a mesh may end up with no primitives. A primitive
// without POSITION is skipped, and a list's last incomplete triangle dropped, each
// with a warning.
// `materials` (already converted) give each primitive's UV map (Material::uvTransform).
std::vector<Mesh> convertMeshes(const LoadContext& context, const std::vector<Material>& materials);

} // namespace sw::scene::detail
