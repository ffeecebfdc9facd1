// glTF as exporters and optimisers write it: KHR_mesh_quantization, EXT_meshopt_compression,
// KHR_texture_transform, KHR_materials_emissive_strength, extensionsRequired, and the
// output of the real gltfpack run on the samples and the level.
#include "gltf_test_support.hpp"

#include "json_patches.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>

namespace sw::scene::test {
namespace {

// One triangle as gltfpack quantizes it: unnormalized unsigned short positions scaled back
// by the node, normalized byte normals, normalized unsigned short UVs.
Json quantizedTriangle(bool declared) {
    GltfBuilder builder;
    const uint16_t positions[] = {0, 0, 0, 1000, 0, 0, 0, 1000, 0, 0}; // 3 x VEC3, padded to 4 bytes
    const int8_t normals[] = {0, 0, 127, 0, 0, 0, 127, 0, 3, 4, 120, 0}; // VEC3 at a 4-byte stride
    const uint16_t uvs[] = {0, 0, 65535, 0, 0, 65535};
    const int position = builder.addAccessor(builder.addView(positions, 18), 5123, 3, "VEC3");
    builder.document()["accessors"][position]["min"] = {0, 0, 0};
    builder.document()["accessors"][position]["max"] = {1000, 1000, 0};
    const int normal = builder.addAccessor(builder.addView(normals, sizeof(normals), 4), 5120, 3, "VEC3", true);
    const int uv = builder.addAccessor(builder.addView(uvs, sizeof(uvs)), 5123, 3, "VEC2", true);
    const int mesh = builder.addMesh(Json{{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}});
    builder.addNode(Json{{"mesh", mesh}, {"scale", {0.002, 0.002, 0.002}}});
    Json document = builder.finish();
    if (declared) declare(document, "KHR_mesh_quantization", true);
    return document;
}

TEST(MeshQuantization, IntegerAttributesAreDequantizedWhereTheFileDeclaresIt) {
    const Scene scene = loadDocument(quantizedTriangle(true));
    const auto& vertices = scene.meshes.at(0).primitives.at(0).vertices;
    EXPECT_EQ(vertices[1].position, glm::vec3(1000, 0, 0)) << "unnormalized: the node's scale dequantizes";
    EXPECT_NEAR(scene.worldBounds().max.x, 2.0f, 1e-5f);
    EXPECT_EQ(vertices[0].normal, glm::vec3(0, 0, 1));
    EXPECT_NEAR(glm::length(vertices[2].normal), 1.0f, 1e-6f) << "integer directions are made unit length";
    EXPECT_NEAR(vertices[2].normal.x, 3.0f / std::sqrt(9.0f + 16.0f + 14400.0f), 1e-6f);
    EXPECT_EQ(vertices[1].uv, glm::vec2(1, 0));
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(MeshQuantization, WithoutTheExtensionIntegerPositionsAreRefusedNamingIt) {
    const std::string error = loadErrorOf(quantizedTriangle(false));
    EXPECT_NE(error.find("accessors[0]: componentType 5123 is not allowed for meshes[0].primitives[0].attributes.POSITION "
                         "unless the file declares KHR_mesh_quantization"),
              std::string::npos)
        << error;
}

TEST(Extensions, ARequiredExtensionThatIsNotDecodedIsRefusedByName) {
    Json unknown = quantizedTriangle(true);
    declare(unknown, "EXT_made_up", true);
    EXPECT_NE(loadErrorOf(unknown).find("extensionsRequired[1]: EXT_made_up is required and not known here"),
              std::string::npos)
        << loadErrorOf(unknown);
    Json instanced = quantizedTriangle(true);
    declare(instanced, "EXT_mesh_gpu_instancing", true);
    EXPECT_NE(loadErrorOf(instanced).find("EXT_mesh_gpu_instancing is required and not supported: no instancing"),
              std::string::npos)
        << loadErrorOf(instanced);
    Json basis = quantizedTriangle(true);
    declare(basis, "KHR_texture_basisu", true);
    EXPECT_NE(loadErrorOf(basis).find("KHR_texture_basisu is required and only ignored here"), std::string::npos)
        << loadErrorOf(basis);
}

TEST(Extensions, AnUnknownUsedExtensionIsAWarningAndAKnownIgnoredOneIsNot) {
    Json document = quantizedTriangle(true);
    declare(document, "EXT_made_up", false);
    declare(document, "KHR_materials_specular", false);
    const Scene scene = loadDocument(document);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("scene.gltf: extensionsUsed[1]: EXT_made_up is not known here; ignored"),
              std::string::npos)
        << scene.warnings[0];
}

TEST(TextureTransform, TheSpecsExampleMapsTheUvsOntoTheLowerLeftQuadrantTurned) {
    TexturedTriangle t;
    const Json transform{{"offset", {0, 1}}, {"rotation", 1.57079632679}, {"scale", {0.5, 0.5}}};
    t.builder.document()["materials"] = Json::array(
        {Json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", transform}}}}}}}}});
    Json document = t.builder.finish();
    declare(document, "KHR_texture_transform", false);
    const Scene scene = loadDocument(document);
    const auto& vertices = scene.meshes[0].primitives[0].vertices;
    // The extension's README: "only the lower left quadrant of the source image, rotated clockwise 90°".
    EXPECT_NEAR(glm::distance(vertices[0].uv, glm::vec2(0.0f, 1.0f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(vertices[1].uv, glm::vec2(0.0f, 0.5f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(vertices[2].uv, glm::vec2(0.5f, 1.0f)), 0.0f, 1e-6f);
    EXPECT_EQ(vertices[1].atlasUv, glm::vec2(1, 0)) << "the blood atlas keeps the file's UVs";
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(TextureTransform, ATextureWhoseTransformDiffersIsDrawnWithTheBaseColoursAndSaysSo) {
    TexturedTriangle t;
    const Json half{{"KHR_texture_transform", {{"scale", {0.5, 0.5}}}}};
    t.builder.document()["materials"] = Json::array(
        {Json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions", half}}}}},
              {"normalTexture", {{"index", 0}}}}});
    const Scene scene = loadDocument(t.builder.finish());
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[1].uv, glm::vec2(0.5f, 0.0f));
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("materials[0].normalTexture: KHR_texture_transform differs from "
                                     "pbrMetallicRoughness.baseColorTexture's"),
              std::string::npos)
        << scene.warnings[0];
}

TEST(EmissiveStrength, MultipliesTheEmissiveFactorAndRefusesANegativeOne) {
    TexturedTriangle t;
    t.builder.document()["materials"] = Json::array(
        {Json{{"emissiveFactor", {1, 0.5, 0}}, {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}}});
    EXPECT_EQ(loadDocument(t.builder.finish()).materials[0].emissiveFactor, glm::vec3(4, 2, 0));
    t.builder.document()["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = -1;
    EXPECT_NE(loadErrorOf(t.builder.finish()).find("materials[0].extensions.KHR_materials_emissive_strength"),
              std::string::npos);
}

// A triangle whose positions and indices are meshopt-compressed in buffer 0 and decoded
// into buffer 1, a fallback without a uri, as gltfpack -cc writes it.
Json meshoptTriangle() {
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const unsigned int indices[] = {0, 1, 2};
    Bytes compressed(meshopt_encodeVertexBufferBound(3, 12) + meshopt_encodeIndexBufferBound(3, 3));
    const std::size_t vertexBytes = meshopt_encodeVertexBuffer(compressed.data(), compressed.size(), positions, 3, 12);
    const std::size_t indexBytes = meshopt_encodeIndexBuffer(compressed.data() + vertexBytes,
                                                             compressed.size() - vertexBytes, indices, 3);
    compressed.resize(vertexBytes + indexBytes);
    auto meshopt = [](std::size_t offset, std::size_t length, int stride, const char* mode) {
        return Json{{"EXT_meshopt_compression",
                     {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"byteStride", stride},
                      {"count", 3}, {"mode", mode}}}};
    };
    Json document{{"asset", {{"version", "2.0"}}}};
    document["buffers"] = Json::array(
        {Json{{"byteLength", compressed.size()}, {"uri", dataUri("application/octet-stream", compressed)}},
         Json{{"byteLength", 44}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}});
    document["bufferViews"] = Json::array(
        {Json{{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 36}, {"byteStride", 12},
              {"extensions", meshopt(0, vertexBytes, 12, "ATTRIBUTES")}},
         Json{{"buffer", 1}, {"byteOffset", 36}, {"byteLength", 6}, {"extensions", meshopt(vertexBytes, indexBytes, 2, "TRIANGLES")}}});
    document["accessors"] = Json::array(
        {Json{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
         Json{{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}});
    document["meshes"] = Json::array({Json{{"primitives", Json::array({Json{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}})}}});
    document["nodes"] = Json::array({Json{{"mesh", 0}}});
    declare(document, "EXT_meshopt_compression", true);
    return document;
}

class MeshoptFile : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshoptFile, CompressedViewsAreDecodedIntoTheirFallbackBuffer) {
    const Scene scene = loadDocument(meshoptTriangle(), GetParam());
    const auto& primitive = scene.meshes.at(0).primitives.at(0);
    ASSERT_EQ(primitive.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(primitive.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(primitive.vertices[2].position, glm::vec3(0, 1, 0));
}

TEST_P(MeshoptFile, DamagedOrMisdeclaredDataIsRefusedNamingTheView) {
    const std::string view = "bufferViews[0].extensions.EXT_meshopt_compression: ";
    Json damaged = meshoptTriangle();
    damaged["buffers"][0]["uri"] = dataUri("application/octet-stream", Bytes(dataUriBytes(damaged["buffers"][0]["uri"]).size(), 0xFF));
    EXPECT_NE(loadErrorOf(damaged, GetParam()).find(view + "ATTRIBUTES data is damaged"), std::string::npos)
        << loadErrorOf(damaged, GetParam());
    Json stride = meshoptTriangle();
    stride["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteStride"] = 6;
    EXPECT_NE(loadErrorOf(stride, GetParam()).find(view + "ATTRIBUTES needs a byteStride of 4 to 256"), std::string::npos)
        << loadErrorOf(stride, GetParam());
    Json overflow = meshoptTriangle();
    overflow["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = 4;
    EXPECT_NE(loadErrorOf(overflow, GetParam()).find(view + "count 4 x byteStride 12 does not fit"), std::string::npos)
        << loadErrorOf(overflow, GetParam());
    Json source = meshoptTriangle();
    source["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 100000;
    EXPECT_NE(loadErrorOf(source, GetParam()).find(view + "byteOffset 0 + byteLength 100000 exceeds buffer 0"),
              std::string::npos)
        << loadErrorOf(source, GetParam());
    Json mode = meshoptTriangle();
    mode["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["mode"] = "STRIPS";
    EXPECT_NE(loadErrorOf(mode, GetParam()).find("bufferViews[1].extensions.EXT_meshopt_compression: unknown mode 'STRIPS'"),
              std::string::npos)
        << loadErrorOf(mode, GetParam());
}

TEST_P(MeshoptFile, AFallbackBufferGetsBytesOnlyAsFarAsItsCompressedViewsReach) {
    Json document = meshoptTriangle();
    document["buffers"][1]["byteLength"] = uint64_t{1} << 40; // a TiB declared; 44 bytes used
    EXPECT_EQ(loadDocument(document, GetParam()).meshes.at(0).primitives.at(0).indices.size(), 3u);
}

TEST_P(MeshoptFile, FallbackBuffersReachingPastTheLimitTogetherAreRefusedBeforeAllocating) {
    Json document = meshoptTriangle();
    const uint64_t big = uint64_t{600} << 20; // two of these and the first 42 bytes pass the 1 GiB limit
    for (int i = 0; i < 2; ++i) {
        document["buffers"].push_back(Json{{"byteLength", big}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
        Json view = document["bufferViews"][0];
        view["buffer"] = document["buffers"].size() - 1;
        view["byteLength"] = big;
        document["bufferViews"].push_back(view);
    }
    EXPECT_NE(loadErrorOf(document, GetParam()).find("buffers[3]: the buffers without data need 1258291242 bytes"),
              std::string::npos)
        << loadErrorOf(document, GetParam());
}

// The validator cannot see that such a buffer's data is missing, and reports no error.
TEST_P(MeshoptFile, AnUncompressedViewIntoABufferWithoutAUriReadsZerosWithAWarning) {
    Json document = meshoptTriangle();
    document["bufferViews"][1].erase("extensions");
    const Scene scene = loadDocument(document, GetParam());
    EXPECT_EQ(scene.meshes.at(0).primitives.at(0).indices.size(), 3u);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("buffers[1]: no uri, and no extension provides its data; its views read zeros"),
              std::string::npos)
        << scene.warnings[0];
}

TEST_P(MeshoptFile, OctahedralNormalsDecodeToTheDirectionsEncoded) {
    Json document = meshoptTriangle();
    const float directions[] = {0, 0, 1, 0, 0.6f, 0.8f, 0, 0, -0.48f, 0.6f, 0.64f, 0};
    uint8_t filtered[12];
    meshopt_encodeFilterOct(filtered, 3, 4, 8, directions);
    Bytes compressed(meshopt_encodeVertexBufferBound(3, 4));
    compressed.resize(meshopt_encodeVertexBuffer(compressed.data(), compressed.size(), filtered, 3, 4));
    Bytes buffer0 = dataUriBytes(document["buffers"][0]["uri"]);
    const std::size_t offset = buffer0.size();
    buffer0.insert(buffer0.end(), compressed.begin(), compressed.end());
    document["buffers"][0] = Json{{"byteLength", buffer0.size()}, {"uri", dataUri("application/octet-stream", buffer0)}};
    document["buffers"][1]["byteLength"] = 56;
    document["bufferViews"].push_back(
        Json{{"buffer", 1}, {"byteOffset", 44}, {"byteLength", 12}, {"byteStride", 4},
             {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", compressed.size()},
                                                          {"byteStride", 4}, {"count", 3}, {"mode", "ATTRIBUTES"},
                                                          {"filter", "OCTAHEDRAL"}}}}}});
    document["accessors"].push_back(Json{{"bufferView", 2}, {"componentType", 5120}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}});
    document["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
    declare(document, "KHR_mesh_quantization", true);
    const Scene scene = loadDocument(document, GetParam());
    const auto& vertices = scene.meshes.at(0).primitives.at(0).vertices;
    for (std::size_t v = 0; v < 3; ++v) {
        const glm::vec3 expected(directions[v * 4], directions[v * 4 + 1], directions[v * 4 + 2]);
        EXPECT_GT(glm::dot(vertices[v].normal, expected), 0.999f) << "vertex " << v; // 8-bit octahedral: about 1 degree
    }
}

INSTANTIATE_TEST_SUITE_P(GltfAndGlb, MeshoptFile, ::testing::Values("scene.gltf", "scene.glb"),
                         [](const auto& testCase) { return std::string(testCase.param).ends_with(".glb") ? "Glb" : "Gltf"; });

TEST(Extensions, ARefusedExtensionThatIsOnlyUsedIsAWarning) {
    Json document = quantizedTriangle(true);
    declare(document, "EXT_mesh_gpu_instancing", false);
    const Scene scene = loadDocument(document);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("extensionsUsed[1]: EXT_mesh_gpu_instancing is not supported (no instancing"),
              std::string::npos)
        << scene.warnings[0];
}

TEST(Unlit, KhrMaterialsUnlitDrawsTheMaterialUnlitWhateverItsExtrasSay) {
    TexturedTriangle t;
    t.builder.document()["materials"] = Json::array(
        {Json{{"extras", {{"shading", "ramp"}}}, {"extensions", {{"KHR_materials_unlit", Json::object()}}}}, Json::object()});
    Json document = t.builder.finish();
    declare(document, "KHR_materials_unlit", true);
    const Scene scene = loadDocument(document);
    EXPECT_EQ(scene.materials.at(0).shading, Shading::Unlit);
    EXPECT_EQ(scene.materials.at(1).shading, Shading::Standard);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(SpecNotHabit, WhatCannotBeUsedIsSkippedOrTrimmedWithAWarningAndTheRestLoads) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int fourIndices = builder.addIndices({0, 1, 2, 0});
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}}, fourIndices)}});
    Json& document = builder.document();
    document["meshes"][0]["primitives"].push_back(Json{{"attributes", {{"TEXCOORD_0", positions}}}});
    document["extensionsUsed"] = {"KHR_lights_punctual"};
    document["extensions"]["KHR_lights_punctual"]["lights"] = Json::array({Json{{"type", "area"}}, Json{{"type", "point"}}});
    document["nodes"].push_back(Json{{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    const Scene scene = loadDocument(builder.finish());
    ASSERT_EQ(scene.meshes.at(0).primitives.size(), 1u) << "the primitive without POSITION is skipped";
    EXPECT_EQ(scene.meshes[0].primitives[0].indices, (std::vector<uint32_t>{0, 1, 2}));
    ASSERT_EQ(scene.lights.size(), 2u) << "nodes refer to lights by index";
    EXPECT_EQ(scene.lights[0].intensity, 0.0f);
    EXPECT_EQ(scene.lights[1].intensity, 1.0f);
    const std::vector<std::string> expected{
        "meshes[0].primitives[0]: TRIANGLES with 4 indices, not a multiple of 3: the last 1 dropped",
        "meshes[0].primitives[1]: has no POSITION attribute; skipped",
        "extensions.KHR_lights_punctual.lights[0]: unknown light type 'area'; it gives no light"};
    ASSERT_EQ(scene.warnings.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NE(scene.warnings[i].find(expected[i]), std::string::npos) << scene.warnings[i];
}

TEST(SpecNotHabit, ABufferWithoutAUriThatNoViewReadsLoadsWhateverItsLength) {
    GltfBuilder builder;
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")}})}});
    Json document = builder.finish();
    document["buffers"].push_back(Json{{"byteLength", uint64_t{1} << 40}}); // a TiB claimed, never read, never allocated
    for (const char* name : {"scene.gltf", "scene.glb"}) {
        const Scene scene = loadDocument(document, name);
        EXPECT_EQ(scene.meshes.at(0).primitives.size(), 1u) << name;
    }
}

TEST(SpecNotHabit, ANormalOfZeroLengthPointsAlongZWithAWarning) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int normals = builder.addFloats({0, 0, 0, 0, 1, 0, 0, 1, 0}, "VEC3");
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}, {"NORMAL", normals}})}});
    const Scene scene = loadDocument(builder.finish());
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[0].normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(scene.meshes[0].primitives[0].vertices[1].normal, glm::vec3(0, 1, 0));
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("meshes[0].primitives[0].attributes.NORMAL: 1 normals of zero length"),
              std::string::npos)
        << scene.warnings[0];
}

