#include "blood_atlas.hpp"

#include "blood_seams.hpp"
#include "seam_table.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sw::render {
namespace {

bool isReceiver(const scene::Scene& scene, int material) {
    return material >= 0 && scene.materials[static_cast<size_t>(material)].bloodReceiver;
}

// The material's normal map as CPU pixels, or null; sampled nearest, wrapping.
struct NormalSource {
    const scene::Image* image = nullptr;
    float scale = 1.0f;
    glm::vec2 slopeAt(glm::vec2 uv) const {
        if (!image || image->width == 0 || image->height == 0) return glm::vec2(0.0f);
        const auto wrap = [](float t, uint32_t size) {
            const float f = t - std::floor(t);
            return std::min(static_cast<uint32_t>(f * static_cast<float>(size)), size - 1);
        };
        const size_t x = wrap(uv.x, image->width), y = wrap(uv.y, image->height);
        const uint8_t* texel = &image->rgba8[(y * image->width + x) * 4];
        return glm::vec2(texel[0] / 127.5f - 1.0f, texel[1] / 127.5f - 1.0f) * scale;
    }
};

NormalSource normalSourceOf(const scene::Scene& scene, int material) {
    const scene::Material& m = scene.materials[static_cast<size_t>(material)];
    if (m.normalTexture < 0) return {};
    const int image = scene.textures[static_cast<size_t>(m.normalTexture)].image;
    if (image < 0) return {};
    return {&scene.images[static_cast<size_t>(image)], m.normalScale};
}

struct WorldVertex {
    glm::vec3 position, normal, tangent;
    float bitangentSign;
    glm::vec2 uv, atlasUv;
};

WorldVertex toWorld(const scene::Vertex& v, const glm::mat4& world, const glm::mat3& normalMatrix) {
    return {glm::vec3(world * glm::vec4(v.position, 1.0f)), glm::normalize(normalMatrix * v.normal),
            glm::normalize(glm::mat3(world) * glm::vec3(v.tangent)), v.tangent.w, v.uv, v.atlasUv};
}

// The flow at one point of a triangle, in the atlas's texel axes.
glm::vec2 flowAt(const WorldVertex& p, glm::vec3 atlasU, glm::vec3 atlasV, glm::vec3 gravity, const NormalSource& normals) {
    const glm::vec3 n = glm::normalize(p.normal);
    glm::vec3 along = (gravity - n * glm::dot(n, gravity)) * kBloodFlowStrengths.gravity;
    // The normal map's slope points downhill (away from bumps): blood follows it.
    const glm::vec2 slope = normals.slopeAt(p.uv);
    const glm::vec3 bitangent = glm::cross(n, p.tangent) * p.bitangentSign;
    along += (p.tangent * slope.x + bitangent * slope.y) * kBloodFlowStrengths.normalMap;
    return {glm::dot(along, atlasU), glm::dot(along, atlasV)};
}

void rasterizeTriangle(BloodAtlas& atlas, std::vector<uint8_t>& covered, const WorldVertex (&v)[3], glm::vec3 gravity,
                       const NormalSource& normals, const std::string& where) {
    const uint32_t width = atlas.surface.width, height = atlas.surface.height;
    const glm::vec2 size(static_cast<float>(width), static_cast<float>(height));
    const glm::vec2 a = v[0].atlasUv * size, b = v[1].atlasUv * size, c = v[2].atlasUv * size;
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12f) return; // covers no texel centre
    // World directions of +1 atlas u and +1 atlas v across the triangle.
    const glm::vec2 du1 = v[1].atlasUv - v[0].atlasUv, du2 = v[2].atlasUv - v[0].atlasUv;
    const glm::vec3 dp1 = v[1].position - v[0].position, dp2 = v[2].position - v[0].position;
    const float det = du1.x * du2.y - du1.y * du2.x;
    const glm::vec3 alongU = (dp1 * du2.y - dp2 * du1.y) / det;
    const glm::vec3 alongV = (dp2 * du1.x - dp1 * du2.x) / det;
    if (!(glm::length(alongU) > 0.0f) || !(glm::length(alongV) > 0.0f))
        throw std::runtime_error(where + ": degenerate blood atlas mapping (TEXCOORD_1)");
    const glm::vec3 atlasU = glm::normalize(alongU), atlasV = glm::normalize(alongV);

    const auto lo = glm::max(glm::floor(glm::min(a, glm::min(b, c))), glm::vec2(0.0f));
    const auto hi = glm::min(glm::ceil(glm::max(a, glm::max(b, c))), size);
    for (auto y = static_cast<uint32_t>(lo.y); y < static_cast<uint32_t>(hi.y); ++y) {
        for (auto x = static_cast<uint32_t>(lo.x); x < static_cast<uint32_t>(hi.x); ++x) {
            const glm::vec2 p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
            const float w0 = ((b.x - p.x) * (c.y - p.y) - (b.y - p.y) * (c.x - p.x)) / area;
            const float w1 = ((c.x - p.x) * (a.y - p.y) - (c.y - p.y) * (a.x - p.x)) / area;
            const float w2 = 1.0f - w0 - w1;
            if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
            WorldVertex at{};
            at.position = v[0].position * w0 + v[1].position * w1 + v[2].position * w2;
            at.normal = v[0].normal * w0 + v[1].normal * w1 + v[2].normal * w2;
            at.tangent = v[0].tangent * w0 + v[1].tangent * w1 + v[2].tangent * w2;
            at.bitangentSign = v[0].bitangentSign;
            at.uv = v[0].uv * w0 + v[1].uv * w1 + v[2].uv * w2;
            const glm::vec2 flow = flowAt(at, atlasU, atlasV, gravity, normals);
            const size_t texel = size_t{y} * width + x;
            atlas.surface.normals[2 * texel] = flow.x;
            atlas.surface.normals[2 * texel + 1] = flow.y;
            // A texel centre on an edge two triangles share is inside both: counted once.
            atlas.coveredTexels += covered[texel] == 0;
            covered[texel] = 1;
        }
    }
}

