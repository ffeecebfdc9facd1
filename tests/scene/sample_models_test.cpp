// Every Khronos sample in shared/assets/gltf-samples loads with the counts and
// bounds the files declare.
#include "gltf_test_support.hpp"

#include "scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sw::scene::test {
namespace {

struct PrimitiveCounts {
    std::size_t vertices;
    std::size_t indices;
};

struct SampleExpectation {
    const char* file;
    std::size_t nodes;
    std::size_t roots;
    std::vector<std::vector<PrimitiveCounts>> meshes; // per mesh, per primitive
    std::size_t materials;
    std::size_t textures;
    glm::vec3 boundsMin;
    glm::vec3 boundsMax;
};

// Vertex counts: as the files declare, except where NORMAL is missing: the loader
// then computes flat normals (glTF 2.0 §3.7.2.1) and un-indexes, one vertex per corner.
const std::vector<SampleExpectation>& expectations() {
    static const std::vector<SampleExpectation> all = {
        {"Box.gltf", 2, 1, {{{24, 36}}}, 1, 0, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}},
        {"BoxTextured.gltf", 3, 1, {{{24, 36}}}, 1, 1, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}},
        {"BoxAnimated.gltf", 4, 2, {{{96, 186}}, {{224, 576}}}, 2, 0, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}},
        // The root's matrix turns local (x, y, z) into world (x, z, -y).
        {"RiggedSimple.gltf", 5, 1, {{{96, 564}}}, 1, 0, {-1.0f, -4.575077f, -1.0f}, {1.0f, 4.575077f, 1.0f}},
        {"SimpleSkin.gltf", 3, 2, {{{24, 24}}}, 0, 0, {-0.5f, 0.0f, 0.0f}, {0.5f, 2.0f, 0.0f}},
        // One mesh instanced twice, the second moved by +1 in x.
        {"SimpleMeshes.gltf", 2, 2, {{{3, 3}}}, 0, 0, {0.0f, 0.0f, 0.0f}, {2.0f, 1.0f, 0.0f}},
        {"Triangle.gltf", 1, 1, {{{3, 3}}}, 0, 0, {0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}},
    };
    return all;
}

class SampleModel : public ::testing::TestWithParam<SampleExpectation> {};

void expectNear(glm::vec3 actual, glm::vec3 expected, const char* what) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-4f) << what << " component " << i;
}

TEST_P(SampleModel, LoadsWithExpectedCounts) {
    const SampleExpectation& expected = GetParam();
    const Scene scene = loadGltf(samplePath(expected.file).string());

    EXPECT_EQ(scene.nodes.size(), expected.nodes);
    EXPECT_EQ(scene.roots.size(), expected.roots);
    EXPECT_EQ(scene.materials.size(), expected.materials);
    EXPECT_EQ(scene.textures.size(), expected.textures);
    ASSERT_EQ(scene.meshes.size(), expected.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        ASSERT_EQ(scene.meshes[m].primitives.size(), expected.meshes[m].size()) << "mesh " << m;
        for (std::size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
            const Primitive& primitive = scene.meshes[m].primitives[p];
            EXPECT_EQ(primitive.vertices.size(), expected.meshes[m][p].vertices) << "mesh " << m;
            EXPECT_EQ(primitive.indices.size(), expected.meshes[m][p].indices) << "mesh " << m;
            EXPECT_EQ(primitive.indices.size() % 3, 0u);
            for (uint32_t index : primitive.indices) ASSERT_LT(index, primitive.vertices.size());
            for (const Vertex& vertex : primitive.vertices) {
                EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-3f);
                EXPECT_NEAR(glm::length(glm::vec3(vertex.tangent)), 1.0f, 1e-3f);
                EXPECT_NEAR(glm::dot(vertex.normal, glm::vec3(vertex.tangent)), 0.0f, 1e-3f);
                EXPECT_EQ(std::fabs(vertex.tangent.w), 1.0f);
            }
        }
    }
    const Bounds bounds = scene.worldBounds();
    expectNear(bounds.min, expected.boundsMin, "bounds.min");
    expectNear(bounds.max, expected.boundsMax, "bounds.max");
    EXPECT_FALSE(scene.firstCameraNode().has_value());
    EXPECT_EQ(scene.sourcePath, samplePath(expected.file).string());
}

INSTANTIATE_TEST_SUITE_P(Samples, SampleModel, ::testing::ValuesIn(expectations()),
                         [](const ::testing::TestParamInfo<SampleExpectation>& param) {
                             std::string name = param.param.file;
                             return name.substr(0, name.find('.'));
                         });

TEST(SampleModels, BoxTexturedImageAndSampler) {
    const Scene scene = loadGltf(samplePath("BoxTextured.gltf").string());
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.images[0].width, 211u);
    EXPECT_EQ(scene.images[0].height, 211u);
    EXPECT_EQ(scene.images[0].rgba8.size(), 211u * 211u * 4u);
    ASSERT_EQ(scene.samplers.size(), 1u);
    // magFilter LINEAR, minFilter NEAREST_MIPMAP_LINEAR, REPEAT both ways.
    EXPECT_EQ(scene.samplers[0].magFilter, Filter::Linear);
    EXPECT_EQ(scene.samplers[0].minFilter, Filter::Nearest);
    EXPECT_EQ(scene.samplers[0].mipFilter, Filter::Linear);
    EXPECT_TRUE(scene.samplers[0].useMipmaps);
    EXPECT_EQ(scene.samplers[0].wrapU, Wrap::Repeat);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].image, 0);
    EXPECT_EQ(scene.textures[0].sampler, 0);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].baseColorTexture, 0);
    EXPECT_EQ(scene.meshes[0].primitives[0].material, 0);
    // UVs made it through: the file's TEXCOORD_0 spans [0,6] x [0,1].
    float maxU = 0.0f;
    for (const Vertex& vertex : scene.meshes[0].primitives[0].vertices) maxU = std::max(maxU, vertex.uv.x);
    EXPECT_NEAR(maxU, 6.0f, 1e-5f);
}

TEST(SampleModels, BoxHierarchyAndWorldMatrices) {
    const Scene scene = loadGltf(samplePath("Box.gltf").string());
    ASSERT_EQ(scene.roots, std::vector<int>{0});
    EXPECT_EQ(scene.nodes[0].children, std::vector<int>{1});
    EXPECT_EQ(scene.nodes[1].parent, 0);
    EXPECT_EQ(scene.nodes[1].mesh, 0);
    // Node 0 turns +y into -z: node 1 inherits it.
    const glm::vec4 up = scene.nodes[1].world * glm::vec4(0, 1, 0, 0);
    EXPECT_NEAR(up.z, -1.0f, 1e-6f);
    EXPECT_EQ(scene.nodes[0].extrasJson, "");
}

} // namespace
} // namespace sw::scene::test