TEST(TextureTransform, ABloodReceiverWithoutTexcoord1WhoseUvsAreMappedIsWarnedOf) {
    TexturedTriangle t;
    t.builder.document()["materials"] = Json::array(
        {Json{{"extras", {{"blood", true}}},
              {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {4, 4}}}}}}}}}}}});
    const Scene scene = loadDocument(t.builder.finish());
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("meshes[0].primitives[0]: takes blood but has no TEXCOORD_1"), std::string::npos)
        << scene.warnings[0];
}

TEST(SpecNotHabit, AnImageNoDecoderReadsIsDrawnWhiteWithAWarning) {
    struct Case {
        const char* name;
        Bytes bytes;
        const char* mime;
    };
    Bytes png = encodePng(2, 2, 4, Bytes(16, 200));
    Bytes truncated(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(png.size() / 2));
    const Case cases[] = {{"bytes of no format stb_image knows", Bytes(64, 0x5A), "image/png"},
                          {"a truncated PNG", truncated, "image/png"}};
    for (const Case& c : cases) {
        TexturedTriangle t;
        t.builder.document()["images"][0]["uri"] = dataUri(c.mime, c.bytes);
        t.builder.document()["materials"] = Json::array({Json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        const Scene scene = loadDocument(t.builder.finish());
        ASSERT_EQ(scene.images.size(), 1u) << c.name;
        EXPECT_EQ(scene.images[0].width, 1u) << c.name;
        EXPECT_EQ(scene.images[0].rgba8, (std::vector<uint8_t>{255, 255, 255, 255})) << c.name;
        ASSERT_EQ(scene.warnings.size(), 1u) << c.name;
        EXPECT_NE(scene.warnings[0].find("images[0]: cannot decode image data"), std::string::npos) << scene.warnings[0];
        EXPECT_NE(scene.warnings[0].find("drawn white, as if untextured"), std::string::npos) << scene.warnings[0];
    }
}

TEST(SpecNotHabit, AGltfBufferDataUriAndAGlbPaddedAfterItsChunksLoad) {
    GltfBuilder builder;
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")}})}});
    Json document = builder.finish();
    const Bytes bin = dataUriBytes(document["buffers"][0]["uri"]);
    document["buffers"][0]["uri"] = dataUri("application/gltf-buffer", bin);
    EXPECT_EQ(loadDocument(document).meshes.at(0).primitives.size(), 1u);

    TempDir dir;
    Bytes glb = makeGlb(builder.finish());
    glb.insert(glb.end(), 8, 0); // padding after the BIN chunk, inside the header's length
    const uint32_t length = static_cast<uint32_t>(glb.size());
    std::memcpy(glb.data() + 8, &length, sizeof length);
    writeBytes(dir.file("padded.glb"), glb);
    EXPECT_EQ(loadGltf(dir.file("padded.glb").string()).meshes.at(0).primitives.size(), 1u);
}

TEST(SpecNotHabit, AnAnimationSamplerWhoseTimesDoNotIncreaseIsSkippedWithAWarning) {
    struct Case {
        const char* what;
        void (*damage)(Json&);
        const char* warning;
    };
    const Case cases[] = {
        {"times read from the rotations' bytes: 0, 0, ...", [](Json& d) { d["accessors"][5]["byteOffset"] = 48; },
         "animations[0].samplers[0].input: key times must increase (key 1); the channels it drives are skipped"},
        {"times from an accessor without a bufferView: all zeros", [](Json& d) { d["accessors"][5].erase("bufferView"); },
         "animations[0].samplers[0].input: key times must increase (key 1)"},
    };
    for (const Case& c : cases) {
        Json document = readJson(samplePath("SimpleSkin.gltf"));
        c.damage(document);
        const Scene scene = loadDocument(document, "skin.gltf");
        ASSERT_EQ(scene.animations.size(), 1u) << c.what;
        EXPECT_TRUE(scene.animations[0].channels.empty()) << c.what;
        ASSERT_EQ(scene.warnings.size(), 1u) << c.what;
        EXPECT_NE(scene.warnings[0].find(c.warning), std::string::npos) << scene.warnings[0];
    }
}

TEST(SpecNotHabit, AnIndexAccessorWithoutABufferViewIsZerosAndLoads) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    builder.document()["accessors"].push_back(Json{{"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
    const int indices = static_cast<int>(builder.document()["accessors"].size() - 1);
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}}, indices)}});
    for (const char* name : {"scene.gltf", "scene.glb"}) {
        const Scene scene = loadDocument(builder.finish(), name);
        const Primitive& primitive = scene.meshes.at(0).primitives.at(0);
        ASSERT_EQ(primitive.indices.size(), 3u) << name;
        for (uint32_t index : primitive.indices) // every corner is vertex 0 (flat normals unweld the corners)
            EXPECT_EQ(primitive.vertices.at(index).position, glm::vec3(0)) << name;
    }
}

