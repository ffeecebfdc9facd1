// loadGltf: parse, then convert and validate each part of the model in an order
// where everything a part refers to has already been checked.
#include "scene.hpp"

#include "gltf_document.hpp"
#include "gltf_extensions.hpp"
#include "load_context.hpp"
#include "material_conversion.hpp"
#include "mesh_conversion.hpp"
#include "scene_graph.hpp"
#include "skin_animation.hpp"

#include <new>

namespace sw::scene {

Scene loadGltf(const std::string& path) {
    try {
        const detail::ParsedDocument document = detail::parseGltfDocument(path);
        Scene scene;
        scene.sourcePath = path;
        scene.warnings = document.loaderWarnings;
        detail::LoadContext context{path, &document.model, &scene.warnings};
        detail::checkExtensions(context);
        context.meshQuantization = detail::usesExtension(context, "KHR_mesh_quantization");

        scene.images = detail::convertImages(context, document.warnings, document.undecodableImages);
        scene.samplers = detail::convertSamplers(context);
        scene.textures = detail::convertTextures(context, document.undecodableImages);
        scene.materials = detail::convertMaterials(context);
        scene.meshes = detail::convertMeshes(context, scene.materials);
        scene.cameras = detail::convertCameras(context);
        scene.lights = detail::convertLights(context);
        detail::convertNodeHierarchy(context, scene);
        scene.skins = detail::convertSkins(context, scene);
        scene.animations = detail::convertAnimations(context, scene);
        return scene;
    } catch (const LoadError&) {
        throw;
    } catch (const std::bad_alloc&) {
        // Sizes are bounded by the file's bytes, so this means the file is simply too big for memory.
        throw LoadError(path + ": out of memory while loading");
    } catch (const std::exception& e) {
        // tinygltf or the standard library threw something unforeseen: still one clear error.
        throw LoadError(path + ": " + e.what());
    }
}

} // namespace sw::scene
