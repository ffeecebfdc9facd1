#include "material_conversion.hpp"

#include "extension_fields.hpp"
#include "image_loading.hpp"
#include "webp_images.hpp"
#include "texture_transform.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sw::scene::detail {
namespace {

void checkIndex(const LoadContext& context, const std::string& element, const char* what, int index,
                std::size_t available, const char* plural) {
    if (index < 0 || static_cast<std::size_t>(index) >= available) {
        context.fail(element, std::string(what) + " " + std::to_string(index) + " out of range (" +
                                  std::to_string(available) + " " + plural + ")");
    }
}

// A texture reference that is absent (-1) stays -1; anything else must exist.
int textureReference(const LoadContext& context, const std::string& element, int index) {
    if (index == -1) return -1;
    checkIndex(context, element, "texture", index, context.model->textures.size(), "textures");
    return index;
}

Filter magnification(const LoadContext& context, const std::string& element, int gl) {
    switch (gl) {
    case -1: // unspecified: the renderer's choice
    case TINYGLTF_TEXTURE_FILTER_LINEAR: return Filter::Linear;
    case TINYGLTF_TEXTURE_FILTER_NEAREST: return Filter::Nearest;
    default: context.fail(element, "unknown magFilter " + std::to_string(gl));
    }
}

void applyMinification(const LoadContext& context, const std::string& element, int gl, Sampler& sampler) {
    switch (gl) {
    case -1:
        sampler.minFilter = Filter::Linear;
        sampler.mipFilter = Filter::Linear;
        sampler.useMipmaps = true;
        return;
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
        sampler.minFilter = gl == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::Nearest : Filter::Linear;
        sampler.useMipmaps = false;
        return;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
        sampler.minFilter = (gl == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST ||
                             gl == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR)
                                ? Filter::Linear
                                : Filter::Nearest;
        sampler.mipFilter = (gl == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR ||
                             gl == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR)
                                ? Filter::Linear
                                : Filter::Nearest;
        sampler.useMipmaps = true;
        return;
    default: context.fail(element, "unknown minFilter " + std::to_string(gl));
    }
}

Wrap wrapMode(const LoadContext& context, const std::string& element, const char* axis, int gl) {
    switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT: return Wrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
    default: context.fail(element, std::string("unknown ") + axis + " " + std::to_string(gl));
    }
}

std::optional<float> extrasNumber(const tinygltf::Value& extras, const char* key) {
    if (!extras.IsObject() || !extras.Has(key)) return std::nullopt;
    const tinygltf::Value& value = extras.Get(key);
    if (!value.IsNumber()) return std::nullopt;
    const double number = value.GetNumberAsDouble();
    if (!std::isfinite(number)) return std::nullopt;
    return static_cast<float>(number);
}

// The renderer lights with Blinn-Phong. When a material does not say what it wants
// (extras.specularStrength / extras.shininess), map glTF's metallic-roughness onto it:
//   alpha            = roughness^2                         (the GGX / Beckmann width)
//   shininess        = clamp(2 / alpha^2 - 2, 1, 2048)     (Blinn-Phong exponent whose lobe
//                                                           matches Beckmann of width alpha,
//                                                           Walter et al. 2007)
//   specularStrength = mix(0.04, 1, metallic) * (1 - 0.75 * roughness)
// where 0.04 is the usual dielectric F0; the roughness term is a heuristic that
// dims the (unnormalised) Blinn-Phong peak as the lobe spreads, without ever
// letting a rough metal go entirely matte.
void deriveBlinnPhong(const tinygltf::Material& source, Material& material) {
    const float metallic = std::clamp(static_cast<float>(source.pbrMetallicRoughness.metallicFactor), 0.0f, 1.0f);
    const float roughness = std::clamp(static_cast<float>(source.pbrMetallicRoughness.roughnessFactor), 0.0f, 1.0f);
    const float alpha = std::max(roughness * roughness, 1e-3f);
    material.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 2048.0f);
    material.specularStrength = (0.04f + (1.0f - 0.04f) * metallic) * (1.0f - 0.75f * roughness);
}

} // namespace

