#include "extras_json.hpp"

#include <nlohmann/json.hpp>

namespace sw::scene::detail {
namespace {

// Depth is bounded: parseGltfDocument rejects documents nested deeper than 256.
nlohmann::json toJson(const tinygltf::Value& value) {
    switch (value.Type()) {
    case tinygltf::BOOL_TYPE: return value.Get<bool>();
    case tinygltf::INT_TYPE: return value.Get<int>();
    case tinygltf::REAL_TYPE: return value.Get<double>();
    case tinygltf::STRING_TYPE: return value.Get<std::string>();
    case tinygltf::ARRAY_TYPE: {
        nlohmann::json array = nlohmann::json::array();
        for (std::size_t i = 0; i < value.ArrayLen(); ++i) array.push_back(toJson(value.Get(static_cast<int>(i))));
        return array;
    }
    case tinygltf::OBJECT_TYPE: {
        nlohmann::json object = nlohmann::json::object();
        for (const std::string& key : value.Keys()) object[key] = toJson(value.Get(key));
        return object;
    }
    default: return nullptr; // null, and binary (which JSON cannot carry)
    }
}

} // namespace

std::string extrasToJson(const tinygltf::Value& extras) {
    if (extras.Type() == tinygltf::NULL_TYPE) return {};
    // Replace rather than throw on invalid UTF-8: the loader must not fail on a comment.
    return toJson(extras).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

} // namespace sw::scene::detail
