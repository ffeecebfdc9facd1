#include "gltf_extensions.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <string>

namespace sw::scene::detail {
namespace {

using enum ExtensionSupport;

constexpr std::string_view kPbrOnly = "refines a metallic-roughness BRDF that no tier evaluates: every tier lights "
                                      "with Blinn-Phong derived from the core material";

constexpr std::array kExtensions{
    KnownExtension{"KHR_lights_punctual", Decoded, "directional, point and spot lights"},
    KnownExtension{"KHR_mesh_quantization", Decoded,
                   "integer positions, normals, tangents and UVs, dequantized on load (the node's transform "
                   "holds the scale)"},
    KnownExtension{"EXT_meshopt_compression", Decoded,
                   "meshoptimizer-compressed buffer views, decoded on load by libmeshoptimizer"},
    KnownExtension{"KHR_texture_transform", Decoded,
                   "a UV offset, rotation and scale per texture, applied to the primitive's UVs on load"},
    KnownExtension{"KHR_materials_emissive_strength", Decoded, "a multiplier on emissiveFactor"},
    KnownExtension{"KHR_materials_unlit", Decoded, "the base colour drawn without light, at every tier (shaders/unlit.*)"},
    KnownExtension{"KHR_materials_specular", Ignored, kPbrOnly},
    KnownExtension{"KHR_materials_ior", Ignored, kPbrOnly},
    KnownExtension{"KHR_materials_clearcoat", Ignored, kPbrOnly},
    KnownExtension{"KHR_materials_sheen", Ignored, kPbrOnly},
    KnownExtension{"KHR_materials_iridescence", Ignored, kPbrOnly},
    KnownExtension{"KHR_materials_anisotropy", Ignored, kPbrOnly},
    KnownExtension{"KHR_materials_transmission", Ignored,
                   "no tier refracts: the material draws as its core alpha mode says"},
    KnownExtension{"KHR_materials_volume", Ignored, "no tier refracts or absorbs through a volume"},
    KnownExtension{"KHR_materials_variants", Ignored, "the primitives' default materials are drawn"},
    KnownExtension{"KHR_xmp_json_ld", Ignored, "metadata only"},
    KnownExtension{"KHR_texture_basisu", Ignored,
                   "the texture's core `source`, which the extension requires as a fallback when it is "
                   "not required itself, is drawn"},
    KnownExtension{"EXT_texture_webp", Decoded,
                   "WebP images, decoded on load by libwebp; the texture's core `source` is drawn where the WebP "
                   "image cannot be decoded"},
    KnownExtension{"KHR_draco_mesh_compression", Decoded,
                   "Draco-compressed primitives, decoded on load by libdraco into the accessors' own types"},
    KnownExtension{"EXT_mesh_gpu_instancing", Refused,
                   "no instancing: an instanced node would draw one instance at its own transform"},
};

const KnownExtension* find(std::string_view name) {
    const auto it = std::find_if(kExtensions.begin(), kExtensions.end(),
                                 [&](const KnownExtension& known) { return known.name == name; });
    return it == kExtensions.end() ? nullptr : &*it;
}

} // namespace

std::span<const KnownExtension> knownExtensions() { return kExtensions; }

void checkExtensions(const LoadContext& context) {
    const auto& model = *context.model;
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i) {
        const std::string& name = model.extensionsRequired[i];
        const KnownExtension* known = find(name);
        if (known && known->support == Decoded) continue;
        std::string problem = name + " is required and ";
        if (!known) problem += "not known here";
        else if (known->support == Ignored) problem += "only ignored here, which a file that requires it forbids";
        else problem += "not supported: " + std::string(known->why);
        context.fail(elementName("extensionsRequired", i), problem);
    }
    for (std::size_t i = 0; i < model.extensionsUsed.size(); ++i) {
        const std::string& name = model.extensionsUsed[i];
        const KnownExtension* known = find(name);
        if (!known) context.warn(elementName("extensionsUsed", i), name + " is not known here; ignored");
        else if (known->support == Refused)
            context.warn(elementName("extensionsUsed", i), name + " is not supported (" + std::string(known->why) +
                                                               "); the file is drawn without it");
    }
}

bool usesExtension(const LoadContext& context, std::string_view name) {
    const auto& used = context.model->extensionsUsed;
    return std::find(used.begin(), used.end(), name) != used.end();
}

} // namespace sw::scene::detail
