#pragma once
// Every glTF extension the loader knows, in one table: decoded into the scene,
// ignored (and why that loses nothing the renderer draws), or refused. docs/gltf.md
// is this table in prose.
#include "load_context.hpp"

#include <span>
#include <string_view>

namespace sw::scene::detail {

enum class ExtensionSupport {
    Decoded, // read into the scene
    Ignored, // safe to skip: the renderer has nothing it would change
    Refused, // a file that requires it cannot be drawn here
};

struct KnownExtension {
    std::string_view name;
    ExtensionSupport support;
    std::string_view why; // what it is, and for Ignored/Refused why that is the right call
};

std::span<const KnownExtension> knownExtensions();

// Refuses a file whose extensionsRequired names an extension that is not Decoded,
// naming it; warns once for each used extension the table does not know.
void checkExtensions(const LoadContext& context);

bool usesExtension(const LoadContext& context, std::string_view name);

} // namespace sw::scene::detail
