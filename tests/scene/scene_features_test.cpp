// Parts of glTF the samples do not exercise: cameras, lights, extras, sparse
// accessors, strips and fans, normalized UVs, image formats, material extras.
#include "gltf_test_support.hpp"

#include "scene.hpp"

#include <gtest/gtest.h>

namespace sw::scene::test {
namespace {

// One triangle; callers add to the document before finishing.
struct TriangleBuilder {
    GltfBuilder builder;
    int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
};

TEST(SceneFeatures, CamerasLightsAndExtras) {
    TriangleBuilder t;
    const int mesh = t.builder.addMesh(Json{{"POSITION", t.positions}});
    Json& document = t.builder.document();
    document["cameras"] = Json::array(
        {Json{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.01}, {"aspectRatio", 1.5}}}},
         Json{{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 3}, {"znear", 0}, {"zfar", 10}}}}});
    document["extensionsUsed"] = {"KHR_lights_punctual"};
    document["extensions"]["KHR_lights_punctual"]["lights"] = Json::array(
        {Json{{"type", "spot"}, {"color", {1, 0.5, 0}}, {"intensity", 3}, {"spot", {{"outerConeAngle", 0.5}}}},
         Json{{"type", "point"}, {"range", 7}}});
    t.builder.addNode(Json{{"mesh", mesh}, {"children", {1, 2}}, {"extras", {{"tag", "hero"}, {"ids", {1, 2.5, true}}}}});
    t.builder.addNode(Json{{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    t.builder.addNode(Json{{"camera", 1}, {"translation", {0, 0, 5}}});
    const Scene scene = loadDocument(t.builder.finish());

    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_TRUE(scene.cameras[0].perspective);
    EXPECT_FLOAT_EQ(scene.cameras[0].yfov, 0.5f);
    EXPECT_FLOAT_EQ(scene.cameras[0].aspectRatio, 1.5f);
    EXPECT_EQ(scene.cameras[0].zfar, 0.0f); // infinite
    EXPECT_FALSE(scene.cameras[1].perspective);
    EXPECT_FLOAT_EQ(scene.cameras[1].ymag, 3.0f);
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].type, LightType::Spot);
    EXPECT_FLOAT_EQ(scene.lights[0].color.y, 0.5f);
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 3.0f);
    EXPECT_FLOAT_EQ(scene.lights[0].outerConeAngle, 0.5f);
    EXPECT_EQ(scene.lights[1].type, LightType::Point);
    EXPECT_FLOAT_EQ(scene.lights[1].range, 7.0f);
    EXPECT_EQ(scene.nodes[1].light, 1);
    EXPECT_EQ(scene.nodes[0].light, -1);
    EXPECT_EQ(scene.nodes[0].extrasJson, R"({"ids":[1,2.5,true],"tag":"hero"})");
    EXPECT_EQ(scene.firstCameraNode(), std::optional<int>(2));
    EXPECT_NEAR(scene.nodes[2].world[3].z, 5.0f, 1e-6f);
}

TEST(SceneFeatures, NoScenesMeansAllRootNodes) {
    TriangleBuilder t;
    const int mesh = t.builder.addMesh(Json{{"POSITION", t.positions}});
    t.builder.addNode(Json{{"mesh", mesh}, {"children", {2}}});
    t.builder.addNode(Json{{"mesh", mesh}, {"translation", {10, 0, 0}}});
    t.builder.addNode(Json{{"translation", {0, 3, 0}}});
    Json document = t.builder.finish();
    document.erase("scenes");
    document.erase("scene");
    const Scene scene = loadDocument(document);
    EXPECT_EQ(scene.roots, (std::vector<int>{0, 1}));
    const Bounds bounds = scene.worldBounds();
    EXPECT_FLOAT_EQ(bounds.max.x, 11.0f);
}

