#include "skin_animation.hpp"

#include "accessor_reader.hpp"
#include "load_limits.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <optional>
#include <set>

namespace sw::scene::detail {
namespace {


void checkNode(const LoadContext& context, const std::string& element, const char* what, int node, std::size_t count) {
    if (node < 0 || static_cast<std::size_t>(node) >= count)
        context.fail(element, std::string(what) + " " + std::to_string(node) + " out of range (" + std::to_string(count) +
                                  " nodes)");
}

std::optional<AnimationSampler> convertSampler(const LoadContext& context, const tinygltf::AnimationSampler& source,
                                const std::string& element, AnimationPath path) {
    AnimationSampler sampler;
    if (source.interpolation.empty() || source.interpolation == "LINEAR") sampler.interpolation = Interpolation::Linear;
    else if (source.interpolation == "STEP") sampler.interpolation = Interpolation::Step;
    else if (source.interpolation == "CUBICSPLINE") sampler.interpolation = Interpolation::CubicSpline;
    else context.fail(element, "unknown interpolation '" + source.interpolation + "'");

    requireCountWithin(context, source.input, element + ".input", kMaxAnimationKeys, "keys");
    requireCountWithin(context, source.output, element + ".output",
                       3 * accessorCount(context, source.input, element + ".input"), "values (three a key at most)");
    sampler.times = readFloatAccessor(context, source.input, element + ".input", TINYGLTF_TYPE_SCALAR, ComponentRule::FloatOnly);
    // Times the spec forbids (an accessor without a bufferView reads as all zeros, which
    // the validator cannot see) leave the sampler unusable, not the file: its channels are
    // skipped with a warning.
    for (std::size_t k = 0; k < sampler.times.size(); ++k) {
        const float t = sampler.times[k];
        std::string problem;
        if (!std::isfinite(t) || t < 0.0f) problem = "key " + std::to_string(k) + " time is negative or not finite";
        else if (k > 0 && !(t > sampler.times[k - 1])) problem = "key times must increase (key " + std::to_string(k) + ")";
        if (!problem.empty()) {
            context.warn(element + ".input", problem + "; the channels it drives are skipped");
            return std::nullopt;
        }
    }
    const bool rotation = path == AnimationPath::Rotation;
    const int components = rotation ? 4 : 3;
    const std::vector<float> values =
        readFloatAccessor(context, source.output, element + ".output", rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                          rotation ? ComponentRule::Rotation : ComponentRule::FloatOnly);
    const std::size_t perKey = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
    const std::size_t expected = sampler.times.size() * perKey;
    if (values.size() / std::size_t(components) != expected)
        context.fail(element, "output has " + std::to_string(values.size() / std::size_t(components)) + " values for " +
                                  std::to_string(sampler.times.size()) + " keys (expected " + std::to_string(expected) + ")");
    sampler.values.resize(expected);
    for (std::size_t i = 0; i < expected; ++i) {
        glm::vec4 value(0.0f);
        for (int c = 0; c < components; ++c) {
            value[c] = values[i * std::size_t(components) + std::size_t(c)];
            if (!std::isfinite(value[c])) context.fail(element + ".output", "value " + std::to_string(i) + " is not finite");
        }
        sampler.values[i] = value;
    }
    return sampler;
}

} // namespace

std::vector<Skin> convertSkins(const LoadContext& context, const Scene& scene) {
    std::vector<Skin> skins;
    for (std::size_t s = 0; s < context.model->skins.size(); ++s) {
        const auto& source = context.model->skins[s];
        const std::string element = elementName("skins", s);
        Skin skin;
        skin.name = source.name;
        if (source.joints.empty()) context.fail(element, "has no joints");
        if (source.joints.size() > kMaxJoints)
            context.fail(element, std::to_string(source.joints.size()) + " joints, more than " + std::to_string(kMaxJoints));
        std::set<int> seen;
        for (int joint : source.joints) {
            checkNode(context, element, "joint", joint, scene.nodes.size());
            if (!seen.insert(joint).second) context.fail(element, "joint " + std::to_string(joint) + " listed twice");
        }
        skin.joints = source.joints;
        if (source.skeleton != -1) checkNode(context, element, "skeleton", source.skeleton, scene.nodes.size());
        skin.skeleton = source.skeleton;
        skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
        if (source.inverseBindMatrices != -1) {
            requireCountWithin(context, source.inverseBindMatrices, element + ".inverseBindMatrices", kMaxJoints,
                               "matrices");
            const std::vector<float> matrices = readMatrixAccessor(context, source.inverseBindMatrices, element + ".inverseBindMatrices");
            if (matrices.size() / 16 < skin.joints.size())
                context.fail(element, "inverseBindMatrices has " + std::to_string(matrices.size() / 16) + " matrices for " +
                                          std::to_string(skin.joints.size()) + " joints");
            for (std::size_t j = 0; j < skin.joints.size(); ++j)
                for (int i = 0; i < 16; ++i) {
                    const float v = matrices[j * 16 + std::size_t(i)];
                    if (!std::isfinite(v)) context.fail(element + ".inverseBindMatrices", "matrix " + std::to_string(j) + " is not finite");
                    glm::value_ptr(skin.inverseBindMatrices[j])[i] = v;
                }
        }
        skins.push_back(std::move(skin));
    }
    // Every primitive drawn with a skin names only joints that skin has.
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (node.skin < 0) continue;
        const std::size_t jointCount = skins[std::size_t(node.skin)].joints.size();
        const Mesh& mesh = scene.meshes[std::size_t(node.mesh)];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const Primitive& primitive = mesh.primitives[p];
            const std::string element = elementName("meshes", std::size_t(node.mesh)) + "." + elementName("primitives", p);
            if (!primitive.skinned())
                context.fail(element, "is drawn with skin " + std::to_string(node.skin) + " by " + elementName("nodes", n) +
                                          " but has no JOINTS_0");
            for (std::size_t v = 0; v < primitive.joints.size(); ++v)
                for (int c = 0; c < 4; ++c)
                    if (primitive.weights[v][c] > 0.0f && primitive.joints[v][c] >= jointCount)
                        context.fail(element + ".attributes.JOINTS_0",
                                     "vertex " + std::to_string(v) + " names joint " + std::to_string(primitive.joints[v][c]) +
                                         " of a skin with " + std::to_string(jointCount));
        }
    }
    return skins;
}

