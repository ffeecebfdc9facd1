#include "accessor_reader.hpp"

#include "checked_math.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <type_traits>

namespace sw::scene::detail {
namespace {

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0; // INT (5124) and DOUBLE (5130) are not glTF 2.0 component types
    }
}

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

const char* typeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "unknown type";
    }
}

bool componentAllowed(ComponentRule rule, int componentType, bool normalized, bool quantization) {
    if (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) return true;
    const bool unsignedSmall = componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                               componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    const bool signedSmall =
        componentType == TINYGLTF_COMPONENT_TYPE_BYTE || componentType == TINYGLTF_COMPONENT_TYPE_SHORT;
    switch (rule) {
    case ComponentRule::FloatOnly: return false;
    case ComponentRule::Position: return quantization && (unsignedSmall || signedSmall);
    case ComponentRule::Direction: return quantization && signedSmall && normalized;
    case ComponentRule::TexCoord:
        return (unsignedSmall && normalized) || (quantization && (unsignedSmall || signedSmall));
    case ComponentRule::Weights: return unsignedSmall && normalized;
    case ComponentRule::Rotation: return (unsignedSmall || signedSmall) && normalized;
    }
    return false;
}

// Where one run of elements (the accessor's, or a sparse index/value array) lives.
struct ElementRange {
    const uint8_t* data = nullptr; // nullptr: no storage, elements read as zero
    uint64_t stride = 0;
    uint64_t count = 0;
    int componentType = 0;
    int components = 0;
};

const tinygltf::Accessor& accessorAt(const LoadContext& context, int accessorIndex, const std::string& user) {
    const auto& accessors = context.model->accessors;
    if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= accessors.size()) {
        context.fail(user, "accessor " + std::to_string(accessorIndex) + " out of range (" +
                               std::to_string(accessors.size()) + " accessors)");
    }
    return accessors[static_cast<std::size_t>(accessorIndex)];
}

// Checks buffer view `viewIndex` lies inside its buffer and returns its first byte.
const uint8_t* checkedViewData(const LoadContext& context, int viewIndex, const std::string& user,
                               uint64_t& viewLength, uint64_t& viewStride) {
    const auto& views = context.model->bufferViews;
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= views.size()) {
        context.fail(user, "bufferView " + std::to_string(viewIndex) + " out of range (" +
                               std::to_string(views.size()) + " bufferViews)");
    }
    const auto& view = views[static_cast<std::size_t>(viewIndex)];
    const std::string element = elementName("bufferViews", static_cast<std::size_t>(viewIndex));
    const auto& buffers = context.model->buffers;
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= buffers.size()) {
        context.fail(element, "buffer " + std::to_string(view.buffer) + " out of range (" +
                                  std::to_string(buffers.size()) + " buffers)");
    }
    const auto& buffer = buffers[static_cast<std::size_t>(view.buffer)];
    const auto end = checkedAdd(view.byteOffset, view.byteLength);
    if (!end || *end > buffer.data.size()) {
        context.fail(element, "offset " + std::to_string(view.byteOffset) + " + length " +
                                  std::to_string(view.byteLength) + " exceeds buffer " + std::to_string(view.buffer) +
                                  " (" + std::to_string(buffer.data.size()) + " bytes)");
    }
    viewLength = view.byteLength;
    viewStride = view.byteStride;
    return buffer.data.data() + view.byteOffset;
}

// Checks `count` elements of `elementSize` bytes at `offset` (with the view's
// stride, 0 meaning tightly packed) fit in the view.
ElementRange checkedRange(const LoadContext& context, const std::string& element, int viewIndex, uint64_t offset,
                          uint64_t count, int componentType, int components, bool useViewStride) {
    const uint64_t elementSize = uint64_t(componentSize(componentType)) * uint64_t(components);
    uint64_t viewLength = 0, viewStride = 0;
    const uint8_t* viewData = checkedViewData(context, viewIndex, element, viewLength, viewStride);
    if (!useViewStride) viewStride = 0;
    if (viewStride != 0 && viewStride < elementSize) {
        context.fail(element, "bufferView " + std::to_string(viewIndex) + " byteStride " + std::to_string(viewStride) +
                                  " is smaller than the element size " + std::to_string(elementSize));
    }
    const uint64_t stride = viewStride != 0 ? viewStride : elementSize;
    const auto firstEnd = checkedAdd(offset, elementSize);
    if (!firstEnd || *firstEnd > viewLength) {
        context.fail(element, "byteOffset " + std::to_string(offset) + " is past the end of bufferView " +
                                  std::to_string(viewIndex) + " (" + std::to_string(viewLength) + " bytes)");
    }
    const auto span = checkedMul(stride, count - 1);
    const auto needed = span ? checkedAdd(*span, *firstEnd) : std::nullopt;
    if (!needed || *needed > viewLength) {
        context.fail(element, "count " + std::to_string(count) + " exceeds bufferView " + std::to_string(viewIndex) +
                                  " (" + std::to_string(viewLength) + " bytes; needs " +
                                  (needed ? std::to_string(*needed) : std::string("more than 2^64")) +
                                  " with byteOffset " + std::to_string(offset) + ", stride " + std::to_string(stride) +
                                  ")");
    }
    return {viewData + offset, stride, count, componentType, components};
}

