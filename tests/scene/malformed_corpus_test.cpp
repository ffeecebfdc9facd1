// A malformed-input corpus generated from the good samples: each case mutates a
// sample (or writes bytes from scratch) into a temp folder, and loadGltf must
// throw LoadError naming the file and, where it can, the element at fault.
#include "gltf_test_support.hpp"

#include "scene.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <iostream>

namespace sw::scene::test {
namespace {

using MakeFile = std::function<std::filesystem::path(const TempDir&)>;

struct CorruptCase {
    std::string name;
    MakeFile make;
    std::vector<std::string> expectedInMessage; // besides the file name
};

// Writes `sample` mutated by `mutate` as `fileName` in `dir`.
std::filesystem::path mutatedSample(const TempDir& dir, const std::string& sample, const std::string& fileName,
                                    const std::function<void(Json&)>& mutate) {
    Json document = readJson(samplePath(sample));
    mutate(document);
    const auto path = dir.file(fileName);
    writeJson(path, document);
    return path;
}

MakeFile mutate(const std::string& sample, const std::function<void(Json&)>& change) {
    return [=](const TempDir& dir) { return mutatedSample(dir, sample, "model.gltf", change); };
}

// Rewrites buffer 0 of a document through `change`.
void editBuffer(Json& document, const std::function<void(Bytes&)>& change) {
    Bytes bytes = dataUriBytes(document["buffers"][0]["uri"].get<std::string>());
    change(bytes);
    document["buffers"][0]["uri"] = dataUri("application/octet-stream", bytes);
    document["buffers"][0]["byteLength"] = bytes.size();
}

MakeFile truncatedSample(const std::string& sample, double fraction) {
    return [=](const TempDir& dir) {
        Bytes bytes = readBytes(samplePath(sample));
        bytes.resize(static_cast<std::size_t>(static_cast<double>(bytes.size()) * fraction));
        const auto path = dir.file("truncated.gltf");
        writeBytes(path, bytes);
        return path;
    };
}

MakeFile rawFile(const std::string& fileName, const Bytes& bytes) {
    return [=](const TempDir& dir) {
        const auto path = dir.file(fileName);
        writeBytes(path, bytes);
        return path;
    };
}

MakeFile rawText(const std::string& fileName, const std::string& text) { return rawFile(fileName, Bytes(text.begin(), text.end())); }

// A valid GLB of Box.gltf, then `change` applied to its bytes.
MakeFile corruptGlb(const std::function<void(Bytes&)>& change) {
    return [=](const TempDir& dir) {
        Bytes glb = makeGlb(readJson(samplePath("Box.gltf")));
        change(glb);
        const auto path = dir.file("model.glb");
        writeBytes(path, glb);
        return path;
    };
}

void putLe32(Bytes& bytes, std::size_t offset, uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes[offset + std::size_t(i)] = static_cast<uint8_t>((value >> (8 * i)) & 0xFF);
}

std::vector<CorruptCase> corpus() {
    std::vector<CorruptCase> cases;
    // --- not a readable glTF at all
    cases.push_back({"EmptyFile", rawText("empty.gltf", ""), {"empty"}});
    cases.push_back({"NonExistentFile", [](const TempDir& dir) { return dir.file("does-not-exist.gltf"); },
                     {"not found"}});
    cases.push_back({"Directory", [](const TempDir& dir) {
                         std::filesystem::create_directories(dir.file("folder.gltf"));
                         return dir.file("folder.gltf");
                     },
                     {"not a regular file"}});
    for (double fraction : {0.05, 0.3, 0.5, 0.75, 0.99}) {
        cases.push_back({"TruncatedJson" + std::to_string(int(fraction * 100)), truncatedSample("Box.gltf", fraction),
                         {"JSON"}});
    }
    cases.push_back({"TruncatedToThreeBytes", rawText("tiny.gltf", "{\"a"), {}});
    cases.push_back({"JsonButNotGltf", rawText("other.gltf", R"({"hello": "world", "list": [1, 2, 3]})"), {"asset"}});
    cases.push_back({"JsonArrayRoot", rawText("array.gltf", R"([{"asset": {"version": "2.0"}}])"), {"object"}});
    cases.push_back({"BinaryGarbage", rawFile("garbage.gltf", Bytes{0x00, 0xFF, 0x13, 0x37, 0x42, 0x00, 0x01}), {}});
    cases.push_back({"DeeplyNestedExtras", rawText("deep.gltf", R"({"asset":{"version":"2.0"},"extras":)" +
                                                                     std::string(5000, '[') + std::string(5000, ']') +
                                                                     "}"),
                     {"nests deeper"}});

    // --- buffers, views and accessors
    cases.push_back({"IndexBeyondVertexCount", mutate("Triangle.gltf", [](Json& d) {
                         editBuffer(d, [](Bytes& b) { b[2] = 7; }); // second u16 index: 7 of 3 vertices
                     }),
                     {"accessors[0]", "index 7", "vertex count 3"}});
    cases.push_back({"AccessorCountTooBig", mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["count"] = 120; }),
                     {"accessors[1]", "count 120 exceeds bufferView 1 (36 bytes"}});
    cases.push_back({"AccessorOffsetPastView",
                     mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["byteOffset"] = 100; }),
                     {"accessors[1]", "byteOffset 100"}});
    cases.push_back({"AccessorHugeCountOverflows",
                     mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["count"] = uint64_t{1} << 62; }),
                     {"accessors[1]", "count"}});
    cases.push_back({"AccessorMaxCount", mutate("Triangle.gltf", [](Json& d) {
                         d["accessors"][0]["count"] = std::numeric_limits<uint64_t>::max();
                     }),
                     {}});
    cases.push_back({"InverseBindMatricesPastTheJointLimit", mutate("SimpleSkin.gltf", [](Json& d) {
                         // Zeros without a bufferView: a GiB of floats claimed in a few bytes.
                         const int matrices = d["skins"][0]["inverseBindMatrices"].get<int>();
                         d["accessors"][matrices].erase("bufferView");
                         d["accessors"][matrices]["count"] = uint64_t{1} << 24;
                     }),
                     {"accessors[", "skins[0].inverseBindMatrices is over the limit of 1024 matrices"}});
    cases.push_back({"TooManyVertices", mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["count"] = uint64_t{1} << 40; }),
                     {"accessors[1]", "count 1099511627776 for meshes[0].primitives[0].attributes.POSITION is over the "
                                      "limit of 16777216 vertices"}});
    cases.push_back({"AccessorBufferViewOutOfRange",
                     mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["bufferView"] = 9; }),
                     {"accessors[1]", "bufferView 9"}});
    cases.push_back({"BufferViewPastBuffer",
                     mutate("Triangle.gltf", [](Json& d) { d["bufferViews"][1]["byteLength"] = 400; }),
                     {"bufferViews[1]", "exceeds buffer 0 (44 bytes)"}});
    cases.push_back({"BufferViewOffsetPastBuffer",
                     mutate("Triangle.gltf", [](Json& d) { d["bufferViews"][0]["byteOffset"] = 1000; }),
                     {"bufferViews[0]"}});
    cases.push_back({"BufferViewBufferOutOfRange",
                     mutate("Triangle.gltf", [](Json& d) { d["bufferViews"][1]["buffer"] = 3; }),
                     {"bufferViews[1]", "buffer 3"}});
    cases.push_back({"StrideSmallerThanElement",
                     mutate("Triangle.gltf", [](Json& d) { d["bufferViews"][1]["byteStride"] = 4; }),
                     {"accessors[1]", "byteStride 4"}});
    cases.push_back({"BufferLengthDisagreesWithDataUri",
                     mutate("Triangle.gltf", [](Json& d) { d["buffers"][0]["byteLength"] = 999; }), {}});
    cases.push_back({"MissingExternalBuffer",
                     mutate("Triangle.gltf", [](Json& d) { d["buffers"][0]["uri"] = "missing.bin"; }),
                     {"missing.bin"}});
    cases.push_back({"PositionAsUnsignedShort",
                     mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["componentType"] = 5123; }),
                     {"accessors[1]", "POSITION"}});
    cases.push_back({"PositionAsVec2", mutate("Triangle.gltf", [](Json& d) { d["accessors"][1]["type"] = "VEC2"; }),
                     {"accessors[1]", "VEC2"}});
    cases.push_back({"IndicesAsFloat",
                     mutate("Triangle.gltf", [](Json& d) { d["accessors"][0]["componentType"] = 5126; }),
                     {"accessors[0]", "indices"}});
    cases.push_back({"NormalCountDiffers", mutate("SimpleMeshes.gltf", [](Json& d) {
                         d["accessors"][d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"].get<int>()]["count"] = 2;
                     }),
                     {"NORMAL", "differs from the POSITION count 3"}});
    cases.push_back({"IndicesAccessorOutOfRange",
                     mutate("Triangle.gltf", [](Json& d) { d["meshes"][0]["primitives"][0]["indices"] = 5; }), {}});
    cases.push_back({"AttributeAccessorOutOfRange", mutate("Triangle.gltf", [](Json& d) {
                         d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 42;
                     }),
                     {"meshes[0].primitives[0].attributes.POSITION", "accessor 42"}});
    cases.push_back({"UnknownMode", mutate("Triangle.gltf", [](Json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; }),
                     {"meshes[0].primitives[0]", "mode 9"}});

    // --- references between objects
    cases.push_back({"NodeMeshOutOfRange", mutate("Triangle.gltf", [](Json& d) { d["nodes"][0]["mesh"] = 5; }),
                     {"nodes[0]", "mesh 5"}});
    cases.push_back({"NodeCameraOutOfRange", mutate("Triangle.gltf", [](Json& d) { d["nodes"][0]["camera"] = 0; }),
                     {"nodes[0]", "camera 0"}});
    cases.push_back({"NodeChildOutOfRange", mutate("Box.gltf", [](Json& d) { d["nodes"][0]["children"] = {1, 7}; }),
                     {"nodes[0]", "child 7"}});
    cases.push_back({"NodeCycle", mutate("Box.gltf", [](Json& d) { d["nodes"][1]["children"] = {0}; }),
                     {"nodes[", "own ancestor"}});
    cases.push_back({"NodeIsItsOwnChild", mutate("Triangle.gltf", [](Json& d) { d["nodes"][0]["children"] = {0}; }),
                     {"nodes[0]", "own ancestor"}});
    cases.push_back({"NodeWithTwoParents", mutate("Box.gltf", [](Json& d) {
                         d["nodes"].push_back(Json{{"children", {1}}});
                     }),
                     {"nodes[2]", "already has parent 0"}});
    cases.push_back({"NodeMatrixWrongLength", mutate("Box.gltf", [](Json& d) { d["nodes"][0]["matrix"] = {1, 0, 0}; }),
                     {"nodes[0]", "matrix"}});
    cases.push_back({"SceneNodeOutOfRange", mutate("Box.gltf", [](Json& d) { d["scenes"][0]["nodes"] = {0, 12}; }),
                     {"scenes[0]", "node 12"}});
    cases.push_back({"SceneListsNonRoot", mutate("Box.gltf", [](Json& d) { d["scenes"][0]["nodes"] = {1}; }),
                     {"scenes[0]", "not a root"}});
    cases.push_back({"DefaultSceneOutOfRange", mutate("Box.gltf", [](Json& d) { d["scene"] = 4; }), {"scene", "4"}});
    cases.push_back({"MaterialOutOfRange",
                     mutate("Box.gltf", [](Json& d) { d["meshes"][0]["primitives"][0]["material"] = 3; }),
                     {"meshes[0].primitives[0]", "material 3"}});
    cases.push_back({"BaseColorTextureOutOfRange", mutate("BoxTextured.gltf", [](Json& d) {
                         d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 4;
                     }),
                     {"materials[0].baseColorTexture", "texture 4"}});
    cases.push_back({"NormalTextureOutOfRange", mutate("BoxTextured.gltf", [](Json& d) {
                         d["materials"][0]["normalTexture"] = Json{{"index", 1}};
                     }),
                     {"materials[0].normalTexture", "texture 1"}});
    cases.push_back({"TextureImageOutOfRange", mutate("BoxTextured.gltf", [](Json& d) { d["textures"][0]["source"] = 2; }),
                     {"textures[0]", "image 2"}});
    cases.push_back({"TextureSamplerOutOfRange",
                     mutate("BoxTextured.gltf", [](Json& d) { d["textures"][0]["sampler"] = 9; }),
                     {"textures[0]", "sampler 9"}});
    cases.push_back({"UnknownSamplerFilter",
                     mutate("BoxTextured.gltf", [](Json& d) { d["samplers"][0]["minFilter"] = 1234; }),
                     {"samplers[0]", "minFilter 1234"}});
    cases.push_back({"UnknownAlphaMode",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["alphaMode"] = "SOMETIMES"; }),
                     {"materials[0]", "SOMETIMES"}});
    cases.push_back({"UnknownShading",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["extras"] = Json{{"shading", "toon"}}; }),
                     {"materials[0]", "extras.shading", "toon"}});
    cases.push_back({"ShadingNotAString",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["extras"] = Json{{"shading", 3}}; }),
                     {"materials[0]", "extras.shading", "not a string"}});
    cases.push_back({"BloodNotABool",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["extras"] = Json{{"blood", "yes"}}; }),
                     {"materials[0]", "extras.blood", "true or false"}});
    cases.push_back({"SwayNegative",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["extras"] = Json{{"sway", -0.5}}; }),
                     {"materials[0]", "extras.sway", "metres"}});
    cases.push_back({"SwayNotANumber",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["extras"] = Json{{"sway", "gentle"}}; }),
                     {"materials[0]", "extras.sway"}});
    cases.push_back({"BloodANumberOtherThanOneOrZero",
                     mutate("Box.gltf", [](Json& d) { d["materials"][0]["extras"] = Json{{"blood", 2}}; }),
                     {"materials[0]", "extras.blood", "1 or 0"}});

    // --- images
    cases.push_back({"MissingExternalImage",
                     mutate("BoxTextured.gltf", [](Json& d) { d["images"][0]["uri"] = "no-such-image.png"; }),
                     {"images[0]", "no-such-image.png"}});
    cases.push_back({"ImageBufferViewPastBuffer", mutate("BoxTextured.gltf", [](Json& d) {
                         d["images"][0].erase("uri");
                         d["images"][0]["bufferView"] = 0;
                         d["images"][0]["mimeType"] = "image/png";
                         d["bufferViews"][0]["byteLength"] = 1u << 20;
                     }),
                     {"images[0]", "exceeds buffer 0"}});
    cases.push_back({"HugeImageDimensions", mutate("BoxTextured.gltf", [](Json& d) {
                         Bytes png = dataUriBytes(d["images"][0]["uri"].get<std::string>());
                         // IHDR width/height, big-endian, at byte 16: claim 10000 x 10000,
                         // which stb_image would try to allocate.
                         for (std::size_t at : {16u, 20u}) {
                             png[at] = 0;
                             png[at + 1] = 0;
                             png[at + 2] = 0x27;
                             png[at + 3] = 0x10;
                         }
                         d["images"][0]["uri"] = dataUri("image/png", png);
                     }),
                     {"images[0]", "image size 10000x10000 exceeds"}});

    // --- GLB container
    cases.push_back({"GlbWrongMagic", corruptGlb([](Bytes& b) { b[3] = 'X'; }), {"magic"}});
    cases.push_back({"GlbWrongVersion", corruptGlb([](Bytes& b) { putLe32(b, 4, 1); }), {"version 1"}});
    cases.push_back({"GlbLengthMismatch", corruptGlb([](Bytes& b) { putLe32(b, 8, 12345); }), {"length 12345"}});
    cases.push_back({"GlbJsonChunkTooLong", corruptGlb([](Bytes& b) {
                         putLe32(b, 12, 0x7FFFFFF0);
                     }),
                     {"JSON chunk length"}});
    cases.push_back({"GlbJsonChunkWrongType", corruptGlb([](Bytes& b) { b[16] = 'X'; }), {"chunk 0"}});
    cases.push_back({"GlbBinChunkTooLong", corruptGlb([](Bytes& b) {
                         const uint32_t jsonLength = uint32_t(b[12]) | uint32_t(b[13]) << 8 | uint32_t(b[14]) << 16;
                         putLe32(b, 20 + jsonLength, 0x10000);
                     }),
                     {"BIN chunk length"}});
    cases.push_back({"GlbTruncated", corruptGlb([](Bytes& b) { b.resize(b.size() / 2); }), {"does not match file size"}});
    cases.push_back({"GlbTruncatedHeader", corruptGlb([](Bytes& b) { b.resize(7); }), {"truncated"}});
    cases.push_back({"GlbExtensionNotGlb", rawText("text.glb", R"({"asset":{"version":"2.0"}})"), {"magic"}});
    cases.push_back({"GlbBufferLongerThanBin", [](const TempDir& dir) {
                         Json document = readJson(samplePath("Box.gltf"));
                         Bytes glb = makeGlb(document);
                         // Re-make it claiming buffer 0 is bigger than the BIN chunk.
                         Bytes bin = dataUriBytes(document["buffers"][0]["uri"].get<std::string>());
                         document["buffers"][0].erase("uri");
                         document["buffers"][0]["byteLength"] = bin.size() + 400;
                         const auto path = dir.file("model.glb");
                         writeBytes(path, glbContainer(document.dump(), bin));
                         return path;
                     },
                     {"byteLength"}});
    // Skins and animations (SimpleSkin: node 0 skinned, joints 1 and 2; accessor 5 key
    // times, 6 rotations).
    cases.push_back({"SkinJointOutOfRange", mutate("SimpleSkin.gltf", [](Json& d) { d["skins"][0]["joints"][1] = 17; }),
                     {"skins[0]", "joint 17 out of range"}});
    cases.push_back({"SkinJointTwice", mutate("SimpleSkin.gltf", [](Json& d) { d["skins"][0]["joints"][1] = 1; }),
                     {"skins[0]", "listed twice"}});
    cases.push_back({"SkinTooFewInverseBindMatrices",
                     mutate("SimpleSkin.gltf", [](Json& d) { d["skins"][0]["joints"].push_back(0); }),
                     {"skins[0]", "inverseBindMatrices has 2 matrices for 3 joints"}});
    cases.push_back({"NodeSkinOutOfRange", mutate("SimpleSkin.gltf", [](Json& d) { d["nodes"][0]["skin"] = 4; }),
                     {"nodes[0]", "skin 4 out of range"}});
    cases.push_back({"VertexNamesMissingJoint", mutate("SimpleSkin.gltf", [](Json& d) { d["skins"][0]["joints"].erase(1); }),
                     {"JOINTS_0", "names joint 1 of a skin with 1"}});
    cases.push_back({"JointsWithoutWeights", mutate("SimpleSkin.gltf", [](Json& d) {
                         d["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
                     }),
                     {"meshes[0].primitives[0]", "JOINTS_0 without WEIGHTS_0"}});
    cases.push_back({"JointsAsFloat", mutate("SimpleSkin.gltf", [](Json& d) { d["accessors"][2]["componentType"] = 5126; }),
                     {"accessors[2]", "JOINTS_0"}});
    cases.push_back({"SkinnedMeshWithoutJoints", mutate("SimpleSkin.gltf", [](Json& d) {
                         d["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
                         d["meshes"][0]["primitives"][0]["attributes"].erase("JOINTS_0");
                     }),
                     {"meshes[0].primitives[0]", "has no JOINTS_0"}});
    cases.push_back({"AnimationOutputCountWrong", mutate("SimpleSkin.gltf", [](Json& d) { d["accessors"][6]["count"] = 11; }),
                     {"animations[0].samplers[0]", "11 values for 12 keys"}});
    cases.push_back({"AnimationUnknownInterpolation", mutate("SimpleSkin.gltf", [](Json& d) {
                         d["animations"][0]["samplers"][0]["interpolation"] = "BEZIER";
                     }),
                     {"animations[0].samplers[0]", "BEZIER"}});
    cases.push_back({"AnimationTargetsMatrixNode", mutate("SimpleSkin.gltf", [](Json& d) {
                         d["nodes"][2].erase("rotation");
                         d["nodes"][2]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
                     }),
                     {"animations[0].channels[0]", "has a matrix"}});
    cases.push_back({"AnimationRotationAsVec3", mutate("SimpleSkin.gltf", [](Json& d) { d["accessors"][6]["type"] = "VEC3"; }),
                     {"accessors[6]", "VEC3"}});
    cases.push_back({"AnimationSamplerOutOfRange", mutate("SimpleSkin.gltf", [](Json& d) {
                         d["animations"][0]["channels"][0]["sampler"] = 3;
                     }),
                     {"animations[0].channels[0]", "sampler 3 out of range"}});
    return cases;
}

class MalformedCorpus : public ::testing::TestWithParam<CorruptCase> {};

TEST_P(MalformedCorpus, IsRejectedWithClearMessage) {
    const CorruptCase& corrupt = GetParam();
    TempDir dir;
    const std::filesystem::path path = corrupt.make(dir);
    try {
        (void)loadGltf(path.string());
        FAIL() << "loaded without error: " << path;
    } catch (const LoadError& error) {
        const std::string message = error.what();
        std::cout << "rejected: " << message << "\n"; // the corpus doubles as a catalogue of messages
        EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << "message does not start with the file: " << message;
        for (const std::string& expected : corrupt.expectedInMessage) {
            EXPECT_NE(message.find(expected), std::string::npos) << "'" << expected << "' missing from: " << message;
        }
        EXPECT_EQ(message.find('\n'), std::string::npos) << "multi-line message: " << message;
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedCorpus, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<CorruptCase>& param) { return param.param.name; });

// Blind mutations: flipped, zeroed and dropped bytes in every sample, as .gltf
// and as .glb. Each must load or throw LoadError; nothing else (no crash, no other
// exception, no hang). Deterministic: the generator is seeded per sample.
TEST(RandomMutations, LoadOrThrowLoadErrorOnly) {
    const char* samples[] = {"Box.gltf", "BoxTextured.gltf", "BoxAnimated.gltf", "RiggedSimple.gltf",
                             "SimpleSkin.gltf", "SimpleMeshes.gltf", "Triangle.gltf"};
    TempDir dir;
    int rejected = 0, loaded = 0;
    for (const char* sample : samples) {
        const Bytes gltf = readBytes(samplePath(sample));
        const Bytes glb = makeGlb(readJson(samplePath(sample)));
        uint64_t state = std::hash<std::string>{}(sample) | 1;
        auto next = [&state] { // xorshift64: fixed sequence, no dependency on <random>'s implementation
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            return state;
        };
        for (int round = 0; round < 100; ++round) {
            for (const Bytes* original : {&gltf, &glb}) {
                Bytes bytes = *original;
                const int edits = 1 + static_cast<int>(next() % 4);
                for (int e = 0; e < edits && !bytes.empty(); ++e) {
                    const std::size_t at = next() % bytes.size();
                    switch (next() % 4) {
                    case 0: bytes[at] = static_cast<uint8_t>(next()); break;
                    case 1: bytes[at] = static_cast<uint8_t>('0' + next() % 10); break; // keeps numbers numeric
                    case 2: bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(at)); break;
                    default: bytes.resize(at); break;
                    }
                }
                const auto path = dir.file(original == &glb ? "mutant.glb" : "mutant.gltf");
                writeBytes(path, bytes);
                const auto start = std::chrono::steady_clock::now();
                try {
                    (void)loadGltf(path.string());
                    ++loaded;
                } catch (const LoadError& error) {
                    ++rejected;
                    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ": ", 0), 0u) << error.what();
                }
                const auto took = std::chrono::steady_clock::now() - start;
                EXPECT_LT(took, std::chrono::seconds(2)) << sample << " round " << round;
                if (took > std::chrono::milliseconds(100)) {
                    std::cout << "slow mutant " << sample << " round " << round << ": "
                              << std::chrono::duration_cast<std::chrono::milliseconds>(took).count() << " ms\n";
                }
            }
        }
    }
    EXPECT_GT(rejected, 0);
    std::cout << "mutants loaded: " << loaded << ", rejected: " << rejected << "\n";
}

} // namespace
} // namespace sw::scene::test
