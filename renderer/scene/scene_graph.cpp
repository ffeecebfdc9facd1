#include "scene_graph.hpp"

#include "extras_json.hpp"
#include "load_limits.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace sw::scene::detail {
namespace {

void checkReference(const LoadContext& context, const std::string& element, const char* what, int index,
                    std::size_t available, const char* plural) {
    if (index < 0 || static_cast<std::size_t>(index) >= available) {
        context.fail(element, std::string(what) + " " + std::to_string(index) + " out of range (" +
                                  std::to_string(available) + " " + plural + ")");
    }
}

// Reads the node's matrix or TRS parts into `node` (local, trs, hasMatrix).
void readLocalTransform(const LoadContext& context, const std::string& element, const tinygltf::Node& source, Node& node) {
    auto checkLength = [&](const std::vector<double>& values, std::size_t expected, const char* name) {
        if (!values.empty() && values.size() != expected) {
            context.fail(element, std::string(name) + " has " + std::to_string(values.size()) +
                                      " numbers, expected " + std::to_string(expected));
        }
        for (double v : values) {
            if (!std::isfinite(v)) context.fail(element, std::string(name) + " is not finite");
        }
    };
    checkLength(source.matrix, 16, "matrix");
    checkLength(source.translation, 3, "translation");
    checkLength(source.rotation, 4, "rotation");
    checkLength(source.scale, 3, "scale");

    if (!source.matrix.empty()) {
        // glTF stores matrices column-major, as glm does.
        for (int i = 0; i < 16; ++i) glm::value_ptr(node.local)[i] = static_cast<float>(source.matrix[std::size_t(i)]);
        node.hasMatrix = true;
        return;
    }
    if (!source.translation.empty())
        node.trs.translation = glm::vec3(source.translation[0], source.translation[1], source.translation[2]);
    if (!source.rotation.empty()) {
        // glTF quaternions are (x, y, z, w); glm's constructor takes w first.
        node.trs.rotation = glm::quat(static_cast<float>(source.rotation[3]), static_cast<float>(source.rotation[0]),
                                      static_cast<float>(source.rotation[1]), static_cast<float>(source.rotation[2]));
        const float length = glm::length(node.trs.rotation);
        if (!(length > 1e-6f)) context.fail(element, "rotation is a zero quaternion");
        node.trs.rotation /= length;
    }
    if (!source.scale.empty()) node.trs.scale = glm::vec3(source.scale[0], source.scale[1], source.scale[2]);
    node.local = node.trs.matrix();
}

int lightReference(const LoadContext& context, const std::string& element, const tinygltf::Node& node,
                   std::size_t lightCount) {
    const auto extension = node.extensions.find("KHR_lights_punctual");
    if (extension == node.extensions.end()) return -1;
    const tinygltf::Value& value = extension->second;
    if (!value.IsObject() || !value.Has("light") || !value.Get("light").IsInt()) {
        context.fail(element, "KHR_lights_punctual has no integer 'light'");
    }
    const int light = value.Get("light").GetNumberAsInt();
    checkReference(context, element + ".extensions.KHR_lights_punctual", "light", light, lightCount, "lights");
    return light;
}

} // namespace

std::vector<Camera> convertCameras(const LoadContext& context) {
    std::vector<Camera> cameras;
    for (std::size_t i = 0; i < context.model->cameras.size(); ++i) {
        const auto& source = context.model->cameras[i];
        const std::string element = elementName("cameras", i);
        Camera camera;
        camera.name = source.name;
        if (source.type == "perspective") {
            const auto& p = source.perspective;
            if (!(p.yfov > 0.0) || !(p.znear > 0.0)) context.fail(element, "perspective needs yfov > 0 and znear > 0");
            if (p.zfar != 0.0 && !(p.zfar > p.znear)) context.fail(element, "zfar must be greater than znear");
            camera.perspective = true;
            camera.yfov = static_cast<float>(p.yfov);
            camera.aspectRatio = static_cast<float>(p.aspectRatio);
            camera.znear = static_cast<float>(p.znear);
            camera.zfar = static_cast<float>(p.zfar);
        } else if (source.type == "orthographic") {
            const auto& o = source.orthographic;
            if (o.xmag == 0.0 || o.ymag == 0.0) context.fail(element, "orthographic xmag and ymag must not be zero");
            if (!(o.zfar > o.znear) || o.znear < 0.0) context.fail(element, "orthographic needs 0 <= znear < zfar");
            camera.perspective = false;
            camera.xmag = static_cast<float>(o.xmag);
            camera.ymag = static_cast<float>(o.ymag);
            camera.znear = static_cast<float>(o.znear);
            camera.zfar = static_cast<float>(o.zfar);
        } else {
            context.fail(element, "unknown camera type '" + source.type + "'");
        }
        cameras.push_back(camera);
    }
    return cameras;
}