std::vector<Image> convertImages(const LoadContext& context, const std::string& parseWarnings,
                                 const std::map<int, std::string>& undecodable) {
    std::vector<Image> images;
    images.reserve(context.model->images.size());
    for (std::size_t i = 0; i < context.model->images.size(); ++i) {
        const auto& source = context.model->images[i];
        const std::string element = elementName("images", i);
        if (const auto skipped = undecodable.find(static_cast<int>(i)); skipped != undecodable.end()) {
            context.warn(element, skipped->second + "; drawn white, as if untextured");
            images.push_back(whiteImage());
            continue;
        }
        if (source.image.empty()) {
            // tinygltf keeps going, with only a warning, when an external image cannot be read.
            std::string problem = source.uri.empty() ? std::string("has no image data")
                                                     : "cannot read external image '" + source.uri + "'";
            if (!parseWarnings.empty()) {
                std::string warning = parseWarnings;
                std::replace(warning.begin(), warning.end(), '\n', ' ');
                while (!warning.empty() && warning.back() == ' ') warning.pop_back();
                problem += " (" + warning + ")";
            }
            context.fail(element, problem);
        }
        Image image;
        if (std::string problem; !convertToRgba8(source, image, problem)) context.fail(element, problem);
        // What an error about the image (one too large for device memory) calls it.
        image.name = !source.name.empty() ? source.name : source.uri.rfind("data:", 0) == 0 ? "" : source.uri;
        images.push_back(std::move(image));
    }
    return images;
}

std::vector<Sampler> convertSamplers(const LoadContext& context) {
    std::vector<Sampler> samplers;
    for (std::size_t i = 0; i < context.model->samplers.size(); ++i) {
        const auto& source = context.model->samplers[i];
        const std::string element = elementName("samplers", i);
        Sampler sampler;
        sampler.magFilter = magnification(context, element, source.magFilter);
        applyMinification(context, element, source.minFilter, sampler);
        sampler.wrapU = wrapMode(context, element, "wrapS", source.wrapS);
        sampler.wrapV = wrapMode(context, element, "wrapT", source.wrapT);
        samplers.push_back(sampler);
    }
    return samplers;
}

namespace {

// EXT_texture_webp names a WebP image to draw in place of the core `source`, which, when
// present, is the fallback for a loader without WebP. We decode WebP, so its image is
// drawn, unless it could not be decoded and a fallback exists.
int textureImage(const LoadContext& context, const std::string& element, const tinygltf::Texture& source,
                 const std::map<int, std::string>& undecodable) {
    const auto webp = source.extensions.find(kWebpExtension);
    if (webp == source.extensions.end()) return source.source;
    const std::string webpElement = element + ".extensions." + kWebpExtension;
    const ElementFailure fail{context.file, webpElement};
    if (!webp->second.IsObject() || !webp->second.Has("source")) return source.source; // nothing in place of the core source
    const uint64_t webpSource = unsignedField(webp->second, "source", std::nullopt, fail);
    if (webpSource >= context.model->images.size())
        fail("source " + std::to_string(webpSource) + " out of range (" + std::to_string(context.model->images.size()) +
             " images)");
    const int image = static_cast<int>(webpSource);
    if (!undecodable.count(image) || source.source == -1) return image;
    context.warn(webpElement, "image " + std::to_string(image) + " cannot be decoded; the fallback source " +
                                  std::to_string(source.source) + " is drawn");
    return source.source;
}

} // namespace

std::vector<Texture> convertTextures(const LoadContext& context, const std::map<int, std::string>& undecodable) {
    std::vector<Texture> textures;
    for (std::size_t i = 0; i < context.model->textures.size(); ++i) {
        const auto& source = context.model->textures[i];
        const std::string element = elementName("textures", i);
        Texture texture;
        // source -1 is legal when an extension (e.g. KHR_texture_basisu) supplies the
        // image; where it is not one we decode, the texture keeps image -1 and the
        // renderer falls back to its default image.
        if (source.source != -1) {
            checkIndex(context, element, "source image", source.source, context.model->images.size(), "images");
        }
        if (source.sampler != -1) {
            checkIndex(context, element, "sampler", source.sampler, context.model->samplers.size(), "samplers");
        }
        texture.image = textureImage(context, element, source, undecodable);
        texture.sampler = source.sampler;
        textures.push_back(texture);
    }
    return textures;
}

