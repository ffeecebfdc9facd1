#pragma once
// Fills in vertex data a file may omit: normals (flat or smooth) and tangents.
#include "scene.hpp"

namespace sw::scene::detail {

// glTF 2.0 §3.7.2.1: "When normals are not specified, client implementations MUST
// calculate flat normals". Flat normals need one vertex per triangle corner, so
// this un-indexes the primitive (indices become 0..n-1).
void generateFlatNormals(Primitive& primitive);

// Area-weighted average of the faces around each vertex; keeps the indexing.
// Not used by the loader (the spec asks for flat), offered for tools.
void generateSmoothNormals(Primitive& primitive);

// Per-vertex tangents from the UV layout: per-triangle dP/du and dP/dv are summed
// at each vertex, the tangent is Gram-Schmidt orthonormalised against the normal
// and w records handedness. Without UVs (or where the UVs are degenerate) the
// tangent is any unit vector perpendicular to the normal, w = +1.
void generateTangents(Primitive& primitive, bool hasTexCoords);

} // namespace sw::scene::detail