TEST(SpecNotHabit, ADataUriOfAnyMediaTypeOrPercentEncodedIsRead) {
    GltfBuilder builder;
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")}})}});
    Json document = builder.finish();
    const Bytes bin = dataUriBytes(document["buffers"][0]["uri"]);
    for (const char* mime : {"application/x-custom", "application/octet-stream;name=mesh.bin"}) {
        document["buffers"][0]["uri"] = dataUri(mime, bin);
        EXPECT_EQ(loadDocument(document).meshes.at(0).primitives.size(), 1u) << mime;
    }
    std::string percent = "data:application/gltf-buffer,";
    for (uint8_t byte : bin) {
        char escaped[4];
        std::snprintf(escaped, sizeof escaped, "%%%02X", byte);
        percent += escaped;
    }
    document["buffers"][0]["uri"] = percent;
    const Scene scene = loadDocument(document);
    EXPECT_EQ(scene.meshes.at(0).primitives.at(0).vertices.at(1).position, glm::vec3(1, 0, 0)) << "RFC 2397's %XX form";
    document["buffers"][0]["uri"] = "data:application/octet-stream,%0";
    EXPECT_NE(loadErrorOf(document).find("buffers[0].uri: a data URI with a '%' not followed by two hex digits"),
              std::string::npos)
        << loadErrorOf(document);
}