TEST(SceneFeatures, StripAndFanBecomeTriangleLists) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}, "VEC3");
    const int normals = builder.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int strip = builder.addMesh(Json{{"POSITION", positions}, {"NORMAL", normals}}, -1, 5);
    const int fan = builder.addMesh(Json{{"POSITION", positions}, {"NORMAL", normals}}, -1, 6);
    const int lines = builder.addMesh(Json{{"POSITION", positions}}, -1, 1);
    builder.addNode(Json{{"mesh", strip}});
    builder.addNode(Json{{"mesh", fan}});
    builder.addNode(Json{{"mesh", lines}});
    const Scene scene = loadDocument(builder.finish());
    EXPECT_EQ(scene.meshes[0].primitives[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    EXPECT_EQ(scene.meshes[1].primitives[0].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    EXPECT_TRUE(scene.meshes[2].primitives.empty()); // lines are skipped, not an error
}

TEST(SceneFeatures, IndexWidths) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const uint8_t bytes[] = {2, 1, 0};
    const uint32_t words[] = {0, 2, 1};
    const int byteIndices = builder.addAccessor(builder.addView(bytes, sizeof(bytes)), 5121, 3, "SCALAR");
    const int wordIndices = builder.addAccessor(builder.addView(words, sizeof(words)), 5125, 3, "SCALAR");
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}}, byteIndices)}});
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}}, wordIndices)}});
    const Scene scene = loadDocument(builder.finish());
    // No normals: flat normals un-index, so compare the positions at the corners.
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[0].position, glm::vec3(0, 1, 0));
    EXPECT_EQ(scene.meshes[1].primitives[0].vertices[1].position, glm::vec3(0, 1, 0));
}

TEST(SceneFeatures, NormalizedUnsignedUvs) {
    TriangleBuilder t;
    const uint16_t uv16[] = {0, 0, 65535, 0, 0, 32768};
    const int uvs = t.builder.addAccessor(t.builder.addView(uv16, sizeof(uv16)), 5123, 3, "VEC2", true);
    const int mesh = t.builder.addMesh(Json{{"POSITION", t.positions}, {"TEXCOORD_0", uvs}});
    t.builder.addNode(Json{{"mesh", mesh}});
    const Scene scene = loadDocument(t.builder.finish());
    const auto& vertices = scene.meshes[0].primitives[0].vertices;
    EXPECT_FLOAT_EQ(vertices[1].uv.x, 1.0f);
    EXPECT_NEAR(vertices[2].uv.y, 0.5f, 1e-4f);
}

TEST(SceneFeatures, TheBloodAtlasUvIsTexcoord1OrElseTexcoord0) {
    TriangleBuilder t;
    const float uv0[] = {0, 0, 4, 0, 0, 4};
    const float uv1[] = {0.5f, 0.25f, 0.75f, 0.25f, 0.5f, 0.5f};
    const int first = t.builder.addAccessor(t.builder.addView(uv0, sizeof(uv0)), 5126, 3, "VEC2");
    const int second = t.builder.addAccessor(t.builder.addView(uv1, sizeof(uv1)), 5126, 3, "VEC2");
    t.builder.document()["materials"] = Json::array({Json{{"extras", {{"blood", true}}}}});
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}, {"TEXCOORD_0", first}, {"TEXCOORD_1", second}}, -1, 4, 0)}});
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}, {"TEXCOORD_0", first}})}});
    const Scene scene = loadDocument(t.builder.finish());
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[1].atlasUv, glm::vec2(0.75f, 0.25f));
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[1].uv, glm::vec2(4.0f, 0.0f));
    EXPECT_EQ(scene.meshes[1].primitives[0].vertices[2].atlasUv, glm::vec2(0.0f, 4.0f)) << "one set: the atlas uses it";
    EXPECT_TRUE(scene.materials[0].bloodReceiver);
}

TEST(SceneFeatures, ABloodFlagBlenderWroteBackAsOneStillCounts) {
    TriangleBuilder t;
    t.builder.document()["materials"] = Json::array({Json{{"extras", {{"blood", 1}}}}, Json{{"extras", {{"blood", 0}}}}});
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}}, -1, 4, 0)}});
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}}, -1, 4, 1)}});
    const Scene scene = loadDocument(t.builder.finish());
    EXPECT_TRUE(scene.materials[0].bloodReceiver);
    EXPECT_FALSE(scene.materials[1].bloodReceiver);
}

TEST(SceneFeatures, UnnormalizedIntegerUvsAreRejected) {
    TriangleBuilder t;
    const uint16_t uv16[] = {0, 0, 1, 0, 0, 1};
    const int uvs = t.builder.addAccessor(t.builder.addView(uv16, sizeof(uv16)), 5123, 3, "VEC2", false);
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}, {"TEXCOORD_0", uvs}})}});
    EXPECT_THROW(loadDocument(t.builder.finish()), LoadError);
}

TEST(SceneFeatures, SparseAccessorOverridesBase) {
    TriangleBuilder t;
    const uint16_t sparseIndex[] = {1};
    const float sparseValue[] = {5, 6, 7};
    const int indexView = t.builder.addView(sparseIndex, sizeof(sparseIndex));
    const int valueView = t.builder.addView(sparseValue, sizeof(sparseValue));
    Json& accessor = t.builder.document()["accessors"][t.positions];
    accessor["sparse"] = {{"count", 1},
                          {"indices", {{"bufferView", indexView}, {"componentType", 5123}}},
                          {"values", {{"bufferView", valueView}}}};
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}})}});
    const Scene scene = loadDocument(t.builder.finish());
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[1].position, glm::vec3(5, 6, 7));
    EXPECT_EQ(scene.meshes[0].primitives[0].bounds.max, glm::vec3(5, 6, 7));
}

