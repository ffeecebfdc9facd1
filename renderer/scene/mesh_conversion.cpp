#include "mesh_conversion.hpp"

#include "accessor_reader.hpp"
#include "load_limits.hpp"
#include "vertex_generation.hpp"

#include <tiny_gltf.h>

#include <cmath>
#include <limits>
#include <optional>

namespace sw::scene::detail {
namespace {

enum class Topology { List, Strip, Fan };

std::optional<Topology> triangleTopology(int mode) {
    switch (mode) {
    case -1: // tinygltf's "absent"; glTF's default is TRIANGLES
    case TINYGLTF_MODE_TRIANGLES: return Topology::List;
    case TINYGLTF_MODE_TRIANGLE_STRIP: return Topology::Strip;
    case TINYGLTF_MODE_TRIANGLE_FAN: return Topology::Fan;
    default: return std::nullopt;
    }
}

bool isPointOrLineMode(int mode) {
    return mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
           mode == TINYGLTF_MODE_LINE_STRIP;
}

std::vector<uint32_t> toTriangleList(const LoadContext& context, const std::string& element,
                                     const std::vector<uint32_t>& order, Topology topology) {
    const std::size_t n = order.size();
    if (topology == Topology::List) {
        if (n % 3 == 0) return order;
        context.warn(element, "TRIANGLES with " + std::to_string(n) + " indices, not a multiple of 3: the last " +
                                  std::to_string(n % 3) + " dropped");
        return std::vector<uint32_t>(order.begin(), order.end() - static_cast<std::ptrdiff_t>(n % 3));
    }
    if (n < 3) context.fail(element, "triangle strip/fan with only " + std::to_string(n) + " vertices");
    if ((n - 2) * 3 > kMaxIndices)
        context.fail(element, "a strip or fan of " + std::to_string(n) + " indices makes " + std::to_string((n - 2) * 3) +
                                  " as a list, over the limit of " + std::to_string(kMaxIndices) + " indices");
    std::vector<uint32_t> list;
    list.reserve((n - 2) * 3);
    for (std::size_t i = 0; i + 2 < n; ++i) {
        if (topology == Topology::Strip) {
            // glTF 2.0 §3.7.2.1: triangle i is {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}},
            // alternating so every triangle keeps the first one's winding.
            list.insert(list.end(), {order[i], order[i + 1 + i % 2], order[i + 2 - i % 2]});
        } else {
            list.insert(list.end(), {order[i + 1], order[i + 2], order[0]});
        }
    }
    return list;
}

std::optional<int> attributeAccessor(const tinygltf::Primitive& primitive, const char* name) {
    const auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end()) return std::nullopt;
    return it->second;
}

// An attribute has one element per position; checked before it is read, so a count no
// bytes back is never allocated.
void requireOnePerVertex(const LoadContext& context, int accessor, const std::string& user, std::size_t vertexCount) {
    const uint64_t count = accessorCount(context, accessor, user);
    if (count != vertexCount) {
        context.fail(elementName("accessors", static_cast<std::size_t>(accessor)),
                     "count " + std::to_string(count) + " for " + user + " differs from the POSITION count " +
                         std::to_string(vertexCount));
    }
}

// Reads an optional attribute and checks it has one element per position.
std::vector<float> readMatchingAttribute(const LoadContext& context, const std::string& element,
                                         std::optional<int> accessor, const char* name, int type,
                                         ComponentRule rule, std::size_t vertexCount) {
    if (!accessor) return {};
    const std::string user = element + ".attributes." + name;
    requireOnePerVertex(context, *accessor, user, vertexCount);
    return readFloatAccessor(context, *accessor, user, type, rule);
}

// KHR_mesh_quantization's integer directions are unit length only to their precision.
void renormalize(const LoadContext& context, std::optional<int> accessor, std::vector<float>& values,
                 std::size_t components) {
    if (!accessor || context.model->accessors[static_cast<std::size_t>(*accessor)].componentType ==
                         TINYGLTF_COMPONENT_TYPE_FLOAT)
        return;
    for (std::size_t i = 0; i + 2 < values.size(); i += components) {
        const glm::vec3 direction(values[i], values[i + 1], values[i + 2]);
        const float length = glm::length(direction);
        if (length <= 0.0f) continue;
        for (std::size_t c = 0; c < 3; ++c) values[i + c] /= length;
    }
}

// A zero or non-finite normal would make every tier's normalize a NaN across the
// triangle; it points along +Z instead, and the file hears of it once.
void replaceDegenerateNormals(const LoadContext& context, const std::string& element, std::vector<float>& normals) {
    std::size_t replaced = 0;
    for (std::size_t i = 0; i + 2 < normals.size(); i += 3) {
        const glm::vec3 normal(normals[i], normals[i + 1], normals[i + 2]);
        const float length = glm::length(normal);
        if (std::isfinite(length) && length > 1e-12f) continue;
        normals[i] = normals[i + 1] = 0.0f;
        normals[i + 2] = 1.0f;
        ++replaced;
    }
    if (replaced)
        context.warn(element + ".attributes.NORMAL", std::to_string(replaced) +
                                                          " normals of zero length or not finite; they point along +Z");
}

std::optional<Primitive> convertPrimitive(const LoadContext& context, const std::vector<Material>& materials,
                                          const tinygltf::Primitive& source, const std::string& element) {
    const auto topology = triangleTopology(source.mode);
    if (!topology) {
        if (isPointOrLineMode(source.mode)) return std::nullopt;
        context.fail(element, "unknown mode " + std::to_string(source.mode));
    }

    const auto positionAccessor = attributeAccessor(source, "POSITION");
    if (!positionAccessor) {
        context.warn(element, "has no POSITION attribute; skipped");
        return std::nullopt;
    }
    requireCountWithin(context, *positionAccessor, element + ".attributes.POSITION", kMaxVertices, "vertices");
    const std::vector<float> positions = readFloatAccessor(context, *positionAccessor, element + ".attributes.POSITION",
                                                           TINYGLTF_TYPE_VEC3, ComponentRule::Position);
    const std::size_t vertexCount = positions.size() / 3;
    if (vertexCount > std::numeric_limits<uint32_t>::max()) {
        context.fail(element, std::to_string(vertexCount) + " vertices do not fit 32-bit indices");
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!std::isfinite(positions[i])) {
            context.fail(elementName("accessors", static_cast<std::size_t>(*positionAccessor)),
                         "POSITION element " + std::to_string(i / 3) + " is not finite");
        }
    }

