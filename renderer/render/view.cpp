#include "view.hpp"

#include "light_volume.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <vector>
#include <cmath>

namespace sw::render {
namespace {

glm::mat4 vulkanPerspective(float yfov, float aspect, float znear, float zfar) {
    glm::mat4 p = glm::perspectiveRH_ZO(yfov, aspect, znear, zfar);
    p[1][1] *= -1.0f;
    return p;
}

const glm::vec3 kDefaultTowardsSun = glm::normalize(glm::vec3(0.45f, 1.0f, 0.6f));

} // namespace

View applicationView(const glm::mat4& viewMatrix, float yfov, float aspect, float znear, float zfar) {
    View view;
    view.view = viewMatrix;
    view.position = glm::vec3(glm::inverse(viewMatrix)[3]);
    view.projection = vulkanPerspective(yfov, aspect, znear, zfar);
    return view;
}

View sceneView(const RenderWorld& world, const scene::Bounds& bounds, float aspect) {
    const scene::Scene& scene = world.scene();
    View view;
    const glm::vec3 center = (bounds.min + bounds.max) * 0.5f;
    const float radius = std::max(glm::length(bounds.max - bounds.min) * 0.5f, 1e-3f);
    if (auto node = scene.firstCameraNode()) {
        const scene::Node& n = scene.nodes[static_cast<size_t>(*node)];
        const scene::Camera& camera = scene.cameras[static_cast<size_t>(n.camera)];
        // Camera nodes may carry scale; keep only rotation and translation.
        glm::mat4 placed = world.nodeWorld(*node);
        const glm::vec3 position(placed[3]);
        for (int c = 0; c < 3; ++c) placed[c] = glm::vec4(glm::normalize(glm::vec3(placed[c])), 0.0f);
        view.view = glm::inverse(placed);
        view.position = position;
        const float znear = std::max(camera.znear, 1e-4f);
        const float zfar = camera.zfar > znear ? camera.zfar : znear + glm::length(view.position - center) + radius * 4.0f;
        if (camera.perspective) {
            view.projection = vulkanPerspective(camera.yfov, aspect, znear, zfar);
        } else {
            view.projection = glm::orthoRH_ZO(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, znear, zfar);
            view.projection[1][1] *= -1.0f;
        }
        return view;
    }
    const float yfov = glm::radians(45.0f);
    const float fit = radius / std::sin(std::min(yfov, yfov * aspect) * 0.5f);
    const glm::vec3 direction = glm::normalize(glm::vec3(0.9f, 0.6f, 1.6f));
    view.position = center + direction * fit * 1.05f;
    view.view = glm::lookAtRH(view.position, center, glm::vec3(0.0f, 1.0f, 0.0f));
    const float distance = glm::length(view.position - center);
    view.projection = vulkanPerspective(yfov, aspect, std::max(distance - radius * 1.5f, distance * 0.01f),
                                        distance + radius * 1.5f);
    return view;
}

glm::mat4 sunViewProjection(const glm::vec3& towardsSun, const scene::Bounds& bounds) {
    const glm::vec3 center = (bounds.min + bounds.max) * 0.5f;
    const float radius = std::max(glm::length(bounds.max - bounds.min) * 0.5f, 1e-3f);
    const glm::vec3 up = std::abs(towardsSun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAtRH(center + towardsSun * radius * 2.0f, center, up);
    glm::mat4 projection = glm::orthoRH_ZO(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
    projection[1][1] *= -1.0f;
    return projection * view;
}

FrameLighting frameUniforms(const RenderWorld& world, const scene::Bounds& bounds, const View& view) {
    const scene::Scene& scene = world.scene();
    FrameLighting result;
    gpu::FrameUniforms& u = result.frame;
    u.viewProjection = view.projection * view.view;
    u.cameraPosition = glm::vec4(view.position, 1.0f);
    glm::vec3 towardsSun = kDefaultTowardsSun;
    glm::vec3 sunColor(1.0f);
    float sunIntensity = 1.35f;
    uint32_t points = 0;
    // The point lights nearest the camera's focus get the few slots there are; a level
    // has more lights than any frame can afford.
    std::vector<int> lightNodes;
    for (size_t node = 0; node < scene.nodes.size(); ++node)
        if (scene.nodes[node].light >= 0 && world.visible(static_cast<int>(node))) lightNodes.push_back(static_cast<int>(node));
    const glm::vec3 focus = view.position + glm::vec3(glm::inverse(view.view) * glm::vec4(0, 0, -10.0f, 0));
    const auto position = [&](int node) { return glm::vec3(world.nodeWorld(node)[3]); };
    std::stable_sort(lightNodes.begin(), lightNodes.end(), [&](int a, int b) {
        return glm::length(position(a) - focus) < glm::length(position(b) - focus);
    });
    for (int lightNode : lightNodes) {
        const glm::mat4& placed = world.nodeWorld(lightNode);
        const scene::Light& light = scene.lights[static_cast<size_t>(scene.nodes[static_cast<size_t>(lightNode)].light)];
        const glm::vec3 forward = glm::normalize(glm::vec3(placed * glm::vec4(0, 0, -1, 0)));
        if (light.type == scene::LightType::Directional) {
            towardsSun = -forward;
            sunColor = light.color;
            sunIntensity = light.intensity;
            continue;
        }
        if (points == SW_MAX_POINT_LIGHTS) continue;
        gpu::PointLight& p = result.lights.pointLights[points++];
        p.positionRange = glm::vec4(glm::vec3(placed[3]), light.range);
        p.colorIntensity = glm::vec4(light.color, light.intensity / (4.0f * 3.14159265f)); // candela from lumens-ish
        const float inverseRange2 = light.range > 0.0f ? 1.0f / (light.range * light.range) : 0.0f;
        // ps1.1 reads the falloff from a volume texture scaled to this radius (light_volume.hpp).
        const float candela = p.colorIntensity.w;
        const float radius = lightPassRadius(light.range, candela);
        const float near = kLightVolumeNearFraction * radius;
        p.passParams = glm::vec4(light.color * (candela / (near * near)), 0.5f / radius);
        if (light.type == scene::LightType::Spot) {
            const float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
            p.directionCone = glm::vec4(forward, cosOuter);
            p.coneScale = glm::vec4(1.0f / std::max(cosInner - cosOuter, 1e-3f), inverseRange2, 0, 0);
        } else {
            p.directionCone = glm::vec4(0, 0, 0, -2.0f);
            p.coneScale = glm::vec4(1, inverseRange2, 0, 0); // the cone test passes everything
        }
    }
    // y, the lights lit in passes of their own, is the lighting strategy's (LitPass::prepareLights).
    result.lights.lightCount = glm::vec4(static_cast<float>(points), 0, 0, 0);
    u.sunDirection = glm::vec4(towardsSun, sunIntensity);
    u.sunColor = glm::vec4(sunColor, 1.0f);
    u.sunRadiance = glm::vec4(sunColor * sunIntensity, 1.0f);
    u.ambientColor = glm::vec4(0.16f, 0.17f, 0.19f, 1.0f);
    u.lightViewProjection = sunViewProjection(towardsSun, bounds);
    return result;
}

PixelRect screenRect(const glm::mat4& viewProjection, const scene::Bounds& box, uint32_t width, uint32_t height) {
    glm::vec2 lo(1.0f), hi(-1.0f);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                          (corner & 4) ? box.max.z : box.min.z);
        const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
        if (clip.w <= 1e-6f) return {0, 0, width, height};
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        lo = corner == 0 ? ndc : glm::min(lo, ndc);
        hi = corner == 0 ? ndc : glm::max(hi, ndc);
    }
    lo = glm::clamp(lo, glm::vec2(-1.0f), glm::vec2(1.0f));
    hi = glm::clamp(hi, glm::vec2(-1.0f), glm::vec2(1.0f));
    const glm::vec2 size(static_cast<float>(width), static_cast<float>(height));
    const glm::ivec2 first = glm::ivec2(glm::floor((lo * 0.5f + 0.5f) * size));
    const glm::ivec2 last = glm::ivec2(glm::ceil((hi * 0.5f + 0.5f) * size));
    if (last.x <= first.x || last.y <= first.y) return {};
    return {first.x, first.y, static_cast<uint32_t>(last.x - first.x), static_cast<uint32_t>(last.y - first.y)};
}

bool boxInFrustum(const glm::mat4& m, const scene::Bounds& box) {
    // Gribb-Hartmann planes; a box is out when all 8 corners are behind one plane.
    const glm::vec4 rows[4] = {glm::vec4(m[0][0], m[1][0], m[2][0], m[3][0]), glm::vec4(m[0][1], m[1][1], m[2][1], m[3][1]),
                               glm::vec4(m[0][2], m[1][2], m[2][2], m[3][2]), glm::vec4(m[0][3], m[1][3], m[2][3], m[3][3])};
    const glm::vec4 planes[6] = {rows[3] + rows[0], rows[3] - rows[0], rows[3] + rows[1],
                                 rows[3] - rows[1], rows[2],           rows[3] - rows[2]};
    for (const glm::vec4& plane : planes) {
        const glm::vec3 positive(plane.x >= 0 ? box.max.x : box.min.x, plane.y >= 0 ? box.max.y : box.min.y,
                                 plane.z >= 0 ? box.max.z : box.min.z);
        if (glm::dot(glm::vec3(plane), positive) + plane.w < 0.0f) return false;
    }
    return true;
}

} // namespace sw::render
