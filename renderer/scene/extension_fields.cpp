#include "extension_fields.hpp"

#include <tiny_gltf.h>

namespace sw::scene::detail {

uint64_t unsignedField(const tinygltf::Value& object, const char* name, std::optional<uint64_t> fallback,
                       const ElementFailure& fail) {
    if (!object.Has(name)) {
        if (!fallback) fail(std::string("has no '") + name + "'");
        return *fallback;
    }
    const tinygltf::Value& value = object.Get(name);
    const double number = value.IsNumber() ? value.GetNumberAsDouble() : -1.0;
    if (!(number >= 0.0 && number <= 9.0e15) || number != static_cast<double>(static_cast<uint64_t>(number)))
        fail(std::string("'") + name + "' is not a non-negative integer");
    return static_cast<uint64_t>(number);
}

std::string stringField(const tinygltf::Value& object, const char* name, const char* fallback, const ElementFailure& fail) {
    if (!object.Has(name)) return fallback;
    const tinygltf::Value& value = object.Get(name);
    if (!value.IsString()) fail(std::string("'") + name + "' is not a string");
    return value.Get<std::string>();
}

} // namespace sw::scene::detail
