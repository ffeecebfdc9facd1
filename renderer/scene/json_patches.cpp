#include "json_patches.hpp"

#include "checked_math.hpp"
#include "load_context.hpp"
#include "load_limits.hpp"
#include "meshopt_views.hpp"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string_view>

namespace sw::scene::detail {
namespace {

[[noreturn]] void failFile(const std::string& path, const std::string& problem) {
    throw LoadError(path + ": " + problem);
}

constexpr const char* kPlaceholderUri = "data:application/octet-stream;base64,AA==";
constexpr std::string_view kOctetStream = "data:application/octet-stream;base64,";

// The data URI prefixes tinygltf 2.7 recognises (IsDataURI); any other it reads as a path.
constexpr std::array<std::string_view, 7> kTinygltfDataUris{
    kOctetStream,
    "data:image/jpeg;base64,",
    "data:image/png;base64,",
    "data:image/bmp;base64,",
    "data:image/gif;base64,",
    "data:text/plain;base64,",
    "data:application/gltf-buffer;base64,",
};

bool startsWithData(const std::string& uri) {
    if (uri.size() < 5) return false;
    std::string scheme = uri.substr(0, 5);
    std::transform(scheme.begin(), scheme.end(), scheme.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return scheme == "data:";
}

std::string base64(const std::string& bytes) {
    static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t group = uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
        if (i + 1 < bytes.size()) group |= uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) group |= uint32_t(static_cast<unsigned char>(bytes[i + 2]));
        text += kDigits[(group >> 18) & 63];
        text += kDigits[(group >> 12) & 63];
        text += i + 1 < bytes.size() ? kDigits[(group >> 6) & 63] : '=';
        text += i + 2 < bytes.size() ? kDigits[group & 63] : '=';
    }
    return text;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// RFC 2397's other encoding: the bytes as they are, with %XX for any octet.
std::string percentDecode(const std::string& path, const std::string& element, std::string_view text) {
    std::string bytes;
    bytes.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            bytes += text[i];
            continue;
        }
        const int high = i + 2 < text.size() ? hexDigit(text[i + 1]) : -1;
        const int low = i + 2 < text.size() ? hexDigit(text[i + 2]) : -1;
        if (high < 0 || low < 0) failFile(path, element + ": a data URI with a '%' not followed by two hex digits");
        bytes += static_cast<char>(high * 16 + low);
        i += 2;
    }
    return bytes;
}

// True when the uri was rewritten.
bool patchDataUri(const std::string& path, const std::string& element, nlohmann::json& uri) {
    if (!uri.is_string()) return false;
    const std::string& text = uri.get_ref<const std::string&>();
    if (!startsWithData(text)) return false;
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) failFile(path, element + ": a data URI without a ','");
    const std::string_view header(text.data(), comma + 1);
    for (std::string_view known : kTinygltfDataUris)
        if (header == known) return false;
    constexpr std::string_view kBase64 = ";base64,";
    std::string ending(header.substr(header.size() >= kBase64.size() ? header.size() - kBase64.size() : 0));
    std::transform(ending.begin(), ending.end(), ending.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool isBase64 = ending == kBase64; // RFC 2397's tokens are case-insensitive
    const std::string payload = isBase64 ? text.substr(comma + 1)
                                         : base64(percentDecode(path, element, std::string_view(text).substr(comma + 1)));
    uri = std::string(kOctetStream) + payload;
    return true;
}

// "http://...", "file:///...": a scheme of two or more letters (one letter is a drive).
bool hasRemoteScheme(const std::string& uri) {
    const std::size_t colon = uri.find(':');
    if (colon == std::string::npos || colon < 2) return false;
    for (std::size_t i = 0; i < colon; ++i) {
        const auto c = static_cast<unsigned char>(uri[i]);
        if (!(std::isalpha(c) || (i > 0 && (std::isdigit(c) || c == '+' || c == '-' || c == '.')))) return false;
    }
    return !startsWithData(uri);
}

bool patchDataUris(const std::string& path, nlohmann::json& document, const char* arrayName) {
    if (!document.contains(arrayName) || !document[arrayName].is_array()) return false;
    bool patched = false;
    auto& array = document[arrayName];
    for (std::size_t i = 0; i < array.size(); ++i)
        if (array[i].is_object() && array[i].contains("uri"))
            patched |= patchDataUri(path, elementName(arrayName, i) + ".uri", array[i]["uri"]);
    return patched;
}

bool patchUnbackedBuffers(nlohmann::json& document, bool glbWithBin, JsonPatches& patches) {
    if (!document.contains("buffers") || !document["buffers"].is_array()) return false;
    auto& buffers = document["buffers"];
    const std::size_t before = patches.unbackedBuffers.size();
    for (std::size_t i = glbWithBin ? 1 : 0; i < buffers.size(); ++i) {
        auto& buffer = buffers[i];
        if (!buffer.is_object()) continue;
        std::string remote;
        if (buffer.contains("uri")) {
            if (!buffer["uri"].is_string() || !hasRemoteScheme(buffer["uri"].get<std::string>())) continue;
            remote = buffer["uri"].get<std::string>();
        }
        const auto& length = buffer.contains("byteLength") ? buffer["byteLength"] : nlohmann::json();
        if (!length.is_number_unsigned()) continue; // tinygltf names the problem
        patches.unbackedBuffers.push_back({i, length.get<uint64_t>(), remote});
        buffer["uri"] = kPlaceholderUri;
        buffer["byteLength"] = 1;
    }
    return patches.unbackedBuffers.size() != before;
}