// One component of type T; normalized integers map to [0, 1] or [-1, 1] (glTF 3.11).
template <typename T> double readScalar(const uint8_t* at, bool normalized) {
    T value;
    std::memcpy(&value, at, sizeof value);
    if constexpr (std::is_integral_v<T>) {
        if (normalized) return std::max(double(value) / double(std::numeric_limits<T>::max()), -1.0);
    }
    return double(value);
}

double readComponent(const uint8_t* at, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return readScalar<int8_t>(at, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return readScalar<uint8_t>(at, normalized);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return readScalar<int16_t>(at, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return readScalar<uint16_t>(at, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return readScalar<uint32_t>(at, false); // never normalized in glTF
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return readScalar<float>(at, false);
    default: return 0.0;
    }
}

// Reads the accessor (base data, then sparse substitutions), each component converted to T.
template <typename T>
std::vector<T> readAccessor(const LoadContext& context, int accessorIndex, const std::string& user,
                            bool honourNormalized) {
    const auto& accessor = accessorAt(context, accessorIndex, user);
    const std::string element = elementName("accessors", static_cast<std::size_t>(accessorIndex));
    const int components = componentCount(accessor.type);
    const int size = componentSize(accessor.componentType);
    if (components == 0) context.fail(element, "unknown type " + std::to_string(accessor.type));
    if (size == 0) context.fail(element, "invalid componentType " + std::to_string(accessor.componentType));
    if (accessor.count == 0) context.fail(element, "count is 0");
    const uint64_t count = accessor.count;

    ElementRange base{};
    base.count = count;
    base.componentType = accessor.componentType;
    base.components = components;
    if (accessor.bufferView >= 0) {
        base = checkedRange(context, element, accessor.bufferView, accessor.byteOffset, count, accessor.componentType,
                            components, true);
    } else if (count > kMaxElementsWithoutStorage) {
        context.fail(element, "count " + std::to_string(count) + " without a bufferView exceeds the limit of " +
                                  std::to_string(kMaxElementsWithoutStorage));
    }

    const auto totalComponents = checkedMul(count, uint64_t(components));
    if (!totalComponents) context.fail(element, "count " + std::to_string(count) + " overflows");
    std::vector<T> values(static_cast<std::size_t>(*totalComponents), T{});
    const bool normalized = honourNormalized && accessor.normalized;
    if (base.data) {
        for (uint64_t i = 0; i < count; ++i) {
            const uint8_t* at = base.data + i * base.stride;
            for (int c = 0; c < components; ++c) {
                values[i * uint64_t(components) + uint64_t(c)] =
                    static_cast<T>(readComponent(at + c * size, accessor.componentType, normalized));
            }
        }
    }

    if (accessor.sparse.isSparse) {
        const auto& sparse = accessor.sparse;
        const std::string sparseElement = element + ".sparse";
        if (sparse.count < 1 || uint64_t(sparse.count) > count) {
            context.fail(sparseElement, "count " + std::to_string(sparse.count) + " outside 1.." +
                                            std::to_string(count));
        }
        const int indexType = sparse.indices.componentType;
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            context.fail(sparseElement + ".indices", "invalid componentType " + std::to_string(indexType));
        }
        if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
            context.fail(sparseElement, "negative byteOffset");
        }
        const uint64_t sparseCount = uint64_t(sparse.count);
        // Sparse arrays are always tightly packed (the spec forbids byteStride there).
        const ElementRange indices =
            checkedRange(context, sparseElement + ".indices", sparse.indices.bufferView,
                         uint64_t(sparse.indices.byteOffset), sparseCount, indexType, 1, false);
        const ElementRange substitutes =
            checkedRange(context, sparseElement + ".values", sparse.values.bufferView,
                         uint64_t(sparse.values.byteOffset), sparseCount, accessor.componentType, components, false);
        for (uint64_t i = 0; i < sparseCount; ++i) {
            const auto target = static_cast<uint64_t>(readComponent(indices.data + i * indices.stride, indexType, false));
            if (target >= count) {
                context.fail(sparseElement + ".indices", "index " + std::to_string(target) + " at position " +
                                                             std::to_string(i) + " >= count " + std::to_string(count));
            }
            const uint8_t* at = substitutes.data + i * substitutes.stride;
            for (int c = 0; c < components; ++c) {
                values[target * uint64_t(components) + uint64_t(c)] =
                    static_cast<T>(readComponent(at + c * size, accessor.componentType, normalized));
            }
        }
    }
    return values;
}

} // namespace

