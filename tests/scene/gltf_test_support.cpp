#include "gltf_test_support.hpp"

#include <stb/stb_image_write.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace sw::scene::test {

std::filesystem::path samplesDir() { return SW_GLTF_SAMPLES_DIR; }
std::filesystem::path samplePath(const std::string& name) { return samplesDir() / name; }

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("sw_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

Bytes readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    return Bytes(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const std::filesystem::path& path, const Bytes& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

void writeText(const std::filesystem::path& path, const std::string& text) { writeBytes(path, Bytes(text.begin(), text.end())); }

Json readJson(const std::filesystem::path& path) {
    const Bytes bytes = readBytes(path);
    return Json::parse(bytes.begin(), bytes.end());
}

void writeJson(const std::filesystem::path& path, const Json& document) { writeText(path, document.dump(1)); }

namespace {
constexpr char kBase64Alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}

std::string base64Encode(const Bytes& bytes) {
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t b0 = bytes[i];
        const uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
        out += kBase64Alphabet[(triple >> 18) & 63];
        out += kBase64Alphabet[(triple >> 12) & 63];
        out += i + 1 < bytes.size() ? kBase64Alphabet[(triple >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kBase64Alphabet[triple & 63] : '=';
    }
    return out;
}

Bytes base64Decode(const std::string& text) {
    Bytes out;
    uint32_t accumulator = 0;
    int bits = 0;
    for (char c : text) {
        const char* at = std::strchr(kBase64Alphabet, c);
        if (c == '=' || c == '\0' || at == nullptr) continue;
        accumulator = (accumulator << 6) | static_cast<uint32_t>(at - kBase64Alphabet);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<uint8_t>((accumulator >> bits) & 0xFF));
        }
    }
    return out;
}

std::string dataUri(const std::string& mime, const Bytes& bytes) { return "data:" + mime + ";base64," + base64Encode(bytes); }

Bytes dataUriBytes(const std::string& uri) {
    const auto comma = uri.find(',');
    if (uri.rfind("data:", 0) != 0 || comma == std::string::npos) throw std::runtime_error("not a data URI");
    return base64Decode(uri.substr(comma + 1));
}

namespace {
void appendLe32(Bytes& out, uint32_t value) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>((value >> (8 * i)) & 0xFF));
}
} // namespace

Bytes glbContainer(const std::string& json, const Bytes& bin, uint32_t version) {
    std::string paddedJson = json;
    while (paddedJson.size() % 4 != 0) paddedJson += ' '; // the spec pads JSON with spaces
    Bytes paddedBin = bin;
    while (paddedBin.size() % 4 != 0) paddedBin.push_back(0);
    const uint32_t total = static_cast<uint32_t>(12 + 8 + paddedJson.size() + (bin.empty() ? 0 : 8 + paddedBin.size()));
    Bytes out;
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    appendLe32(out, version);
    appendLe32(out, total);
    appendLe32(out, static_cast<uint32_t>(paddedJson.size()));
    appendLe32(out, 0x4E4F534A);
    out.insert(out.end(), paddedJson.begin(), paddedJson.end());
    if (!bin.empty()) {
        appendLe32(out, static_cast<uint32_t>(paddedBin.size()));
        appendLe32(out, 0x004E4942);
        out.insert(out.end(), paddedBin.begin(), paddedBin.end());
    }
    return out;
}

Bytes makeGlb(Json document) {
    Bytes bin;
    if (document.contains("buffers") && !document["buffers"].empty()) {
        Json& buffer = document["buffers"][0];
        bin = dataUriBytes(buffer["uri"].get<std::string>());
        buffer.erase("uri");
        buffer["byteLength"] = bin.size();
    }
    return glbContainer(document.dump(), bin);
}

Bytes encodePng(int width, int height, int channels, const Bytes& pixels) {
    Bytes out;
    auto append = [](void* context, void* data, int size) {
        auto* bytes = static_cast<const uint8_t*>(data);
        static_cast<Bytes*>(context)->insert(static_cast<Bytes*>(context)->end(), bytes, bytes + size);
    };
    if (!stbi_write_png_to_func(append, &out, width, height, channels, pixels.data(), width * channels)) {
        throw std::runtime_error("stbi_write_png_to_func failed");
    }
    return out;
}

GltfBuilder::GltfBuilder() { document_ = Json{{"asset", {{"version", "2.0"}}}}; }