bool hasNoBufferView(const nlohmann::json& accessors, const nlohmann::json& index) {
    if (!index.is_number_unsigned() || index.get<uint64_t>() >= accessors.size()) return false;
    const auto& accessor = accessors[index.get<std::size_t>()];
    return accessor.is_object() && !accessor.contains("bufferView");
}

bool holdViewlessIndices(nlohmann::json& document, JsonPatches& patches) {
    if (!document.contains("meshes") || !document["meshes"].is_array()) return false;
    if (!document.contains("accessors") || !document["accessors"].is_array()) return false;
    const auto& accessors = document["accessors"];
    auto& meshes = document["meshes"];
    const std::size_t before = patches.heldIndices.size();
    patches.primitivesPerMesh.assign(meshes.size(), 0);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        if (!meshes[m].is_object() || !meshes[m].contains("primitives") || !meshes[m]["primitives"].is_array())
            continue;
        auto& primitives = meshes[m]["primitives"];
        patches.primitivesPerMesh[m] = primitives.size();
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            auto& primitive = primitives[p];
            if (!primitive.is_object() || !primitive.contains("indices")) continue;
            if (!hasNoBufferView(accessors, primitive["indices"])) continue;
            patches.heldIndices.push_back({m, p, primitive["indices"].get<int>()});
            primitive.erase("indices");
        }
    }
    return patches.heldIndices.size() != before;
}

bool patchRemoteImages(nlohmann::json& document, JsonPatches& patches) {
    if (!document.contains("images") || !document["images"].is_array()) return false;
    auto& images = document["images"];
    bool patched = false;
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (!images[i].is_object() || !images[i].contains("uri") || !images[i]["uri"].is_string()) continue;
        const std::string uri = images[i]["uri"].get<std::string>();
        if (!hasRemoteScheme(uri)) continue;
        patches.remoteImages.emplace_back(i, uri);
        images[i]["uri"] = kPlaceholderUri; // undecodable: drawn white, with the reason restoreAfterTinygltf gives
        patched = true;
    }
    return patched;
}

// The properties glTF 2.0 and the extensions decoded here define as integers (indices,
// counts, enums); the values of `attributes` and `targets` objects are indices too.
constexpr std::array<std::string_view, 32> kIntegerProperties{
    "buffer", "bufferView", "byteLength", "byteOffset", "byteStride", "camera", "children", "componentType",
    "count", "index", "indices", "input", "inverseBindMatrices", "joints", "light", "magFilter", "material", "mesh",
    "minFilter", "mode", "node", "nodes", "output", "sampler", "scene", "skeleton", "skin", "source", "target",
    "texCoord", "wrapS", "wrapT"};

bool isIntegerProperty(std::string_view key) {
    return std::find(kIntegerProperties.begin(), kIntegerProperties.end(), key) != kIntegerProperties.end();
}

// A whole-number float (4.0) becomes the integer, where it is within what tinygltf reads
// an integer into (an int); anything else stays for tinygltf to judge.
bool asInteger(nlohmann::json& value) {
    if (!value.is_number_float()) return false;
    const double number = value.get<double>();
    if (!(number >= 0.0 && number <= 2147483647.0) || std::floor(number) != number) return false;
    value = static_cast<uint64_t>(number);
    return true;
}

bool asIntegers(nlohmann::json& value) {
    bool patched = false;
    if (value.is_array())
        for (auto& element : value) patched |= asInteger(element);
    else patched = asInteger(value);
    return patched;
}

// 4.0 where an integer belongs: JSON has one number type, and the validator accepts it;
// tinygltf refuses it. Only integer properties change, so a file without such a value is
// passed to tinygltf as it was written. Extras are the application's and stay as written.
bool integersWrittenAsFloats(nlohmann::json& value) {
    bool patched = false;
    if (value.is_object()) {
        for (auto& [key, member] : value.items()) {
            if (key == "extras") continue;
            if (isIntegerProperty(key)) patched |= asIntegers(member);
            else if (key == "attributes" && member.is_object())
                for (auto& [semantic, index] : member.items()) patched |= asInteger(index);
            else if (key == "targets" && member.is_array())
                for (auto& target : member)
                    if (target.is_object())
                        for (auto& [semantic, index] : target.items()) patched |= asInteger(index);
            if (member.is_object() || member.is_array()) patched |= integersWrittenAsFloats(member);
        }
    } else if (value.is_array()) {
        for (auto& element : value) patched |= integersWrittenAsFloats(element);
    }
    return patched;
}

