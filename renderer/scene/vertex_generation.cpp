#include "vertex_generation.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace sw::scene::detail {
namespace {

constexpr float kTinyLength = 1e-12f;

glm::vec3 normalizedOr(glm::vec3 v, glm::vec3 fallback) {
    const float length = glm::length(v);
    return length > kTinyLength ? v / length : fallback;
}

// Any unit vector perpendicular to n: project the axis least aligned with n.
glm::vec3 anyPerpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return normalizedOr(axis - n * glm::dot(n, axis), glm::vec3(1, 0, 0));
}

} // namespace

void generateFlatNormals(Primitive& primitive) {
    std::vector<Vertex> corners;
    corners.reserve(primitive.indices.size());
    // The skin attributes follow their vertices into the unshared corners.
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
    if (primitive.skinned()) {
        for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3)
            for (std::size_t k = 0; k < 3; ++k) {
                joints.push_back(primitive.joints[primitive.indices[i + k]]);
                weights.push_back(primitive.weights[primitive.indices[i + k]]);
            }
        primitive.joints = std::move(joints);
        primitive.weights = std::move(weights);
    }
    for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        Vertex a = primitive.vertices[primitive.indices[i]];
        Vertex b = primitive.vertices[primitive.indices[i + 1]];
        Vertex c = primitive.vertices[primitive.indices[i + 2]];
        const glm::vec3 faceNormal =
            normalizedOr(glm::cross(b.position - a.position, c.position - a.position), Vertex{}.normal);
        a.normal = b.normal = c.normal = faceNormal;
        corners.push_back(a);
        corners.push_back(b);
        corners.push_back(c);
    }
    primitive.vertices = std::move(corners);
    primitive.indices.resize(primitive.vertices.size());
    for (std::size_t i = 0; i < primitive.indices.size(); ++i) primitive.indices[i] = static_cast<uint32_t>(i);
}

void generateSmoothNormals(Primitive& primitive) {
    std::vector<glm::vec3> sums(primitive.vertices.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        const uint32_t ia = primitive.indices[i], ib = primitive.indices[i + 1], ic = primitive.indices[i + 2];
        const glm::vec3& a = primitive.vertices[ia].position;
        // The cross product's length is twice the triangle's area: larger faces weigh more.
        const glm::vec3 weighted =
            glm::cross(primitive.vertices[ib].position - a, primitive.vertices[ic].position - a);
        sums[ia] += weighted;
        sums[ib] += weighted;
        sums[ic] += weighted;
    }
    for (std::size_t v = 0; v < sums.size(); ++v) primitive.vertices[v].normal = normalizedOr(sums[v], Vertex{}.normal);
}

void generateTangents(Primitive& primitive, bool hasTexCoords) {
    const std::size_t vertexCount = primitive.vertices.size();
    std::vector<glm::vec3> tangentSums(vertexCount, glm::vec3(0.0f));
    std::vector<glm::vec3> bitangentSums(vertexCount, glm::vec3(0.0f));

    if (hasTexCoords) {
        for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
            const uint32_t corner[3] = {primitive.indices[i], primitive.indices[i + 1], primitive.indices[i + 2]};
            const Vertex& v0 = primitive.vertices[corner[0]];
            const Vertex& v1 = primitive.vertices[corner[1]];
            const Vertex& v2 = primitive.vertices[corner[2]];
            const glm::vec3 edge1 = v1.position - v0.position, edge2 = v2.position - v0.position;
            const glm::vec2 duv1 = v1.uv - v0.uv, duv2 = v2.uv - v0.uv;
            const float det = duv1.x * duv2.y - duv2.x * duv1.y;
            if (std::fabs(det) < kTinyLength) continue; // UVs collapse: no information here
            const float r = 1.0f / det;
            const glm::vec3 dPdu = (edge1 * duv2.y - edge2 * duv1.y) * r;
            const glm::vec3 dPdv = (edge2 * duv1.x - edge1 * duv2.x) * r;
            for (uint32_t c : corner) {
                tangentSums[c] += dPdu;
                bitangentSums[c] += dPdv;
            }
        }
    }

    for (std::size_t v = 0; v < vertexCount; ++v) {
        Vertex& vertex = primitive.vertices[v];
        const glm::vec3 n = vertex.normal;
        const glm::vec3 t = tangentSums[v] - n * glm::dot(n, tangentSums[v]);
        if (glm::length(t) <= kTinyLength) {
            vertex.tangent = glm::vec4(anyPerpendicular(n), 1.0f);
            continue;
        }
        const glm::vec3 tangent = glm::normalize(t);
        // glTF's v runs down the image while a normal map's +Y points up, so the
        // bitangent glTF expects, cross(n, t) * w, is -dP/dv: an unmirrored layout
        // gets w = +1, a mirrored one w = -1.
        const float w = glm::dot(glm::cross(n, tangent), -bitangentSums[v]) < 0.0f ? -1.0f : 1.0f;
        vertex.tangent = glm::vec4(tangent, w);
    }
}

} // namespace sw::scene::detail