std::vector<Light> convertLights(const LoadContext& context) {
    std::vector<Light> lights;
    for (std::size_t i = 0; i < context.model->lights.size(); ++i) {
        const auto& source = context.model->lights[i];
        const std::string element = "extensions.KHR_lights_punctual." + elementName("lights", i);
        Light light;
        light.name = source.name;
        if (source.type == "directional") light.type = LightType::Directional;
        else if (source.type == "point") light.type = LightType::Point;
        else if (source.type == "spot") light.type = LightType::Spot;
        else {
            // Nodes refer to lights by index, so the light stays, dark.
            context.warn(element, "unknown light type '" + source.type + "'; it gives no light");
            light.type = LightType::Point;
            light.intensity = 0.0f;
            lights.push_back(light);
            continue;
        }
        if (!source.color.empty()) {
            if (source.color.size() != 3) context.fail(element, "color needs 3 numbers");
            light.color = glm::vec3(source.color[0], source.color[1], source.color[2]);
        }
        light.intensity = static_cast<float>(source.intensity);
        light.range = static_cast<float>(source.range);
        if (light.type == LightType::Spot) {
            light.innerConeAngle = static_cast<float>(source.spot.innerConeAngle);
            light.outerConeAngle = static_cast<float>(source.spot.outerConeAngle);
        }
        lights.push_back(light);
    }
    return lights;
}

void convertNodeHierarchy(const LoadContext& context, Scene& scene) {
    const auto& sourceNodes = context.model->nodes;
    const std::size_t nodeCount = sourceNodes.size();
    if (nodeCount > kMaxNodes)
        context.fail("nodes", std::to_string(nodeCount) + " nodes, over the limit of " + std::to_string(kMaxNodes));
    scene.nodes.assign(nodeCount, Node{});

    for (std::size_t i = 0; i < nodeCount; ++i) {
        const auto& source = sourceNodes[i];
        const std::string element = elementName("nodes", i);
        Node& node = scene.nodes[i];
        node.name = source.name;
        readLocalTransform(context, element, source, node);
        if (source.mesh != -1) checkReference(context, element, "mesh", source.mesh, scene.meshes.size(), "meshes");
        if (source.camera != -1) {
            checkReference(context, element, "camera", source.camera, scene.cameras.size(), "cameras");
        }
        node.mesh = source.mesh;
        node.camera = source.camera;
        node.light = lightReference(context, element, source, scene.lights.size());
        if (source.skin != -1) {
            checkReference(context, element, "skin", source.skin, context.model->skins.size(), "skins");
            if (source.mesh == -1) context.fail(element, "has a skin but no mesh");
        }
        node.skin = source.skin;
        node.extrasJson = extrasToJson(source.extras);
        node.children = source.children;
    }

    // Parents: glTF requires the nodes to form disjoint trees, so a second parent is an error.
    for (std::size_t i = 0; i < nodeCount; ++i) {
        const std::string element = elementName("nodes", i);
        for (int child : scene.nodes[i].children) {
            checkReference(context, element, "child", child, nodeCount, "nodes");
            Node& childNode = scene.nodes[static_cast<std::size_t>(child)];
            if (childNode.parent != -1) {
                context.fail(element, "child " + std::to_string(child) + " already has parent " +
                                          std::to_string(childNode.parent) +
                                          (static_cast<std::size_t>(child) == i ? " (a node is its own child)" : ""));
            }
            childNode.parent = static_cast<int>(i);
        }
    }

    // World matrices top-down from the parentless nodes, with an explicit stack so a
    // deep chain cannot overflow ours. With one parent per node, a node not reached
    // from any parentless node lies on a cycle: it is its own ancestor.
    std::vector<bool> reached(nodeCount, false);
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < nodeCount; ++i) {
        if (scene.nodes[i].parent == -1) pending.push_back(i);
    }
    while (!pending.empty()) {
        const std::size_t index = pending.back();
        pending.pop_back();
        Node& node = scene.nodes[index];
        reached[index] = true;
        node.world = node.parent == -1 ? node.local : scene.nodes[static_cast<std::size_t>(node.parent)].world * node.local;
        for (int child : node.children) pending.push_back(static_cast<std::size_t>(child));
    }
    for (std::size_t i = 0; i < nodeCount; ++i) {
        if (!reached[i]) context.fail(elementName("nodes", i), "node is its own ancestor (cycle in children)");
    }

    // The default scene: "scene" if given, else the first scene, else every root.
    const auto& scenes = context.model->scenes;
    int sceneIndex = context.model->defaultScene;
    if (sceneIndex != -1) checkReference(context, "scene", "scene", sceneIndex, scenes.size(), "scenes");
    else if (!scenes.empty()) sceneIndex = 0;
    scene.roots.clear();
    if (sceneIndex == -1) {
        for (std::size_t i = 0; i < nodeCount; ++i) {
            if (scene.nodes[i].parent == -1) scene.roots.push_back(static_cast<int>(i));
        }
        return;
    }
    const std::string element = elementName("scenes", static_cast<std::size_t>(sceneIndex));
    std::vector<bool> listed(nodeCount, false);
    for (int root : scenes[static_cast<std::size_t>(sceneIndex)].nodes) {
        checkReference(context, element, "node", root, nodeCount, "nodes");
        const Node& node = scene.nodes[static_cast<std::size_t>(root)];
        if (node.parent != -1) {
            context.fail(element, "node " + std::to_string(root) + " is not a root (child of node " +
                                      std::to_string(node.parent) + ")");
        }
        if (listed[static_cast<std::size_t>(root)]) context.fail(element, "node " + std::to_string(root) + " listed twice");
        listed[static_cast<std::size_t>(root)] = true;
        scene.roots.push_back(root);
    }
}

} // namespace sw::scene::detail