TEST(SpecNotHabit, AFileTinygltfTakesAsItIsIsNotRewritten) {
    // Whole-number floats where floats belong (a scale of 1.0) are not patched: only an
    // integer property written as a float is, so the shipped files reach tinygltf as written.
    for (const char* file : {"courtyard.gltf", "blood_wall.gltf"}) {
        const Bytes bytes = readBytes(std::filesystem::path(SW_SOURCE_ROOT_DIR) / "assets" / "scenes" / file);
        const detail::JsonSpan json{reinterpret_cast<const char*>(bytes.data()), bytes.size()};
        EXPECT_TRUE(detail::patchJsonForTinygltf(file, json, false).text.empty()) << file;
    }
    const std::string floats = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4.0, "uri": "a.bin"}]})";
    const auto patched = detail::patchJsonForTinygltf("f.gltf", {floats.data(), floats.size()}, false).text;
    EXPECT_NE(patched.find("\"byteLength\":4,"), std::string::npos) << patched;
}

TEST(SpecNotHabit, ZerosForABufferWithoutDataAreHeldToALimit) {
    GltfBuilder builder;
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")}})}});
    Json document = builder.finish();
    const uint64_t big = uint64_t{1} << 29; // 512 MiB claimed by 100 bytes of JSON
    document["buffers"].push_back(Json{{"byteLength", big}});
    document["bufferViews"].push_back(Json{{"buffer", 1}, {"byteLength", big}});
    EXPECT_NE(loadErrorOf(document).find("buffers[1]: it has no data, and the views into such buffers would read 536870912 "
                                         "bytes of zeros, over the 268435456-byte limit"),
              std::string::npos)
        << loadErrorOf(document);
}

