#version 460
// The lit surface at each tier, each as close to the ps3.0 image as its budget allows:
//   TIER 30: per-pixel Blinn-Phong with a normal map, a 4-tap shadow and point/spot lights.
//   TIER 20: the same for the sun alone, without branches (ps2.0 has no flow control).
//   TIER 11: the sun lit per vertex, or by one dp3 with the normal map (dot3 bump), one
//            hardware shadow compare, base texture (8 slots); in its one-pass lighting
//            the nearest point light per pixel from the falloff volume (POINT_LIGHTS 1).
// Output is linear; the sRGB target encodes it.
// Optional material features (HAS_BASE_COLOR_MAP, HAS_NORMAL_MAP, HAS_EMISSIVE_MAP,
// ALPHA_MASK) compile in only for the materials that have them. POINT_LIGHTS is how many
// point lights reach the draw: compiled in, never a uniform branch
// (renderer/render/variant_key.hpp says why). SPOT_LIGHTS (ps3.0): some of them are
// spots, so the loop applies their cones; without it the loop skips the cone's cost.
#include "include/bindings.glsl"
#include "include/features.glsl"

#ifdef PASSES_LOCATION_0
layout(location = 0) in vec3 inWorldPosition; // TIER 11: the sun's light at the vertex (before N.L with a normal map)
#endif
layout(location = 1) in vec3 inNormal;        // TIER 11: ambient light
#ifdef USES_TANGENT
layout(location = 2) in vec4 inTangent;       // TIER 11: the direction to the sun in tangent space
#endif
#ifdef USES_UV
layout(location = 3) in vec2 inUv;
#endif
layout(location = 4) in vec4 inShadowCoord;   // shadow map uv and biased depth
#if TIER == 11
#ifdef PS11_PIXEL_POINT_LIGHT
layout(location = 6) in vec3 inFalloffCoord; // the nearest point light's falloff volume coordinate
layout(location = 7) in vec3 inPointLight;   // its colour times N.(offset / radius), scaled for the volume
#endif
#ifndef PS11_FOLDS_SPECULAR
layout(location = 5) in vec3 inSpecularEmissive;
#endif
#elif TIER == 20
layout(location = 5) in vec3 inVertexLights; // the draw's other point lights, diffuse
// Half vectors from the vertex, the ps2.0 way of affording highlights: for the sun
// (renormalized here) and for the point light lit per pixel (used as interpolated).
layout(location = 6) in vec3 inSunHalf;
#if POINT_LIGHTS >= 1
layout(location = 7) in vec3 inLightHalf;
#endif
#endif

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

#if TIER == 30 && !defined(POINT_LIGHTS)
#error "POINT_LIGHTS must be defined: the number of point lights the draw adds per pixel"
#endif

#if TIER == 11
void main() {
    vec4 base = baseColor();
#ifdef ALPHA_MASK
    if (base.a < material.params.z) discard;
#endif
    float lit = texture(shadowMap, inShadowCoord.xyz);
#ifdef HAS_NORMAL_MAP
    vec3 n = texture(normalTexture, inUv).xyz * 2.0 - 1.0; // _bx2
    lit *= clamp(dot(n, inTangent.xyz), 0.0, 1.0);        // dp3_sat
#endif
#ifdef PS11_PIXEL_POINT_LIGHT
    // The volume's second channel: the falloff over the distance, which the vertex's
    // N.(offset / radius) carries (lit.vert).
    float falloff = texture(lightFalloff, inFalloffCoord).g;
    // With a normal map the sun's radiance is a constant: its interpolant carries the
    // point light. That light's N.L comes from the vertex: no slot is left to bump it.
#ifdef HAS_NORMAL_MAP
    vec3 light = inNormal + frame.sunRadiance.rgb * lit + inPointLight * falloff;
#else
    vec3 light = inNormal + inWorldPosition * lit + inPointLight * falloff;
#endif
#ifdef PS11_FOLDS_SPECULAR
    outColor = vec4(base.rgb * light, base.a);
#else
    outColor = vec4(base.rgb * light + inSpecularEmissive, base.a);
#endif
#else
    outColor = vec4(base.rgb * (inNormal + inWorldPosition * lit) + inSpecularEmissive, base.a);
#endif
}
#else

// The sun's shadow, filtered as each tier can afford (outside the map the border
// compares as lit). ps2.0: 2x2 hardware-compare taps. ps3.0: a 3x3 filter, with an
// early out when four outer taps agree (fully lit or fully shadowed, most pixels);
// the taps inside the branch take an explicit LOD: implicit-LOD sampling is not allowed
// in non-uniform flow control.
float shadowTap(vec2 offsetTexels) {
    return texture(shadowMap, vec3(inShadowCoord.xy + offsetTexels * frame.shadowBias.y, inShadowCoord.z));
}

// Inside the early-out branch: explicit LOD (the map has one level).
float shadowTapInBranch(vec2 offsetTexels) {
    return textureLod(shadowMap, vec3(inShadowCoord.xy + offsetTexels * frame.shadowBias.y, inShadowCoord.z), 0.0);
}