// The box a receiver's spray collides with: its world bounds, thickened to 2 cm along
// its thinnest axis, with the affine world -> atlas UV map of its first triangle (exact
// for the planar receivers the level uses).
sims::gpu::ParticleBox boxFor(const scene::Bounds& bounds, const WorldVertex (&v)[3]) {
    sims::gpu::ParticleBox box{};
    glm::vec3 lo = bounds.min, hi = bounds.max;
    const glm::vec3 extent = hi - lo;
    const int thin = extent.x <= extent.y && extent.x <= extent.z ? 0 : (extent.y <= extent.z ? 1 : 2);
    lo[thin] -= 0.01f;
    hi[thin] += 0.01f;
    box.minX = lo.x, box.minY = lo.y, box.minZ = lo.z;
    box.maxX = hi.x, box.maxY = hi.y, box.maxZ = hi.z;
    box.surface = 0;
    // Solve uv = M p + o over the triangle's plane: the gradients of u and v along it.
    const glm::vec3 e1 = v[1].position - v[0].position, e2 = v[2].position - v[0].position;
    const glm::vec3 normal = glm::cross(e1, e2);
    const float denom = glm::dot(normal, normal);
    const auto gradientOf = [&](float f0, float f1, float f2) {
        return (glm::cross(e2, normal) * (f1 - f0) + glm::cross(normal, e1) * (f2 - f0)) / denom;
    };
    const glm::vec3 gu = gradientOf(v[0].atlasUv.x, v[1].atlasUv.x, v[2].atlasUv.x);
    const glm::vec3 gv = gradientOf(v[0].atlasUv.y, v[1].atlasUv.y, v[2].atlasUv.y);
    box.uAxisX = gu.x, box.uAxisY = gu.y, box.uAxisZ = gu.z;
    box.vAxisX = gv.x, box.vAxisY = gv.y, box.vAxisZ = gv.z;
    box.uOffset = v[0].atlasUv.x - glm::dot(gu, v[0].position);
    box.vOffset = v[0].atlasUv.y - glm::dot(gv, v[0].position);
    return box;
}

} // namespace

bool hasBloodReceivers(const scene::Scene& scene) {
    return std::any_of(scene.materials.begin(), scene.materials.end(), [](const scene::Material& m) { return m.bloodReceiver; });
}

BloodAtlas buildBloodAtlas(const scene::Scene& scene, uint32_t width, uint32_t height, glm::vec3 worldGravity) {
    BloodAtlas atlas;
    atlas.surface = sims::BloodSurface(width, height);
    std::vector<uint8_t> covered(atlas.surface.texels(), 0);
    std::vector<AtlasTriangle> triangles;
    for (size_t nodeIndex = 0; nodeIndex < scene.nodes.size(); ++nodeIndex) {
        const scene::Node& node = scene.nodes[nodeIndex];
        if (node.mesh < 0) continue;
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(node.world)));
        const auto& primitives = scene.meshes[static_cast<size_t>(node.mesh)].primitives;
        for (size_t p = 0; p < primitives.size(); ++p) {
            const scene::Primitive& primitive = primitives[p];
            if (!isReceiver(scene, primitive.material) || primitive.indices.size() < 3) continue;
            const std::string where = "node '" + node.name + "' primitive " + std::to_string(p);
            for (const scene::Vertex& vertex : primitive.vertices)
                if (!(vertex.atlasUv.x >= 0.0f && vertex.atlasUv.x <= 1.0f && vertex.atlasUv.y >= 0.0f && vertex.atlasUv.y <= 1.0f))
                    throw std::runtime_error(where + ": a blood receiver's atlas UV (TEXCOORD_1) leaves [0, 1]");
            const NormalSource normals = normalSourceOf(scene, primitive.material);
            for (size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
                const WorldVertex v[3] = {toWorld(primitive.vertices[primitive.indices[i]], node.world, normalMatrix),
                                          toWorld(primitive.vertices[primitive.indices[i + 1]], node.world, normalMatrix),
                                          toWorld(primitive.vertices[primitive.indices[i + 2]], node.world, normalMatrix)};
                if (i == 0) atlas.boxes.push_back(boxFor(scene::transformBounds(primitive.bounds, node.world), v));
                rasterizeTriangle(atlas, covered, v, worldGravity, normals, where);
                triangles.push_back({{v[0].position, v[1].position, v[2].position}, {v[0].atlasUv, v[1].atlasUv, v[2].atlasUv}});
            }
        }
    }
    const SeamSearch seams = findSeams(triangles, width, height, covered);
    atlas.surface.seams = seams.links;
    atlas.seamEdges = seams.seamEdges;
    atlas.unjoinedSeamEdges = seams.unjoinedEdges;
    // The field would refuse a table it cannot hold (a tile seamed to more than four): say so
    // here, where the scene is named.
    try {
        (void)sims::buildSeamTable(atlas.surface);
    } catch (const std::invalid_argument& error) {
        throw std::runtime_error(scene.sourcePath + ": blood receivers' seams: " + error.what());
    }
    return atlas;
}

} // namespace sw::render