int GltfBuilder::addView(const void* data, std::size_t size, int byteStride) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    Json view{{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", size}};
    if (byteStride != 0) view["byteStride"] = byteStride;
    const auto* bytes = static_cast<const uint8_t*>(data);
    bin_.insert(bin_.end(), bytes, bytes + size);
    document_["bufferViews"].push_back(view);
    return static_cast<int>(document_["bufferViews"].size() - 1);
}

int GltfBuilder::addAccessor(int view, int componentType, std::size_t count, const std::string& type, bool normalized,
                             std::size_t byteOffset) {
    Json accessor{{"componentType", componentType}, {"count", count}, {"type", type}};
    if (view >= 0) accessor["bufferView"] = view;
    if (byteOffset != 0) accessor["byteOffset"] = byteOffset;
    if (normalized) accessor["normalized"] = true;
    document_["accessors"].push_back(accessor);
    return static_cast<int>(document_["accessors"].size() - 1);
}

int GltfBuilder::addFloats(const std::vector<float>& values, const std::string& type) {
    const std::size_t components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    const int view = addView(values.data(), values.size() * sizeof(float));
    return addAccessor(view, 5126, values.size() / components, type);
}

int GltfBuilder::addIndices(const std::vector<uint16_t>& indices) {
    const int view = addView(indices.data(), indices.size() * sizeof(uint16_t));
    return addAccessor(view, 5123, indices.size(), "SCALAR");
}

int GltfBuilder::addMesh(const Json& attributes, int indices, int mode, int material) {
    Json primitive{{"attributes", attributes}};
    if (indices >= 0) primitive["indices"] = indices;
    if (mode >= 0) primitive["mode"] = mode;
    if (material >= 0) primitive["material"] = material;
    document_["meshes"].push_back(Json{{"primitives", Json::array({primitive})}});
    return static_cast<int>(document_["meshes"].size() - 1);
}

int GltfBuilder::addNode(const Json& node) {
    document_["nodes"].push_back(node);
    return static_cast<int>(document_["nodes"].size() - 1);
}

Json GltfBuilder::finish() const {
    Json document = document_;
    if (!bin_.empty()) {
        document["buffers"] = Json::array({Json{{"byteLength", bin_.size()},
                                                {"uri", dataUri("application/octet-stream", bin_)}}});
    }
    if (document.contains("nodes") && !document.contains("scenes")) {
        std::set<int> children;
        for (const auto& node : document["nodes"]) {
            if (node.contains("children")) {
                for (const auto& child : node["children"]) children.insert(child.get<int>());
            }
        }
        Json roots = Json::array();
        for (int i = 0; i < static_cast<int>(document["nodes"].size()); ++i) {
            if (!children.count(i)) roots.push_back(i);
        }
        document["scenes"] = Json::array({Json{{"nodes", roots}}});
        document["scene"] = 0;
    }
    return document;
}

Scene loadDocument(const Json& document, const std::string& name) {
    TempDir dir;
    if (name.ends_with(".glb")) writeBytes(dir.file(name), makeGlb(document));
    else writeJson(dir.file(name), document);
    return loadGltf(dir.file(name).string());
}

std::string loadErrorOf(const Json& document, const std::string& name) {
    try {
        (void)loadDocument(document, name);
    } catch (const LoadError& error) {
        return error.what();
    }
    return "(loaded)";
}

void declare(Json& document, const std::string& extension, bool required) {
    document["extensionsUsed"].push_back(extension);
    if (required) document["extensionsRequired"].push_back(extension);
}

std::size_t triangleCount(const Scene& scene) {
    std::size_t count = 0;
    for (const Mesh& mesh : scene.meshes)
        for (const Primitive& primitive : mesh.primitives) count += primitive.indices.size() / 3;
    return count;
}

TexturedTriangle::TexturedTriangle() {
    Json& document = builder.document();
    document["images"] = Json::array({Json{{"uri", dataUri("image/png", encodePng(1, 1, 4, {255, 255, 255, 255}))}}});
    document["textures"] = Json::array({Json{{"source", 0}}});
    builder.addNode(Json{{"mesh", builder.addMesh(Json{{"POSITION", positions}, {"TEXCOORD_0", uvs}}, -1, -1, 0)}});
}

} // namespace sw::scene::test