float sunShadow() {
#if TIER >= 30
    float outer = shadowTap(vec2(-1.0, -1.0)) + shadowTap(vec2(1.0, -1.0)) + shadowTap(vec2(-1.0, 1.0)) +
                  shadowTap(vec2(1.0, 1.0));
    if (outer == 0.0 || outer == 4.0) return outer * 0.25;
    float lit = outer + shadowTapInBranch(vec2(0.0, 0.0)) + shadowTapInBranch(vec2(-1.0, 0.0)) +
                shadowTapInBranch(vec2(1.0, 0.0)) + shadowTapInBranch(vec2(0.0, -1.0)) + shadowTapInBranch(vec2(0.0, 1.0));
    return lit * (1.0 / 9.0);
#else
    float lit = shadowTap(vec2(-0.5, -0.5)) + shadowTap(vec2(0.5, -0.5)) + shadowTap(vec2(-0.5, 0.5)) +
                shadowTap(vec2(0.5, 0.5));
    return lit * 0.25;
#endif
}

// A point light's falloff: inverse square, windowed to zero at its range
// (1 - (d/range)^4, KHR_lights_punctual's recommendation); no window when unlimited.
float pointAttenuation(float distance2, float inverseRange2) {
    float ratio2 = distance2 * inverseRange2;
    return clamp(1.0 - ratio2 * ratio2, 0.0, 1.0) / distance2;
}

vec3 blinnPhongHalf(vec3 n, vec3 l, vec3 h, vec3 radiance, vec3 albedo) {
    float diffuse = max(dot(n, l), 0.0);
    // step() keeps the highlight off surfaces facing away, without a branch.
    float specular = pow(max(dot(n, h), 0.0), material.params.y) * material.params.x * step(0.0, dot(n, l));
    return radiance * (albedo * diffuse + vec3(specular));
}

vec3 blinnPhong(vec3 n, vec3 v, vec3 l, vec3 radiance, vec3 albedo) {
    return blinnPhongHalf(n, l, normalize(l + v), radiance, albedo);
}

void main() {
    vec4 base = baseColor();
#ifdef ALPHA_MASK
    if (base.a < material.params.z) discard;
#endif

#ifdef HAS_NORMAL_MAP
    // Sampled outside any branch: implicit-LOD sampling needs uniform control flow.
    vec3 m = texture(normalTexture, inUv).xyz * 2.0 - 1.0;
    m.xy *= material.emissiveNormalScale.w;
#if TIER >= 30
    vec3 n = normalize(inNormal);
    // Tangents come orthogonal from the loader; interpolation only bends them slightly.
    vec3 t = normalize(inTangent.xyz);
#else
    // ps2.0 saves two normalizations (6 slots): the interpolated frame is nearly unit
    // length, and the result is normalized below anyway.
    vec3 n = inNormal;
    vec3 t = inTangent.xyz;
#endif
    vec3 b = cross(n, t) * inTangent.w;
    n = normalize(mat3(t, b, n) * m);
#else
    vec3 n = normalize(inNormal);
#endif
    n *= gl_FrontFacing ? 1.0 : -1.0; // a scalar select, not a branch

    vec3 color = frame.ambientColor.rgb * base.rgb;
    vec3 sunRadiance = frame.sunColor.rgb * frame.sunDirection.w * sunShadow();
#if TIER >= 30
    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
    color += blinnPhong(n, v, frame.sunDirection.xyz, sunRadiance, base.rgb);
#else
    // Renormalized: across a large triangle the interpolated sun half vector shortens and
    // the floor would lose its highlight.
    color += blinnPhongHalf(n, frame.sunDirection.xyz, normalize(inSunHalf), sunRadiance, base.rgb);
#endif

#if TIER == 20 && POINT_LIGHTS >= 1
    // ps2.0 has no loops and 64 slots: the nearest point light that reaches the draw.
    {
        PointLight light = lights.pointLights[0];
        vec3 toLight = light.positionRange.xyz - inWorldPosition;
        float distance2 = max(dot(toLight, toLight), 1e-4);
        vec3 l = toLight * inversesqrt(distance2);
        float attenuation = pointAttenuation(distance2, light.coneScale.y);
        // No facing test on this highlight (2 slots ps2.0 does not have): a point light
        // behind a surface lights it with neither term once N.L and N.H fall below 0.
        vec3 radiance = light.colorIntensity.rgb * (light.colorIntensity.w * attenuation);
        float specular = pow(max(dot(n, inLightHalf), 0.0), material.params.y) * material.params.x;
        color += radiance * (base.rgb * max(dot(n, l), 0.0) + vec3(specular));
    }
#endif
#if TIER == 20
    color += base.rgb * inVertexLights;
#endif
#if TIER >= 30
    // The lights that reach the draw come first in its light block (light_sets.hpp).
    for (int i = 0; i < POINT_LIGHTS; ++i) {
        PointLight light = lights.pointLights[i];
        vec3 toLight = light.positionRange.xyz - inWorldPosition;
        float distance2 = max(dot(toLight, toLight), 1e-4);
        float inverseDistance = inversesqrt(distance2);
        vec3 l = toLight * inverseDistance;
        // pointAttenuation, its division by distance^2 taken from the inverse square root.
        float ratio2 = distance2 * light.coneScale.y;
        float attenuation = clamp(1.0 - ratio2 * ratio2, 0.0, 1.0) * (inverseDistance * inverseDistance);
#ifdef SPOT_LIGHTS
        // The cone without a branch: a point light's cone (cos -2, scale 1) passes everything.
        attenuation *= clamp((dot(-l, light.directionCone.xyz) - light.directionCone.w) * light.coneScale.x, 0.0, 1.0);
#endif
        color += blinnPhong(n, v, l, light.colorIntensity.rgb * light.colorIntensity.w * attenuation, base.rgb);
    }
#endif

    color += emission();
    outColor = vec4(color, base.a);
}
#endif