    std::vector<float> normals =
        readMatchingAttribute(context, element, attributeAccessor(source, "NORMAL"), "NORMAL", TINYGLTF_TYPE_VEC3,
                              ComponentRule::Direction, vertexCount);
    std::vector<float> tangents =
        readMatchingAttribute(context, element, attributeAccessor(source, "TANGENT"), "TANGENT", TINYGLTF_TYPE_VEC4,
                              ComponentRule::Direction, vertexCount);
    renormalize(context, attributeAccessor(source, "NORMAL"), normals, 3);
    replaceDegenerateNormals(context, element, normals);
    renormalize(context, attributeAccessor(source, "TANGENT"), tangents, 4);
    const std::vector<float> uvs =
        readMatchingAttribute(context, element, attributeAccessor(source, "TEXCOORD_0"), "TEXCOORD_0",
                              TINYGLTF_TYPE_VEC2, ComponentRule::TexCoord, vertexCount);
    const std::vector<float> atlasUvs =
        readMatchingAttribute(context, element, attributeAccessor(source, "TEXCOORD_1"), "TEXCOORD_1",
                              TINYGLTF_TYPE_VEC2, ComponentRule::TexCoord, vertexCount);

    const auto jointsAccessor = attributeAccessor(source, "JOINTS_0");
    const auto weightsAccessor = attributeAccessor(source, "WEIGHTS_0");
    if (jointsAccessor.has_value() != weightsAccessor.has_value())
        context.fail(element, std::string("has ") + (jointsAccessor ? "JOINTS_0 without WEIGHTS_0" : "WEIGHTS_0 without JOINTS_0"));
    std::vector<uint32_t> joints;
    if (jointsAccessor) {
        requireOnePerVertex(context, *jointsAccessor, element + ".attributes.JOINTS_0", vertexCount);
        joints = readJointAccessor(context, *jointsAccessor, element + ".attributes.JOINTS_0");
    }
    const std::vector<float> weights =
        readMatchingAttribute(context, element, weightsAccessor, "WEIGHTS_0", TINYGLTF_TYPE_VEC4,
                              ComponentRule::Weights, vertexCount);

    Primitive primitive;
    if (source.material >= 0 || source.material < -1) {
        if (source.material < 0 || static_cast<std::size_t>(source.material) >= context.model->materials.size()) {
            context.fail(element, "material " + std::to_string(source.material) + " out of range (" +
                                      std::to_string(context.model->materials.size()) + " materials)");
        }
    }
    primitive.material = source.material;

