#pragma once
// A glTF 2.0 scene as CPU data, validated and ready for upload. No Vulkan here.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sw::scene {

// Thrown for any file that fails to load; what() names the file and the element,
// e.g. "model.gltf: accessors[3]: count 120 exceeds bufferView 1 (96 bytes)".
class LoadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // xyz tangent, w bitangent sign
    glm::vec2 uv{0.0f};
    // Where the vertex lies in the blood field's atlas: TEXCOORD_1, or TEXCOORD_0 when
    // the primitive has one set only (docs/level-format.md).
    glm::vec2 atlasUv{0.0f};
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

// The box around `local` transformed by `transform` (its 8 corners): exact for the box,
// a conservative bound for what it encloses.
Bounds transformBounds(const Bounds& local, const glm::mat4& transform);
// Whether two boxes share a point (touching counts).
bool overlaps(const Bounds& a, const Bounds& b);

struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // always a triangle list after loading
    int material = -1;             // -1: the default material
    Bounds bounds;
    // Skinning (JOINTS_0 / WEIGHTS_0), one per vertex, or empty: indices into the skin's
    // joints, and weights that the loader normalised to sum to 1.
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
    bool skinned() const { return !joints.empty(); }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

struct Image {
    std::string name;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba8; // width * height * 4
};

enum class Filter { Nearest, Linear };
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

struct Sampler {
    Filter magFilter = Filter::Linear;
    Filter minFilter = Filter::Linear;
    Filter mipFilter = Filter::Linear;
    bool useMipmaps = true;
    Wrap wrapU = Wrap::Repeat;
    Wrap wrapV = Wrap::Repeat;
};

struct Texture {
    int image = -1;
    int sampler = -1; // -1: the default sampler
};

enum class AlphaMode { Opaque, Mask, Blend };
// How a material is lit: Blinn-Phong, or the course article's falloff ramp with its
// outline (extras.shading = "ramp", docs/tiers.md).
enum class Shading { Standard, Ramp, Unlit }; // Unlit: KHR_materials_unlit

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    int baseColorTexture = -1; // index into Scene::textures
    int normalTexture = -1;
    float normalScale = 1.0f;
    int emissiveTexture = -1;
    glm::vec3 emissiveFactor{0.0f};
    float specularStrength = 0.5f; // from extras.specularStrength, else derived from roughness/metallic
    float shininess = 32.0f;       // Blinn-Phong exponent, from extras.shininess, else derived from roughness
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    Shading shading = Shading::Standard;
    bool bloodReceiver = false; // extras.blood: blood lands, runs and dries on it (blood_film.frag)
    float swayAmplitude = 0.0f; // extras.sway (m): its vertices swing in the wind (shaders/include/sway.glsl)
    // KHR_texture_transform of its textures, as a 2D affine map of TEXCOORD_0; the loader
    // has applied it to the UVs of every primitive drawn with this material.
    glm::mat3 uvTransform{1.0f};
};

struct Camera {
    std::string name;
    bool perspective = true;
    float yfov = 0.8f;          // radians, perspective
    float aspectRatio = 0.0f;   // 0: use the target's
    float znear = 0.1f;
    float zfar = 0.0f;          // 0: infinite
    float xmag = 1.0f, ymag = 1.0f; // orthographic
};

enum class LightType { Directional, Point, Spot };

struct Light {
    std::string name;
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f; // 0: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f;
};

// A node's local transform as glTF splits it; animation replaces its parts.
struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // w, x, y, z
    glm::vec3 scale{1.0f};
    glm::mat4 matrix() const;
};

struct Node {
    std::string name;
    Transform trs;          // the TRS parts (for a node given as a matrix: identity, and not animatable)
    bool hasMatrix = false; // the file gave a matrix: `local` holds it, `trs` does not
    glm::mat4 local{1.0f};
    glm::mat4 world{1.0f}; // filled by the loader from the hierarchy
    int parent = -1;
    std::vector<int> children;
    int mesh = -1;
    int camera = -1;
    int light = -1;
    int skin = -1;
    std::string extrasJson; // the node's "extras" as JSON text, "" when absent
};

struct Skin {
    std::string name;
    std::vector<int> joints;                     // nodes
    std::vector<glm::mat4> inverseBindMatrices;  // one per joint (identity when the file has none)
    int skeleton = -1;                           // the common root, when the file names one
};

enum class AnimationPath { Translation, Rotation, Scale };
enum class Interpolation { Linear, Step, CubicSpline };

struct AnimationSampler {
    std::vector<float> times;       // seconds, strictly increasing
    std::vector<glm::vec4> values;  // per key (three per key for CUBICSPLINE: in-tangent, value, out-tangent);
                                    // rotations as (x, y, z, w)
    Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
    int node = -1;
    AnimationPath path = AnimationPath::Translation;
    int sampler = -1;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels; // morph-target weights channels are dropped
    float duration = 0.0f;                  // the last key time of any sampler
};

struct Scene {
    std::string sourcePath;
    std::vector<Mesh> meshes;
    std::vector<Image> images;
    std::vector<Sampler> samplers;
    std::vector<Texture> textures;
    std::vector<Material> materials;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Node> nodes;
    std::vector<int> roots; // nodes of the default scene
    std::vector<Skin> skins;
    std::vector<Animation> animations;
    // What the loader skipped or trimmed and drew without: "<file>: <element>: <problem>".
    std::vector<std::string> warnings;

    int findNode(std::string_view name) const;           // -1 when absent
    int findAnimation(std::string_view name) const;      // -1 when absent

    // World-space bounds of every mesh instance in the default scene.
    Bounds worldBounds() const;
    // First node (depth-first from the roots) that carries a camera, if any.
    std::optional<int> firstCameraNode() const;
};

// Loads .gltf or .glb; throws LoadError naming the file and the first problem found.
// What it skips or trims and draws without is in Scene::warnings.
Scene loadGltf(const std::string& path);
// Scene::warnings to stderr, one "warning: " line each.
void printWarnings(const Scene& scene);

} // namespace sw::scene
