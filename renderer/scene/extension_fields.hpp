#pragma once
// Fields of an extension object that tinygltf leaves as a tinygltf::Value, read with
// the element named in the error: an out-of-range or mistyped field is a LoadError,
// never a default taken silently.
#include "load_context.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace tinygltf {
class Value;
}

namespace sw::scene::detail {

// A non-negative integer below 2^53; `fallback` when absent, or a failure when there is none.
uint64_t unsignedField(const tinygltf::Value& object, const char* name, std::optional<uint64_t> fallback,
                       const ElementFailure& fail);
std::string stringField(const tinygltf::Value& object, const char* name, const char* fallback,
                        const ElementFailure& fail);

} // namespace sw::scene::detail