    std::vector<uint32_t> order;
    if (source.indices >= 0) {
        requireCountWithin(context, source.indices, element + ".indices", kMaxIndices, "indices");
        order = readIndexAccessor(context, source.indices, element + ".indices");
        for (std::size_t i = 0; i < order.size(); ++i) {
            if (order[i] >= vertexCount) {
                context.fail(elementName("accessors", static_cast<std::size_t>(source.indices)),
                             "index " + std::to_string(order[i]) + " at position " + std::to_string(i) +
                                 " >= vertex count " + std::to_string(vertexCount) + " of " + element);
            }
        }
    } else if (source.indices < -1) {
        context.fail(element, "indices accessor " + std::to_string(source.indices) + " out of range");
    } else {
        order.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) order[i] = static_cast<uint32_t>(i);
    }
    primitive.indices = toTriangleList(context, element, order, *topology);

    primitive.vertices.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        Vertex& vertex = primitive.vertices[v];
        vertex.position = {positions[v * 3], positions[v * 3 + 1], positions[v * 3 + 2]};
        if (!normals.empty()) vertex.normal = {normals[v * 3], normals[v * 3 + 1], normals[v * 3 + 2]};
        if (!tangents.empty()) {
            vertex.tangent = {tangents[v * 4], tangents[v * 4 + 1], tangents[v * 4 + 2], tangents[v * 4 + 3]};
        }
        if (!uvs.empty()) vertex.uv = {uvs[v * 2], uvs[v * 2 + 1]};
        vertex.atlasUv = atlasUvs.empty() ? vertex.uv : glm::vec2(atlasUvs[v * 2], atlasUvs[v * 2 + 1]);
    }
    // The atlas UV stays as the file gives it: a texture transform moves where a texture is
    // read, not where blood lies. Tangents follow the mapped UVs, so they come after.
    if (primitive.material >= 0 && !uvs.empty()) {
        const glm::mat3& map = materials[static_cast<std::size_t>(primitive.material)].uvTransform;
        if (map != glm::mat3(1.0f)) {
            for (Vertex& vertex : primitive.vertices) vertex.uv = glm::vec2(map * glm::vec3(vertex.uv, 1.0f));
            // The atlas is then read from TEXCOORD_0 as stored, which is not where this surface's
            // chart lies: gltfpack drops a TEXCOORD_1 no texture reads, and stores TEXCOORD_0
            // quantized behind such a map.
            if (atlasUvs.empty() && materials[static_cast<std::size_t>(primitive.material)].bloodReceiver)
                context.warn(element, "takes blood but has no TEXCOORD_1, and its TEXCOORD_0 is mapped by "
                                      "KHR_texture_transform: the blood atlas reads TEXCOORD_0 as stored, so its blood "
                                      "may land in another surface's place (gltfpack drops an unused TEXCOORD_1)");
        }
    }

    if (!joints.empty()) {
        primitive.joints.resize(vertexCount);
        primitive.weights.resize(vertexCount);
        for (std::size_t v = 0; v < vertexCount; ++v) {
            glm::vec4 w(weights[v * 4], weights[v * 4 + 1], weights[v * 4 + 2], weights[v * 4 + 3]);
            for (int c = 0; c < 4; ++c)
                if (!std::isfinite(w[c]) || w[c] < 0.0f)
                    context.fail(element + ".attributes.WEIGHTS_0", "vertex " + std::to_string(v) + " has a weight that is negative or not finite");
            const float sum = w.x + w.y + w.z + w.w;
            // The spec asks for a sum of 1; exporters round. A vertex with no weight at all
            // follows the skin's first joint rather than collapsing to the origin.
            primitive.weights[v] = sum > 1e-6f ? w / sum : glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
            for (int c = 0; c < 4; ++c) {
                const uint32_t joint = joints[v * 4 + std::size_t(c)];
                if (joint > 0xFFFFu) context.fail(element + ".attributes.JOINTS_0", "joint index " + std::to_string(joint) + " too large");
                primitive.joints[v][c] = static_cast<uint16_t>(joint);
            }
        }
    }

    // glTF 2.0 §3.7.2.1: without normals, tangents are ignored too.
    const bool haveNormals = !normals.empty();
    if (!haveNormals) {
        // Flat normals give every index a vertex of its own.
        if (primitive.indices.size() > kMaxVertices)
            context.fail(element, "flat normals would need " + std::to_string(primitive.indices.size()) +
                                      " vertices, over the limit of " + std::to_string(kMaxVertices));
        generateFlatNormals(primitive);
    }
    if (!haveNormals || tangents.empty()) generateTangents(primitive, !uvs.empty());

    if (!primitive.vertices.empty()) {
        primitive.bounds.min = primitive.bounds.max = primitive.vertices.front().position;
        for (const Vertex& vertex : primitive.vertices) {
            primitive.bounds.min = glm::min(primitive.bounds.min, vertex.position);
            primitive.bounds.max = glm::max(primitive.bounds.max, vertex.position);
        }
    }
    return primitive;
}

} // namespace

std::vector<Mesh> convertMeshes(const LoadContext& context, const std::vector<Material>& materials) {
    std::vector<Mesh> meshes;
    meshes.reserve(context.model->meshes.size());
    for (std::size_t m = 0; m < context.model->meshes.size(); ++m) {
        const auto& source = context.model->meshes[m];
        Mesh mesh;
        mesh.name = source.name;
        for (std::size_t p = 0; p < source.primitives.size(); ++p) {
            const std::string element = elementName("meshes", m) + "." + elementName("primitives", p);
            if (auto primitive = convertPrimitive(context, materials, source.primitives[p], element)) {
                mesh.primitives.push_back(std::move(*primitive));
            }
        }
        meshes.push_back(std::move(mesh));
    }
    return meshes;
}

} // namespace sw::scene::detail
