#version 460
// The lit surface at each tier, each as close to the ps3.0 image as its budget allows:
//   TIER 30: per-pixel Blinn-Phong with a normal map, a 4-tap shadow and point/spot lights.
//   TIER 20: the same for the sun alone, without branches (ps2.0 has no flow control).
//   TIER 11: per-vertex sun light, one hardware shadow compare, base texture (8 slots).
// Output is linear; the sRGB target encodes it.
// Optional material features (HAS_BASE_COLOR_MAP, HAS_NORMAL_MAP, HAS_EMISSIVE_MAP,
// ALPHA_MASK) compile in only for the materials that have them.
#include "include/bindings.glsl"
#include "include/features.glsl"

layout(location = 0) in vec3 inWorldPosition; // TIER 11: the sun's light at the vertex
layout(location = 1) in vec3 inNormal;        // TIER 11: ambient light
#ifdef USES_TANGENT
layout(location = 2) in vec4 inTangent;
#endif
#ifdef USES_UV
layout(location = 3) in vec2 inUv;
#endif
layout(location = 4) in vec4 inShadowCoord;   // TIER 11: shadow map uv and depth

vec4 baseColor() {
#ifdef HAS_BASE_COLOR_MAP
    return material.baseColorFactor * texture(baseColorTexture, inUv);
#else
    return material.baseColorFactor;
#endif
}

vec3 emission() {
#ifdef HAS_EMISSIVE_MAP
    return material.emissiveNormalScale.rgb * texture(emissiveTexture, inUv).rgb;
#else
    return material.emissiveNormalScale.rgb;
#endif
}

layout(location = 0) out vec4 outColor;

#if TIER == 11
void main() {
    vec4 base = baseColor();
#ifdef ALPHA_MASK
    if (base.a < material.params.z) discard;
#endif
    float lit = texture(shadowMap, inShadowCoord.xyz);
    outColor = vec4(base.rgb * (inNormal + inWorldPosition * lit) + emission(), base.a);
}
#else

// 2x2 hardware-compare taps; outside the map the border compares as lit.
float sunShadow() {
    vec3 coord = inShadowCoord.xyz / inShadowCoord.w;
    vec2 uv = coord.xy * 0.5 + 0.5;
    float texel = frame.shadowParams.y;
    float depth = min(coord.z, 1.0) - frame.shadowParams.x;
    float lit = texture(shadowMap, vec3(uv + vec2(-0.5, -0.5) * texel, depth));
    lit += texture(shadowMap, vec3(uv + vec2(0.5, -0.5) * texel, depth));
    lit += texture(shadowMap, vec3(uv + vec2(-0.5, 0.5) * texel, depth));
    lit += texture(shadowMap, vec3(uv + vec2(0.5, 0.5) * texel, depth));
    return mix(1.0, lit * 0.25, frame.shadowParams.z);
}

vec3 blinnPhong(vec3 n, vec3 v, vec3 l, vec3 radiance, vec3 albedo) {
    float diffuse = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    // step() keeps the highlight off surfaces facing away, without a branch.
    float specular = pow(max(dot(n, h), 0.0), material.params.y) * material.params.x * step(0.0, dot(n, l));
    return radiance * (albedo * diffuse + vec3(specular));
}

void main() {
    vec4 base = baseColor();
#ifdef ALPHA_MASK
    if (base.a < material.params.z) discard;
#endif

    vec3 n = normalize(inNormal);
#ifdef HAS_NORMAL_MAP
    // Sampled outside any branch: implicit-LOD sampling needs uniform control flow.
    vec3 m = texture(normalTexture, inUv).xyz * 2.0 - 1.0;
    m.xy *= material.emissiveNormalScale.w;
    // Tangents come orthogonal from the loader; interpolation only bends them slightly.
    vec3 t = normalize(inTangent.xyz);
    vec3 b = cross(n, t) * inTangent.w;
    n = normalize(mat3(t, b, n) * m);
#endif
    n *= gl_FrontFacing ? 1.0 : -1.0; // a scalar select, not a branch

    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
    vec3 color = frame.ambientColor.rgb * base.rgb;
    color += blinnPhong(n, v, frame.sunDirection.xyz, frame.sunColor.rgb * frame.sunDirection.w * sunShadow(), base.rgb);

#if TIER >= 30
    // A float count beside the loop counter: ps3.0 allows integers only as loop counters.
    float index = 0.0;
    for (int i = 0; i < SW_MAX_POINT_LIGHTS; ++i, index += 1.0) {
        if (index >= lights.lightCount.x) break;
        PointLight light = lights.pointLights[i];
        vec3 toLight = light.positionRange.xyz - inWorldPosition;
        float distance2 = max(dot(toLight, toLight), 1e-4);
        vec3 l = toLight * inversesqrt(distance2);
        float attenuation = 1.0 / distance2;
        if (light.positionRange.w > 0.0) {
            float ratio = sqrt(distance2) / light.positionRange.w;
            attenuation *= clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
        }
        if (light.directionCone.w > -1.5) {
            float cosAngle = dot(-l, light.directionCone.xyz);
            attenuation *= clamp((cosAngle - light.directionCone.w) * light.coneScale.x, 0.0, 1.0);
        }
        color += blinnPhong(n, v, l, light.colorIntensity.rgb * light.colorIntensity.w * attenuation, base.rgb);
    }
#endif

    color += emission();
    outColor = vec4(color, base.a);
}
#endif