TEST(SceneFeatures, SparseIndexOutOfRangeIsRejected) {
    TriangleBuilder t;
    const uint16_t sparseIndex[] = {9};
    const float sparseValue[] = {5, 6, 7};
    const int indexView = t.builder.addView(sparseIndex, sizeof(sparseIndex));
    const int valueView = t.builder.addView(sparseValue, sizeof(sparseValue));
    t.builder.document()["accessors"][t.positions]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", indexView}, {"componentType", 5123}}},
        {"values", {{"bufferView", valueView}}}};
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}})}});
    try {
        loadDocument(t.builder.finish());
        FAIL() << "loaded";
    } catch (const LoadError& error) {
        EXPECT_NE(std::string(error.what()).find("accessors[0].sparse.indices"), std::string::npos) << error.what();
    }
}

TEST(SceneFeatures, ImagesOfEveryChannelCountBecomeRgba8) {
    TriangleBuilder t;
    Json& document = t.builder.document();
    document["images"] = Json::array({Json{{"uri", dataUri("image/png", encodePng(2, 1, 1, {10, 200}))}},
                                      Json{{"uri", dataUri("image/png", encodePng(1, 1, 2, {30, 40}))}},
                                      Json{{"uri", dataUri("image/png", encodePng(1, 1, 3, {1, 2, 3}))}}});
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}})}});
    const Scene scene = loadDocument(t.builder.finish());
    ASSERT_EQ(scene.images.size(), 3u);
    EXPECT_EQ(scene.images[0].rgba8, (Bytes{10, 10, 10, 255, 200, 200, 200, 255}));
    EXPECT_EQ(scene.images[1].rgba8, (Bytes{30, 30, 30, 40}));
    EXPECT_EQ(scene.images[2].rgba8, (Bytes{1, 2, 3, 255}));
}

TEST(SceneFeatures, MaterialExtrasAndDerivedBlinnPhong) {
    TriangleBuilder t;
    Json& document = t.builder.document();
    document["materials"] = Json::array(
        {Json{{"extras", {{"specularStrength", 0.25}, {"shininess", 64}}}, {"alphaMode", "MASK"}, {"alphaCutoff", 0.3},
              {"doubleSided", true}, {"emissiveFactor", {1, 0.5, 0.25}},
              {"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.2, 0.3, 0.4}}}}},
         Json{{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}, {"alphaMode", "BLEND"},
              {"extras", {{"shading", "ramp"}}}}});
    t.builder.addNode(Json{{"mesh", t.builder.addMesh(Json{{"POSITION", t.positions}}, -1, 4, 1)}});
    const Scene scene = loadDocument(t.builder.finish());
    ASSERT_EQ(scene.materials.size(), 2u);
    const Material& fromExtras = scene.materials[0];
    EXPECT_FLOAT_EQ(fromExtras.specularStrength, 0.25f);
    EXPECT_FLOAT_EQ(fromExtras.shininess, 64.0f);
    EXPECT_EQ(fromExtras.alphaMode, AlphaMode::Mask);
    EXPECT_EQ(fromExtras.shading, Shading::Standard);
    EXPECT_FLOAT_EQ(fromExtras.alphaCutoff, 0.3f);
    EXPECT_TRUE(fromExtras.doubleSided);
    EXPECT_FLOAT_EQ(fromExtras.emissiveFactor.z, 0.25f);
    EXPECT_FLOAT_EQ(fromExtras.baseColorFactor.w, 0.4f);
    const Material& derived = scene.materials[1];
    EXPECT_EQ(derived.alphaMode, AlphaMode::Blend);
    EXPECT_EQ(derived.shading, Shading::Ramp) << "extras.shading = \"ramp\"";
    // roughness 0.5: alpha 0.25, shininess 2 / 0.0625 - 2 = 30; dielectric: 0.04 * (1 - 0.375).
    EXPECT_NEAR(derived.shininess, 30.0f, 1e-3f);
    EXPECT_NEAR(derived.specularStrength, 0.025f, 1e-5f);
    EXPECT_EQ(scene.meshes[0].primitives[0].material, 1);
}

} // namespace
} // namespace sw::scene::test