TEST(SpecNotHabit, WhatTheValidatorAcceptsAndTinygltfRefusedLoads) {
    GltfBuilder builder;
    const int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}})}});
    Json document = builder.finish();
    document["buffers"][0]["byteLength"] = document["buffers"][0]["byteLength"].get<double>(); // 36.0
    document["accessors"].push_back(Json{{"componentType", 5126}, {"count", 3}, {"type", "NotAType"}});
    document["buffers"].push_back(Json{{"byteLength", 4}, {"uri", "https://example.com/more.bin"}});
    document["images"] = Json::array({Json{{"uri", "http://example.com/texture.png"}}});
    const Scene scene = loadDocument(document);
    EXPECT_EQ(scene.meshes.at(0).primitives.size(), 1u);
    EXPECT_EQ(scene.images.at(0).rgba8, (std::vector<uint8_t>{255, 255, 255, 255}));
    ASSERT_EQ(scene.warnings.size(), 2u);
    EXPECT_NE(scene.warnings[0].find("buffers[1]: uri 'https://example.com/more.bin' is not read"), std::string::npos)
        << scene.warnings[0];
    EXPECT_NE(scene.warnings[1].find("images[0]: uri 'http://example.com/texture.png' is not read"), std::string::npos)
        << scene.warnings[1];
    // The accessor of unknown type is unusable, not the file: a primitive that reads it fails.
    document["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 1;
    EXPECT_NE(loadErrorOf(document).find("accessors[1]: type"), std::string::npos) << loadErrorOf(document);
    EXPECT_NE(loadErrorOf(document).find("is not VEC2"), std::string::npos) << loadErrorOf(document);

    Bytes glb = makeGlb(builder.finish());
    glb.push_back(0); // one byte past the GLB's declared length
    TempDir dir;
    writeBytes(dir.file("extra.glb"), glb);
    const Scene extra = loadGltf(dir.file("extra.glb").string());
    ASSERT_EQ(extra.warnings.size(), 1u);
    EXPECT_NE(extra.warnings[0].find("1 bytes after the GLB's declared length"), std::string::npos) << extra.warnings[0];
}

