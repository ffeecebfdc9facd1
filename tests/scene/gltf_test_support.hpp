#pragma once
// Shared helpers for the scene tests: sample paths, temp folders, base64, a GLB
// writer and a small builder for glTF documents made in the tests.
#include "scene.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sw::scene::test {

using Bytes = std::vector<uint8_t>;
using Json = nlohmann::json;

std::filesystem::path samplesDir();
std::filesystem::path samplePath(const std::string& name);

// A fresh folder under the system temp dir, removed with everything in it at the end.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path file(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

Bytes readBytes(const std::filesystem::path& path);
void writeBytes(const std::filesystem::path& path, const Bytes& bytes);
void writeText(const std::filesystem::path& path, const std::string& text);
Json readJson(const std::filesystem::path& path);
void writeJson(const std::filesystem::path& path, const Json& document);

std::string base64Encode(const Bytes& bytes);
Bytes base64Decode(const std::string& text);
std::string dataUri(const std::string& mime, const Bytes& bytes);
Bytes dataUriBytes(const std::string& uri); // the payload of a base64 data URI

// A valid .glb from a glTF document whose buffers are base64 data URIs: buffer 0
// becomes the BIN chunk, the others stay data URIs (GLB allows that).
Bytes makeGlb(Json document);
// The raw GLB container around a JSON text and an optional BIN payload.
Bytes glbContainer(const std::string& json, const Bytes& bin, uint32_t version = 2);

// An RGBA/RGB/grey PNG made with stb_image_write.
Bytes encodePng(int width, int height, int channels, const Bytes& pixels);

// Builds a glTF document with one embedded buffer, for scenes the samples lack.
class GltfBuilder {
public:
    GltfBuilder();
    // Appends bytes (4-byte aligned) as a new bufferView; returns its index.
    int addView(const void* data, std::size_t size, int byteStride = 0);
    int addAccessor(int view, int componentType, std::size_t count, const std::string& type,
                    bool normalized = false, std::size_t byteOffset = 0);
    int addFloats(const std::vector<float>& values, const std::string& type); // tightly packed FLOAT accessor
    int addIndices(const std::vector<uint16_t>& indices);
    // A mesh with one primitive; attributes maps "POSITION" etc. to accessors.
    int addMesh(const Json& attributes, int indices = -1, int mode = -1, int material = -1);
    int addNode(const Json& node);
    Json& document() { return document_; }
    // The document with the buffer attached and a scene listing every node without a parent.
    Json finish() const;

private:
    Json document_;
    Bytes bin_;
};

// Writes the document as NAME (a .glb through makeGlb) in a fresh folder and loads it.
Scene loadDocument(const Json& document, const std::string& name = "scene.gltf");
// The LoadError's message, or "(loaded)".
std::string loadErrorOf(const Json& document, const std::string& name = "scene.gltf");
// Adds the extension to extensionsUsed, and to extensionsRequired when `required`.
void declare(Json& document, const std::string& extension, bool required);
std::size_t triangleCount(const Scene& scene);

// One triangle with UVs, whose material 0 (the test adds it) samples texture 0 of image 0,
// a white 1x1 PNG.
struct TexturedTriangle {
    GltfBuilder builder;
    int positions = builder.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int uvs = builder.addFloats({0, 0, 1, 0, 0, 1}, "VEC2");
    TexturedTriangle();
};

} // namespace sw::scene::test