std::vector<Material> convertMaterials(const LoadContext& context) {
    std::vector<Material> materials;
    for (std::size_t i = 0; i < context.model->materials.size(); ++i) {
        const auto& source = context.model->materials[i];
        const std::string element = elementName("materials", i);
        Material material;
        material.name = source.name;

        const auto& pbr = source.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() != 4) {
            context.fail(element, "baseColorFactor has " + std::to_string(pbr.baseColorFactor.size()) +
                                      " components, expected 4");
        }
        material.baseColorFactor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                             pbr.baseColorFactor[3]);
        material.baseColorTexture = textureReference(context, element + ".baseColorTexture", pbr.baseColorTexture.index);
        material.normalTexture = textureReference(context, element + ".normalTexture", source.normalTexture.index);
        material.normalScale = static_cast<float>(source.normalTexture.scale);
        material.emissiveTexture = textureReference(context, element + ".emissiveTexture", source.emissiveTexture.index);
        // Not used by the renderer yet, but a dangling reference still marks a broken file.
        textureReference(context, element + ".metallicRoughnessTexture", pbr.metallicRoughnessTexture.index);
        textureReference(context, element + ".occlusionTexture", source.occlusionTexture.index);
        if (!source.emissiveFactor.empty()) {
            if (source.emissiveFactor.size() != 3) {
                context.fail(element, "emissiveFactor has " + std::to_string(source.emissiveFactor.size()) +
                                          " components, expected 3");
            }
            material.emissiveFactor =
                glm::vec3(source.emissiveFactor[0], source.emissiveFactor[1], source.emissiveFactor[2]);
        }

        const auto emissiveStrength = source.extensions.find("KHR_materials_emissive_strength");
        if (emissiveStrength != source.extensions.end()) {
            const tinygltf::Value& factor =
                emissiveStrength->second.IsObject() && emissiveStrength->second.Has("emissiveStrength")
                    ? emissiveStrength->second.Get("emissiveStrength")
                    : tinygltf::Value(1.0);
            const double value = factor.IsNumber() ? factor.GetNumberAsDouble() : -1.0;
            if (!(value >= 0.0 && std::isfinite(value)))
                context.fail(element + ".extensions.KHR_materials_emissive_strength",
                             "emissiveStrength is not a finite number of at least 0");
            material.emissiveFactor *= static_cast<float>(value);
        }
        material.uvTransform = materialUvTransform(context, element, source);

        deriveBlinnPhong(source, material);
        if (auto strength = extrasNumber(source.extras, "specularStrength")) material.specularStrength = *strength;
        if (auto shininess = extrasNumber(source.extras, "shininess")) material.shininess = *shininess;
        // KHR_materials_unlit: the base colour without light, whatever the extras say.
        const bool unlit = source.extensions.count("KHR_materials_unlit") != 0;
        if (unlit) material.shading = Shading::Unlit;
        else if (source.extras.IsObject() && source.extras.Has("shading")) {
            const tinygltf::Value& shading = source.extras.Get("shading");
            const std::string name = shading.IsString() ? shading.Get<std::string>() : "";
            if (name == "ramp") material.shading = Shading::Ramp;
            else if (name != "standard")
                context.fail(element, "extras.shading must be \"standard\" or \"ramp\"" +
                                          (shading.IsString() ? ", not \"" + name + "\"" : std::string(", not a string")));
        }

        if (source.extras.IsObject() && source.extras.Has("blood")) {
            // Blender's glTF exporter writes a custom boolean property back as 1 or 0.
            const tinygltf::Value& blood = source.extras.Get("blood");
            const bool asNumber = blood.IsNumber() && (blood.GetNumberAsDouble() == 0.0 || blood.GetNumberAsDouble() == 1.0);
            if (!blood.IsBool() && !asNumber)
                context.fail(element, "extras.blood must be true or false (or 1 or 0, as Blender writes them)");
            material.bloodReceiver = blood.IsBool() ? blood.Get<bool>() : blood.GetNumberAsDouble() == 1.0;
        }

        if (source.extras.IsObject() && source.extras.Has("sway")) {
            const tinygltf::Value& sway = source.extras.Get("sway");
            const double metres = sway.IsNumber() ? sway.GetNumberAsDouble() : -1.0;
            if (!(metres >= 0.0 && metres <= 10.0))
                context.fail(element, "extras.sway must be an amplitude in metres from 0 to 10");
            material.swayAmplitude = static_cast<float>(metres);
        }

        if (source.alphaMode == "OPAQUE") material.alphaMode = AlphaMode::Opaque;
        else if (source.alphaMode == "MASK") material.alphaMode = AlphaMode::Mask;
        else if (source.alphaMode == "BLEND") material.alphaMode = AlphaMode::Blend;
        else context.fail(element, "unknown alphaMode '" + source.alphaMode + "'");
        material.alphaCutoff = static_cast<float>(source.alphaCutoff);
        material.doubleSided = source.doubleSided;
        materials.push_back(material);
    }
    return materials;
}

} // namespace sw::scene::detail