// --- the real gltfpack -------------------------------------------------------------------

struct PackCase {
    std::string name;
    std::filesystem::path source;
    std::string options; // gltfpack's, beyond -i and -o
    std::string output;  // file name: .glb or .gltf
};

std::vector<PackCase> packCases() {
    std::vector<PackCase> cases;
    std::vector<std::filesystem::path> sources{std::filesystem::path(SW_LEVEL_GLTF)};
    for (const char* sample : {"Box.gltf", "BoxTextured.gltf", "BoxAnimated.gltf", "RiggedSimple.gltf",
                               "SimpleMeshes.gltf", "SimpleSkin.gltf", "Triangle.gltf"})
        sources.push_back(samplePath(sample));
    for (const auto& source : sources) {
        const std::string stem = source.stem().string();
        cases.push_back({stem + "_default", source, "", "packed.glb"});
        cases.push_back({stem + "_cc", source, "-cc", "packed.glb"});
        cases.push_back({stem + "_kn_km_gltf", source, "-kn -km", "packed.gltf"});
    }
    return cases;
}

class GltfpackOutput : public ::testing::TestWithParam<PackCase> {};

// What gltfpack writes loads, with the same triangles in the same place: quantization
// moves a vertex by at most a step of its grid (14 bits over the mesh by default).
TEST_P(GltfpackOutput, LoadsWithTheSameTrianglesInTheSamePlace) {
    const PackCase& pack = GetParam();
    TempDir dir;
    const std::filesystem::path output = dir.file(pack.output);
    const std::string command = std::string(SW_GLTFPACK) + " -i '" + pack.source.string() + "' -o '" +
                                output.string() + "' " + pack.options + " > '" + dir.file("log").string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    // The case tests what it names: gltfpack quantizes unless told not to, and -cc compresses.
    const Bytes written = readBytes(output);
    const std::string text(written.begin(), written.end());
    EXPECT_NE(text.find("KHR_mesh_quantization"), std::string::npos);
    EXPECT_EQ(text.find("EXT_meshopt_compression") != std::string::npos, pack.options == "-cc");
    const Scene original = loadGltf(pack.source.string());
    Scene packed;
    ASSERT_NO_THROW(packed = loadGltf(output.string())) << pack.name;
    EXPECT_EQ(triangleCount(packed), triangleCount(original));
    const Bounds a = original.worldBounds(), b = packed.worldBounds();
    const float extent = glm::length(a.max - a.min);
    EXPECT_LT(glm::length(a.min - b.min), 1e-3f * extent) << pack.name;
    EXPECT_LT(glm::length(a.max - b.max), 1e-3f * extent) << pack.name;
    for (const std::string& warning : packed.warnings) ADD_FAILURE() << "unexpected warning: " << warning;
}

INSTANTIATE_TEST_SUITE_P(SamplesAndLevel, GltfpackOutput, ::testing::ValuesIn(packCases()),
                         [](const auto& testCase) { return testCase.param.name; });

} // namespace
} // namespace sw::scene::test