std::vector<Animation> convertAnimations(const LoadContext& context, const Scene& scene) {
    std::vector<Animation> animations;
    for (std::size_t a = 0; a < context.model->animations.size(); ++a) {
        const auto& source = context.model->animations[a];
        const std::string element = elementName("animations", a);
        Animation animation;
        animation.name = source.name.empty() ? "animation " + std::to_string(a) : source.name;
        constexpr int kUnusableSampler = -2;
        std::vector<int> samplerOf(source.samplers.size(), -1); // file sampler -> ours, or kUnusableSampler
        std::vector<bool> samplerIsRotation(source.samplers.size(), false);
        for (std::size_t c = 0; c < source.channels.size(); ++c) {
            const auto& channel = source.channels[c];
            const std::string channelElement = element + "." + elementName("channels", c);
            AnimationPath path;
            if (channel.target_path == "translation") path = AnimationPath::Translation;
            else if (channel.target_path == "rotation") path = AnimationPath::Rotation;
            else if (channel.target_path == "scale") path = AnimationPath::Scale;
            else if (channel.target_path == "weights") continue; // morph targets: not drawn, so not animated
            else context.fail(channelElement, "unknown target path '" + channel.target_path + "'");
            if (channel.target_node == -1) continue; // the spec allows a channel without a node (an extension's target)
            checkNode(context, channelElement + ".target", "node", channel.target_node, scene.nodes.size());
            if (scene.nodes[std::size_t(channel.target_node)].hasMatrix)
                context.fail(channelElement, "animates node " + std::to_string(channel.target_node) + ", which has a matrix");
            if (channel.sampler < 0 || std::size_t(channel.sampler) >= source.samplers.size())
                context.fail(channelElement, "sampler " + std::to_string(channel.sampler) + " out of range (" +
                                                 std::to_string(source.samplers.size()) + " samplers)");
            int& ours = samplerOf[std::size_t(channel.sampler)];
            // A sampler's output type follows its channel: one sampler cannot feed a
            // rotation (VEC4) and a translation or scale (VEC3).
            if (ours >= 0 && samplerIsRotation[std::size_t(channel.sampler)] != (path == AnimationPath::Rotation))
                context.fail(channelElement, "shares sampler " + std::to_string(channel.sampler) +
                                                 " with a channel of another value type");
            samplerIsRotation[std::size_t(channel.sampler)] = path == AnimationPath::Rotation;
            if (ours == kUnusableSampler) continue;
            if (ours < 0) {
                const std::string samplerElement = element + "." + elementName("samplers", std::size_t(channel.sampler));
                auto sampler = convertSampler(context, source.samplers[std::size_t(channel.sampler)], samplerElement, path);
                if (!sampler) {
                    ours = kUnusableSampler;
                    continue;
                }
                animation.samplers.push_back(std::move(*sampler));
                ours = static_cast<int>(animation.samplers.size() - 1);
                animation.duration = std::max(animation.duration, animation.samplers.back().times.back());
            }
            animation.channels.push_back({channel.target_node, path, ours});
        }
        animations.push_back(std::move(animation));
    }
    return animations;
}

} // namespace sw::scene::detail
