#include "texture_transform.hpp"

#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <optional>

namespace sw::scene::detail {
namespace {

constexpr const char* kExtension = "KHR_texture_transform";

glm::vec2 pairField(const LoadContext& context, const std::string& element, const tinygltf::Value& transform,
                    const char* name, glm::vec2 fallback) {
    if (!transform.Has(name)) return fallback;
    const tinygltf::Value& value = transform.Get(name);
    if (!value.IsArray() || value.ArrayLen() != 2 || !value.Get(0).IsNumber() || !value.Get(1).IsNumber())
        context.fail(element, std::string("'") + name + "' is not two numbers");
    const glm::vec2 pair(value.Get(0).GetNumberAsDouble(), value.Get(1).GetNumberAsDouble());
    if (!std::isfinite(pair.x) || !std::isfinite(pair.y)) context.fail(element, std::string("'") + name + "' is not finite");
    return pair;
}

// glTF's order: the UV is scaled, then rotated (counter-clockwise in UV space, which is
// clockwise on the image as v points down), then offset.
std::optional<glm::mat3> transformOf(const LoadContext& context, const std::string& textureElement,
                                     const tinygltf::ExtensionMap& extensions, int texCoord) {
    const auto it = extensions.find(kExtension);
    if (it == extensions.end()) return std::nullopt;
    const std::string element = textureElement + ".extensions." + kExtension;
    const tinygltf::Value& transform = it->second;
    if (!transform.IsObject()) context.fail(element, "is not an object");
    const glm::vec2 offset = pairField(context, element, transform, "offset", glm::vec2(0.0f));
    const glm::vec2 scale = pairField(context, element, transform, "scale", glm::vec2(1.0f));
    double rotation = 0.0;
    if (transform.Has("rotation")) {
        const tinygltf::Value& value = transform.Get("rotation");
        if (!value.IsNumber() || !std::isfinite(value.GetNumberAsDouble()))
            context.fail(element, "'rotation' is not a finite number");
        rotation = value.GetNumberAsDouble();
    }
    // The override, where it is given, names the set the texture reads.
    const int set = transform.Has("texCoord") && transform.Get("texCoord").IsNumber()
                        ? transform.Get("texCoord").GetNumberAsInt()
                        : texCoord;
    if (set != 0)
        context.warn(element, "texCoord " + std::to_string(set) + " is not used: every texture is drawn with TEXCOORD_0");
    const float c = static_cast<float>(std::cos(rotation));
    const float s = static_cast<float>(std::sin(rotation));
    // translation x rotation x scale, column by column; the extension's own example (offset
    // [0, 1], a quarter turn, half scale: the lower left quadrant) pins the rotation's sign.
    return glm::mat3(glm::vec3(c * scale.x, -s * scale.x, 0.0f), glm::vec3(s * scale.y, c * scale.y, 0.0f),
                     glm::vec3(offset, 1.0f));
}

} // namespace

glm::mat3 materialUvTransform(const LoadContext& context, const std::string& element, const tinygltf::Material& material) {
    struct Reference {
        const char* name;
        int index;
        const tinygltf::ExtensionMap* extensions;
        int texCoord;
    };
    const auto& pbr = material.pbrMetallicRoughness;
    const std::array references{
        Reference{"pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index, &pbr.baseColorTexture.extensions,
                  pbr.baseColorTexture.texCoord},
        Reference{"normalTexture", material.normalTexture.index, &material.normalTexture.extensions,
                  material.normalTexture.texCoord},
        Reference{"emissiveTexture", material.emissiveTexture.index, &material.emissiveTexture.extensions,
                  material.emissiveTexture.texCoord},
    };
    std::optional<glm::mat3> chosen;
    const char* chosenName = nullptr;
    for (const Reference& reference : references) {
        if (reference.index < 0) continue;
        const std::string textureElement = element + "." + reference.name;
        const glm::mat3 map = transformOf(context, textureElement, *reference.extensions, reference.texCoord)
                                  .value_or(glm::mat3(1.0f));
        if (!chosen) {
            chosen = map;
            chosenName = reference.name;
        } else if (map != *chosen) {
            context.warn(textureElement, std::string(kExtension) + " differs from " + chosenName +
                                             "'s, which it is drawn with (a material has one UV map here)");
        }
    }
    return chosen.value_or(glm::mat3(1.0f));
}

} // namespace sw::scene::detail
