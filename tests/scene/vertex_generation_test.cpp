// Generated tangents and normals, checked on scenes built in the test.
#include "gltf_test_support.hpp"

#include "scene.hpp"
#include "vertex_generation.hpp"

#include <gtest/gtest.h>

namespace sw::scene::test {
namespace {

// A unit quad in the z = 0 plane facing +z, UVs as an upright image would map:
// u grows with x, v (which runs down the image in glTF) grows as y falls.
Json normalMappedQuad(bool mirrorU) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    const int normals = builder.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const std::vector<float> uv = mirrorU ? std::vector<float>{1, 1, 0, 1, 0, 0, 1, 0}
                                          : std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0};
    const int uvs = builder.addFloats(uv, "VEC2");
    const int indices = builder.addIndices({0, 1, 2, 0, 2, 3});
    Json& document = builder.document();
    document["images"] = Json::array({Json{{"uri", dataUri("image/png", encodePng(1, 1, 4, {128, 128, 255, 255}))}}});
    document["textures"] = Json::array({Json{{"source", 0}}});
    document["materials"] = Json::array({Json{{"normalTexture", {{"index", 0}, {"scale", 0.5}}}}});
    const int mesh = builder.addMesh(Json{{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", uvs}}, indices, 4, 0);
    builder.addNode(Json{{"mesh", mesh}});
    return builder.finish();
}

TEST(TangentGeneration, NormalMappedQuadTangentFollowsU) {
    TempDir dir;
    writeJson(dir.file("quad.gltf"), normalMappedQuad(false));
    const Scene scene = loadGltf(dir.file("quad.gltf").string());
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].normalTexture, 0);
    EXPECT_FLOAT_EQ(scene.materials[0].normalScale, 0.5f);
    const Primitive& quad = scene.meshes.at(0).primitives.at(0);
    ASSERT_EQ(quad.vertices.size(), 4u);
    for (const Vertex& vertex : quad.vertices) {
        EXPECT_NEAR(vertex.tangent.x, 1.0f, 1e-5f); // +U is +x
        EXPECT_NEAR(vertex.tangent.y, 0.0f, 1e-5f);
        EXPECT_NEAR(vertex.tangent.z, 0.0f, 1e-5f);
        // cross(n, t) * w = +y, the image's up: the normal map's +Y.
        EXPECT_EQ(vertex.tangent.w, 1.0f);
    }
}

TEST(TangentGeneration, MirroredUFlipsHandedness) {
    TempDir dir;
    writeJson(dir.file("quad.gltf"), normalMappedQuad(true));
    const Scene scene = loadGltf(dir.file("quad.gltf").string());
    for (const Vertex& vertex : scene.meshes.at(0).primitives.at(0).vertices) {
        EXPECT_NEAR(vertex.tangent.x, -1.0f, 1e-5f); // +U now runs along -x
        EXPECT_EQ(vertex.tangent.w, -1.0f);          // but the bitangent still points up
    }
}

TEST(TangentGeneration, OrthonormalisedAgainstTiltedNormals) {
    Primitive primitive;
    primitive.vertices.resize(3);
    primitive.vertices[0].position = {0, 0, 0};
    primitive.vertices[1].position = {1, 0, 0};
    primitive.vertices[2].position = {0, 1, 0};
    primitive.vertices[0].uv = {0, 1};
    primitive.vertices[1].uv = {1, 1};
    primitive.vertices[2].uv = {0, 0};
    for (Vertex& vertex : primitive.vertices) vertex.normal = glm::normalize(glm::vec3(0.3f, 0.0f, 1.0f));
    primitive.indices = {0, 1, 2};
    detail::generateTangents(primitive, true);
    for (const Vertex& vertex : primitive.vertices) {
        EXPECT_NEAR(glm::dot(glm::vec3(vertex.tangent), vertex.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::vec3(vertex.tangent)), 1.0f, 1e-5f);
        EXPECT_GT(vertex.tangent.x, 0.9f);
    }
}

TEST(TangentGeneration, WithoutUvsFallsBackToAPerpendicular) {
    const Scene scene = loadGltf(samplePath("Box.gltf").string()); // no TEXCOORD_0
    for (const Vertex& vertex : scene.meshes[0].primitives[0].vertices) {
        EXPECT_NEAR(glm::dot(glm::vec3(vertex.tangent), vertex.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::vec3(vertex.tangent)), 1.0f, 1e-5f);
        EXPECT_EQ(vertex.tangent.w, 1.0f);
    }
}

TEST(NormalGeneration, MissingNormalsBecomeFlat) {
    const Scene scene = loadGltf(samplePath("Triangle.gltf").string()); // POSITION only, counter-clockwise in xy
    for (const Vertex& vertex : scene.meshes[0].primitives[0].vertices) {
        EXPECT_NEAR(vertex.normal.z, 1.0f, 1e-6f);
    }
}

TEST(NormalGeneration, SmoothNormalsAverageFaces) {
    // Two triangles folded 90 degrees along the x axis share the edge vertices.
    Primitive primitive;
    primitive.vertices.resize(4);
    primitive.vertices[0].position = {0, 0, 0};
    primitive.vertices[1].position = {1, 0, 0};
    primitive.vertices[2].position = {0, 1, 0};  // face in z = 0, normal +z
    primitive.vertices[3].position = {0, 0, -1}; // face in y = 0, normal +y
    primitive.indices = {0, 1, 2, 0, 1, 3};
    detail::generateSmoothNormals(primitive);
    const glm::vec3 shared = primitive.vertices[0].normal;
    EXPECT_NEAR(shared.y, shared.z, 1e-6f);
    EXPECT_NEAR(glm::length(shared), 1.0f, 1e-6f);
    EXPECT_NEAR(primitive.vertices[2].normal.z, 1.0f, 1e-6f);
    EXPECT_NEAR(primitive.vertices[3].normal.y, 1.0f, 1e-6f);
}

} // namespace
} // namespace sw::scene::test
