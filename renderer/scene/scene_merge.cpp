#include "scene_merge.hpp"

namespace sw::scene {
namespace {

int rebase(int index, size_t offset) { return index < 0 ? index : index + static_cast<int>(offset); }

} // namespace

AppendedScene appendScene(Scene& target, const Scene& source) {
    const size_t images = target.images.size(), samplers = target.samplers.size(), textures = target.textures.size(),
                 materials = target.materials.size(), meshes = target.meshes.size(), cameras = target.cameras.size(),
                 lights = target.lights.size(), nodes = target.nodes.size(), skins = target.skins.size();
    target.images.insert(target.images.end(), source.images.begin(), source.images.end());
    target.samplers.insert(target.samplers.end(), source.samplers.begin(), source.samplers.end());
    for (Texture texture : source.textures) {
        texture.image = rebase(texture.image, images);
        texture.sampler = rebase(texture.sampler, samplers);
        target.textures.push_back(texture);
    }
    for (Material material : source.materials) {
        material.baseColorTexture = rebase(material.baseColorTexture, textures);
        material.normalTexture = rebase(material.normalTexture, textures);
        material.emissiveTexture = rebase(material.emissiveTexture, textures);
        target.materials.push_back(material);
    }
    for (Mesh mesh : source.meshes) {
        for (Primitive& primitive : mesh.primitives) primitive.material = rebase(primitive.material, materials);
        target.meshes.push_back(std::move(mesh));
    }
    target.cameras.insert(target.cameras.end(), source.cameras.begin(), source.cameras.end());
    target.lights.insert(target.lights.end(), source.lights.begin(), source.lights.end());
    for (Node node : source.nodes) {
        node.parent = rebase(node.parent, nodes);
        for (int& child : node.children) child = rebase(child, nodes);
        node.mesh = rebase(node.mesh, meshes);
        node.camera = rebase(node.camera, cameras);
        node.light = rebase(node.light, lights);
        node.skin = rebase(node.skin, skins);
        target.nodes.push_back(std::move(node));
    }
    for (Skin skin : source.skins) {
        for (int& joint : skin.joints) joint = rebase(joint, nodes);
        skin.skeleton = rebase(skin.skeleton, nodes);
        target.skins.push_back(std::move(skin));
    }
    AppendedScene appended;
    appended.nodeOffset = static_cast<int>(nodes);
    appended.skinOffset = static_cast<int>(skins);
    for (int root : source.roots) {
        appended.roots.push_back(rebase(root, nodes));
        target.roots.push_back(rebase(root, nodes));
    }
    return appended;
}

} // namespace sw::scene
