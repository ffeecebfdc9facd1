#include "meshopt_views.hpp"

#include "checked_math.hpp"
#include "extension_fields.hpp"
#include "load_context.hpp"

#include <meshoptimizer.h>
#include <tiny_gltf.h>

#include <cstring>
#include <optional>

namespace sw::scene::detail {
namespace {

// meshoptimizer's vertex codec takes elements of 4 to 256 bytes in steps of 4.
constexpr uint64_t kMaxVertexStride = 256;

using Fail = ElementFailure;

void decodeView(const Fail& fail, tinygltf::Model& model, tinygltf::BufferView& view, const tinygltf::Value& extension) {
    if (!extension.IsObject()) fail("is not an object");
    const uint64_t sourceIndex = unsignedField(extension, "buffer", std::nullopt, fail);
    const uint64_t sourceOffset = unsignedField(extension, "byteOffset", 0, fail);
    const uint64_t sourceLength = unsignedField(extension, "byteLength", std::nullopt, fail);
    const uint64_t stride = unsignedField(extension, "byteStride", std::nullopt, fail);
    const uint64_t count = unsignedField(extension, "count", std::nullopt, fail);
    if (!extension.Has("mode")) fail("has no 'mode'");
    const std::string mode = stringField(extension, "mode", "", fail);
    const std::string filter = stringField(extension, "filter", "NONE", fail);

    if (sourceIndex >= model.buffers.size())
        fail("buffer " + std::to_string(sourceIndex) + " out of range (" + std::to_string(model.buffers.size()) +
             " buffers)");
    const auto& source = model.buffers[sourceIndex].data;
    const auto sourceEnd = checkedAdd(sourceOffset, sourceLength);
    if (!sourceEnd || *sourceEnd > source.size())
        fail("byteOffset " + std::to_string(sourceOffset) + " + byteLength " + std::to_string(sourceLength) +
             " exceeds buffer " + std::to_string(sourceIndex) + " (" + std::to_string(source.size()) + " bytes)");

    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        fail("the view's buffer " + std::to_string(view.buffer) + " is out of range");
    auto& target = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    const auto decodedBytes = checkedMul(count, stride);
    const auto targetEnd = decodedBytes ? checkedAdd(view.byteOffset, *decodedBytes) : std::nullopt;
    if (!decodedBytes || *decodedBytes > view.byteLength || !targetEnd || *targetEnd > target.size())
        fail("count " + std::to_string(count) + " x byteStride " + std::to_string(stride) +
             " does not fit the view's " + std::to_string(view.byteLength) + " bytes in buffer " +
             std::to_string(view.buffer) + " (" + std::to_string(target.size()) + " bytes)");

    if (sourceIndex == static_cast<uint64_t>(view.buffer) && sourceOffset < *targetEnd && view.byteOffset < *sourceEnd)
        fail("the compressed bytes overlap the view they decode into");
    // The filters read 16-bit words in place.
    if (filter != "NONE" && view.byteOffset % 4 != 0)
        fail("a filtered view must start on a 4-byte boundary, not at byteOffset " + std::to_string(view.byteOffset));

    unsigned char* destination = target.data() + view.byteOffset;
    const unsigned char* compressed = source.data() + sourceOffset;
    const auto size = static_cast<std::size_t>(sourceLength);
    const auto elements = static_cast<std::size_t>(count);
    int result = 0;
    if (mode == "ATTRIBUTES") {
        if (stride == 0 || stride % 4 != 0 || stride > kMaxVertexStride)
            fail("ATTRIBUTES needs a byteStride of 4 to 256 in steps of 4, not " + std::to_string(stride));
        result = meshopt_decodeVertexBuffer(destination, elements, stride, compressed, size);
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4) fail(mode + " needs a byteStride of 2 or 4, not " + std::to_string(stride));
        if (mode == "TRIANGLES" && count % 3 != 0)
            fail("TRIANGLES with a count of " + std::to_string(count) + ", not a multiple of 3");
        result = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(destination, elements, stride, compressed, size)
                                     : meshopt_decodeIndexSequence(destination, elements, stride, compressed, size);
    } else {
        fail("unknown mode '" + mode + "' (ATTRIBUTES, TRIANGLES or INDICES)");
    }
    if (result != 0) fail(mode + " data is damaged (meshoptimizer error " + std::to_string(result) + ")");

    if (filter == "NONE") return;
    if (mode != "ATTRIBUTES") fail("filter " + filter + " on " + mode + " data");
    if (filter == "OCTAHEDRAL") {
        if (stride != 4 && stride != 8) fail("OCTAHEDRAL needs a byteStride of 4 or 8, not " + std::to_string(stride));
        meshopt_decodeFilterOct(destination, elements, stride);
    } else if (filter == "QUATERNION") {
        if (stride != 8) fail("QUATERNION needs a byteStride of 8, not " + std::to_string(stride));
        meshopt_decodeFilterQuat(destination, elements, stride);
    } else if (filter == "EXPONENTIAL") {
        meshopt_decodeFilterExp(destination, elements, stride); // any multiple of 4, checked above
    } else {
        fail("unknown filter '" + filter + "' (NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL)");
    }
}

} // namespace

void decodeMeshoptViews(const std::string& path, tinygltf::Model& model) {
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        auto& view = model.bufferViews[i];
        const auto extension = view.extensions.find(kMeshoptExtension);
        if (extension == view.extensions.end()) continue;
        decodeView(Fail{path, elementName("bufferViews", i) + ".extensions." + kMeshoptExtension}, model, view,
                   extension->second);
    }
}

} // namespace sw::scene::detail
