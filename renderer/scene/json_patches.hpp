#pragma once
// What glTF 2.0 allows and tinygltf 2.7 refuses or misreads, patched in the JSON before
// tinygltf parses it and put back in the parsed model after:
// - a buffer without a uri (beyond a GLB's BIN chunk): tinygltf refuses one in a .gltf and
//   reads a GLB's as the BIN chunk again. EXT_meshopt_compression's fallback buffers are
//   such; each gets a one-byte placeholder, and zeros after as far as its views reach.
// - an index accessor without a bufferView (all zeros, or KHR_draco_mesh_compression's
//   decoded indices): tinygltf refuses the primitive. The `indices` is held aside and put
//   back.
// - a data URI whose media type tinygltf does not list (image/webp, image/ktx2, a type
//   with parameters), or that is percent-encoded rather than base64: tinygltf takes it
//   for a file name. It is read as base64 application/octet-stream; images are
//   recognised by their bytes, not the media type.
// - a buffer or image whose uri names another scheme (http:, https:): never fetched; a
//   buffer reads as zeros and an image draws white, each with a warning.
// - a buffer without a uri that no extension fills, in a .gltf: its views read zeros,
//   with a warning (the validator cannot tell; the data is simply not there), within
//   kMaxZeroBytes for all such buffers.
// - an integer written as a float (4.0): tinygltf refuses it where it wants an integer.
// - an accessor type tinygltf does not know: the accessor becomes unusable, not the
//   file; only a primitive or animation that reads it fails.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tinygltf {
class Model;
}

namespace sw::scene::detail {

struct JsonSpan {
    const char* data = nullptr;
    std::size_t size = 0;
};

struct JsonPatches {
    struct UnbackedBuffer {
        std::size_t index = 0;
        uint64_t byteLength = 0;
        std::string remoteUri; // the uri not fetched, or empty for a buffer without one
    };
    struct HeldIndices {
        std::size_t mesh = 0;
        std::size_t primitive = 0;
        int accessor = -1;
    };
    std::string text; // the patched JSON; empty when nothing needed patching
    std::vector<UnbackedBuffer> unbackedBuffers;
    std::vector<HeldIndices> heldIndices;
    // Per mesh, the primitives the JSON lists: tinygltf drops one without attributes
    // silently, which would put held indices back on the wrong primitive.
    std::vector<std::size_t> primitivesPerMesh;
    std::vector<std::pair<std::size_t, std::string>> remoteImages; // index, the uri not fetched
    std::vector<std::size_t> unknownTypeAccessors;
};

// Throws LoadError("<path>: ...") for a data URI without a ',' or with a bad %XX.
JsonPatches patchJsonForTinygltf(const std::string& path, JsonSpan json, bool glbWithBin);

// After tinygltf: the buffers without data get zeros as far as their views reach (1 GiB in
// all at most), the held indices go back, unknown accessor types become -1, and what
// was not fetched is in `undecodableImages` and `warnings` ("<path>: <element>: ...").
void restoreAfterTinygltf(const std::string& path, tinygltf::Model& model, const JsonPatches& patches,
                          std::map<int, std::string>& undecodableImages, std::vector<std::string>& warnings);

} // namespace sw::scene::detail
