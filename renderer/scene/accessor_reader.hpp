#pragma once
// Reads accessors into plain arrays after checking every byte they touch lies in
// its buffer view and buffer, with 64-bit overflow-checked size arithmetic.
#include "load_context.hpp"
#include "load_limits.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sw::scene::detail {


// Which component types an accessor may have where it is read: glTF 2.0's table of
// attributes and animation outputs, widened by KHR_mesh_quantization's where the
// file declares it (LoadContext::meshQuantization).
enum class ComponentRule {
    FloatOnly, // animation times, inverse bind matrices, translations and scales
    Position,  // float; quantized: any byte or short, normalized or not
    Direction, // NORMAL, TANGENT: float; quantized: normalized byte or short
    TexCoord,  // float, normalized unsigned byte/short; quantized: any byte or short
    Weights,   // WEIGHTS_n: float, normalized unsigned byte/short
    Rotation,  // animation rotations: float, or any normalized byte/short
};

// The accessor's element count, its index checked, before anything is read or allocated.
uint64_t accessorCount(const LoadContext& context, int accessorIndex, const std::string& user);
// Fails "accessors[i]: count N for <user> is over the limit of M <what>" (load_limits.hpp)
// before the accessor is read.
void requireCountWithin(const LoadContext& context, int accessorIndex, const std::string& user, uint64_t limit,
                        const char* what);

// Returns count * components floats, normalised integers mapped to [0,1] / [-1,1].
// `user` names the referencing element for messages about the index itself,
// e.g. "meshes[0].primitives[1].attributes.NORMAL".
std::vector<float> readFloatAccessor(const LoadContext& context, int accessorIndex, const std::string& user,
                                     int requiredType, ComponentRule rule);

// JOINTS_n: VEC4 of unsigned byte or short, never normalized.
std::vector<uint32_t> readJointAccessor(const LoadContext& context, int accessorIndex, const std::string& user);

// MAT4 floats (inverse bind matrices), 16 per element, column-major.
std::vector<float> readMatrixAccessor(const LoadContext& context, int accessorIndex, const std::string& user);

// Scalar unsigned byte/short/int indices.
std::vector<uint32_t> readIndexAccessor(const LoadContext& context, int accessorIndex, const std::string& user);

} // namespace sw::scene::detail