uint64_t accessorCount(const LoadContext& context, int accessorIndex, const std::string& user) {
    return accessorAt(context, accessorIndex, user).count;
}

void requireCountWithin(const LoadContext& context, int accessorIndex, const std::string& user, uint64_t limit,
                        const char* what) {
    const uint64_t count = accessorCount(context, accessorIndex, user);
    if (count > limit)
        context.fail(elementName("accessors", static_cast<std::size_t>(accessorIndex)),
                     "count " + std::to_string(count) + " for " + user + " is over the limit of " +
                         std::to_string(limit) + " " + what);
}

std::vector<float> readFloatAccessor(const LoadContext& context, int accessorIndex, const std::string& user,
                                     int requiredType, ComponentRule rule) {
    const auto& accessor = accessorAt(context, accessorIndex, user);
    const std::string element = elementName("accessors", static_cast<std::size_t>(accessorIndex));
    if (accessor.type != requiredType) {
        context.fail(element, std::string("type ") + typeName(accessor.type) + " is not " + typeName(requiredType) +
                                  " as " + user + " requires");
    }
    if (!componentAllowed(rule, accessor.componentType, accessor.normalized, context.meshQuantization)) {
        const bool quantizedWouldAllow = componentAllowed(rule, accessor.componentType, accessor.normalized, true);
        context.fail(element, "componentType " + std::to_string(accessor.componentType) +
                                  (accessor.normalized ? " (normalized)" : "") + " is not allowed for " + user +
                                  (quantizedWouldAllow ? " unless the file declares KHR_mesh_quantization" : ""));
    }
    return readAccessor<float>(context, accessorIndex, user, true);
}

std::vector<uint32_t> readJointAccessor(const LoadContext& context, int accessorIndex, const std::string& user) {
    const auto& accessor = accessorAt(context, accessorIndex, user);
    const std::string element = elementName("accessors", static_cast<std::size_t>(accessorIndex));
    if (accessor.type != TINYGLTF_TYPE_VEC4)
        context.fail(element, std::string("type ") + typeName(accessor.type) + " is not VEC4 as " + user + " requires");
    const int ct = accessor.componentType;
    if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        context.fail(element, "componentType " + std::to_string(ct) + " is not unsigned byte or short as " + user + " requires");
    return readAccessor<uint32_t>(context, accessorIndex, user, false);
}

std::vector<float> readMatrixAccessor(const LoadContext& context, int accessorIndex, const std::string& user) {
    return readFloatAccessor(context, accessorIndex, user, TINYGLTF_TYPE_MAT4, ComponentRule::FloatOnly);
}

std::vector<uint32_t> readIndexAccessor(const LoadContext& context, int accessorIndex, const std::string& user) {
    const auto& accessor = accessorAt(context, accessorIndex, user);
    const std::string element = elementName("accessors", static_cast<std::size_t>(accessorIndex));
    if (accessor.type != TINYGLTF_TYPE_SCALAR) {
        context.fail(element, std::string("type ") + typeName(accessor.type) + " is not SCALAR as indices require");
    }
    const int ct = accessor.componentType;
    if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        context.fail(element, "componentType " + std::to_string(ct) + " is not an unsigned integer as indices require");
    }
    // Indices are never normalized; read them as raw integers whatever the flag says.
    return readAccessor<uint32_t>(context, accessorIndex, user, false);
}

} // namespace sw::scene::detail