bool patchUnknownAccessorTypes(nlohmann::json& document, JsonPatches& patches) {
    if (!document.contains("accessors") || !document["accessors"].is_array()) return false;
    static constexpr std::array<std::string_view, 7> kTypes{"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    auto& accessors = document["accessors"];
    bool patched = false;
    for (std::size_t i = 0; i < accessors.size(); ++i) {
        if (!accessors[i].is_object() || !accessors[i].contains("type") || !accessors[i]["type"].is_string()) continue;
        const std::string type = accessors[i]["type"].get<std::string>();
        if (std::find(kTypes.begin(), kTypes.end(), type) != kTypes.end()) continue;
        patches.unknownTypeAccessors.push_back(i);
        accessors[i]["type"] = "SCALAR";
        patched = true;
    }
    return patched;
}

} // namespace

JsonPatches patchJsonForTinygltf(const std::string& path, JsonSpan json, bool glbWithBin) {
    JsonPatches patches;
    nlohmann::json document = nlohmann::json::parse(json.data, json.data + json.size, nullptr, false);
    if (!document.is_object()) return patches; // tinygltf names the problem
    // Floats first: every patch below reads integers.
    bool patched = integersWrittenAsFloats(document);
    patched |= patchUnbackedBuffers(document, glbWithBin, patches);
    patched |= patchRemoteImages(document, patches);
    patched |= patchUnknownAccessorTypes(document, patches);
    patched |= holdViewlessIndices(document, patches);
    patched |= patchDataUris(path, document, "buffers");
    patched |= patchDataUris(path, document, "images");
    if (patched) patches.text = document.dump();
    return patches;
}

// A buffer with no data here (no uri, or one never fetched) gets zeros as far as its
// views reach, never past what it declares, and all such buffers together no more than
// the file limit, so a small file cannot claim gigabytes. EXT_meshopt_compression's
// fallback buffers are such (the decoder fills their views); any other view into one
// reads zeros, and says so.
void restoreAfterTinygltf(const std::string& path, tinygltf::Model& model, const JsonPatches& patches,
                          std::map<int, std::string>& undecodableImages, std::vector<std::string>& warnings) {
    uint64_t total = 0, zeroBytes = 0;
    std::vector<uint64_t> reaches;
    for (const auto& buffer : patches.unbackedBuffers) {
        if (buffer.index >= model.buffers.size()) failFile(path, "tinygltf read fewer buffers than the JSON holds");
        uint64_t reach = 0, zerosReach = 0;
        bool readAsZeros = false;
        for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
            const auto& view = model.bufferViews[v];
            if (view.buffer != static_cast<int>(buffer.index)) continue;
            const bool compressed = view.extensions.count(kMeshoptExtension) != 0;
            readAsZeros |= !compressed;
            const auto end = checkedAdd(view.byteOffset, view.byteLength);
            const uint64_t viewReach = std::min(end.value_or(buffer.byteLength), buffer.byteLength);
            reach = std::max(reach, viewReach);
            if (!compressed) zerosReach = std::max(zerosReach, viewReach);
        }
        zeroBytes += zerosReach;
        if (zeroBytes > kMaxZeroBytes)
            failFile(path, elementName("buffers", buffer.index) + ": " +
                               (buffer.remoteUri.empty() ? std::string("it has no data")
                                                         : "uri '" + buffer.remoteUri + "' is not read") +
                               ", and the views into such buffers would read " + std::to_string(zeroBytes) +
                               " bytes of zeros, over the " + std::to_string(kMaxZeroBytes) + "-byte limit");
        total += reach;
        if (total > kMaxFileBytes) {
            failFile(path, elementName("buffers", buffer.index) + ": the buffers without data need " +
                               std::to_string(total) + " bytes for their views, over the " +
                               std::to_string(kMaxFileBytes) + "-byte limit");
        }
        reaches.push_back(reach);
        const std::string element = path + ": " + elementName("buffers", buffer.index) + ": ";
        if (!buffer.remoteUri.empty())
            warnings.push_back(element + "uri '" + buffer.remoteUri +
                               "' is not read (the loader reads files beside the glTF only); its views read zeros");
        else if (readAsZeros)
            warnings.push_back(element + "no uri, and no extension provides its data; its views read zeros");
    }
    for (std::size_t i = 0; i < patches.unbackedBuffers.size(); ++i)
        model.buffers[patches.unbackedBuffers[i].index].data.assign(static_cast<std::size_t>(reaches[i]), 0);

    for (const auto& held : patches.heldIndices) {
        if (held.mesh >= model.meshes.size() ||
            model.meshes[held.mesh].primitives.size() != patches.primitivesPerMesh[held.mesh])
            failFile(path, elementName("meshes", held.mesh) +
                               ": tinygltf dropped a primitive (one without an 'attributes' object of accessor "
                               "indices), so its primitives cannot be matched to the file's");
        model.meshes[held.mesh].primitives[held.primitive].indices = held.accessor;
    }
    for (const std::size_t accessor : patches.unknownTypeAccessors)
        if (accessor < model.accessors.size()) model.accessors[accessor].type = -1; // unusable: its readers say so
    for (const auto& [image, uri] : patches.remoteImages)
        undecodableImages[static_cast<int>(image)] =
            "uri '" + uri + "' is not read (the loader reads files beside the glTF only)";
}

} // namespace sw::scene::detail
