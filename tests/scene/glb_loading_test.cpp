// .glb files written from the samples load exactly like the .gltf they came from.
#include "gltf_test_support.hpp"

#include "scene.hpp"

#include <gtest/gtest.h>

namespace sw::scene::test {
namespace {

class GlbFromSample : public ::testing::TestWithParam<std::string> {};

void expectSameScene(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
        for (std::size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
            const Primitive& pa = a.meshes[m].primitives[p];
            const Primitive& pb = b.meshes[m].primitives[p];
            EXPECT_EQ(pa.indices, pb.indices);
            ASSERT_EQ(pa.vertices.size(), pb.vertices.size());
            for (std::size_t v = 0; v < pa.vertices.size(); ++v) {
                EXPECT_EQ(pa.vertices[v].position, pb.vertices[v].position);
                EXPECT_EQ(pa.vertices[v].uv, pb.vertices[v].uv);
            }
        }
    }
    EXPECT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(a.roots, b.roots);
    ASSERT_EQ(a.images.size(), b.images.size());
    for (std::size_t i = 0; i < a.images.size(); ++i) EXPECT_EQ(a.images[i].rgba8, b.images[i].rgba8);
}

TEST_P(GlbFromSample, LoadsLikeTheGltf) {
    TempDir dir;
    const auto gltfPath = samplePath(GetParam());
    const auto glbPath = dir.file("model.glb");
    writeBytes(glbPath, makeGlb(readJson(gltfPath)));
    const Scene fromGltf = loadGltf(gltfPath.string());
    const Scene fromGlb = loadGltf(glbPath.string());
    expectSameScene(fromGltf, fromGlb);
}

INSTANTIATE_TEST_SUITE_P(Samples, GlbFromSample,
                         ::testing::Values("Box.gltf", "BoxTextured.gltf", "BoxAnimated.gltf", "RiggedSimple.gltf",
                                           "SimpleSkin.gltf", "SimpleMeshes.gltf", "Triangle.gltf"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             return param.param.substr(0, param.param.find('.'));
                         });

// The kind of file is decided by its first bytes, not by its name.
TEST(GlbDetection, ByMagicNotExtension) {
    TempDir dir;
    const auto disguisedGlb = dir.file("model.gltf");
    writeBytes(disguisedGlb, makeGlb(readJson(samplePath("Box.gltf"))));
    EXPECT_EQ(loadGltf(disguisedGlb.string()).meshes.size(), 1u);
}

TEST(GlbDetection, ImageInBufferView) {
    // BoxTextured with its PNG moved from a data URI into the BIN chunk.
    Json document = readJson(samplePath("BoxTextured.gltf"));
    Bytes bin = dataUriBytes(document["buffers"][0]["uri"].get<std::string>());
    const Bytes png = dataUriBytes(document["images"][0]["uri"].get<std::string>());
    while (bin.size() % 4) bin.push_back(0);
    document["bufferViews"].push_back(Json{{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", png.size()}});
    bin.insert(bin.end(), png.begin(), png.end());
    document["images"][0] = Json{{"bufferView", document["bufferViews"].size() - 1}, {"mimeType", "image/png"}};
    document["buffers"][0].erase("uri");
    document["buffers"][0]["byteLength"] = bin.size();
    TempDir dir;
    writeBytes(dir.file("textured.glb"), glbContainer(document.dump(), bin));
    const Scene scene = loadGltf(dir.file("textured.glb").string());
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.images[0].width, 211u);
}

TEST(ExternalFiles, BufferAndImageBesideTheGltf) {
    TempDir dir;
    Json document = readJson(samplePath("BoxTextured.gltf"));
    writeBytes(dir.file("box.bin"), dataUriBytes(document["buffers"][0]["uri"].get<std::string>()));
    writeBytes(dir.file("box texture.png"), dataUriBytes(document["images"][0]["uri"].get<std::string>()));
    document["buffers"][0]["uri"] = "box.bin";
    document["images"][0]["uri"] = "box%20texture.png"; // URIs are percent-encoded
    writeJson(dir.file("box.gltf"), document);
    const Scene scene = loadGltf(dir.file("box.gltf").string());
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.images[0].width, 211u);
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices.size(), 24u);
}

} // namespace
} // namespace sw::scene::test
