#version 460
// The course article's falloff + specular shader: the light a surface gets is read from
// a 1D ramp (falloff_ramp.hpp) at min(half-Lambert, facing * sharpness), so the ramp's
// bands draw the shading and its dark left end the outline; the highlight is cut to a
// hard-edged spot. Sun only. Per tier:
//   TIER 30, 20: the coordinate per pixel (a dependent read), the sun's shadow from 4
//                hardware-compare taps pulling the coordinate into the shadow band.
//   TIER 11:     the coordinate and highlight from the vertex, one shadow tap dimming.
#include "include/bindings.glsl"
#include "include/features.glsl"

#if TIER != 11
layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
#endif
#ifdef USES_UV
layout(location = 3) in vec2 inUv;
#endif
layout(location = 4) in vec4 inShadowCoord;
#if TIER == 11
layout(location = 5) in vec2 inFalloff;
layout(location = 6) in vec3 inHighlight;
#endif

layout(location = 0) out vec4 outColor;

vec4 baseColor() {
#ifdef HAS_BASE_COLOR_MAP
    return material.baseColorFactor * texture(baseColorTexture, inUv);
#else
    return material.baseColorFactor;
#endif
}

void main() {
    vec4 base = baseColor();
    vec3 sun = frame.sunColor.rgb * frame.sunDirection.w;
#if TIER == 11
    float lit = texture(shadowMap, inShadowCoord.xyz);
    vec3 ramp = texture(falloffRamp, inFalloff).rgb;
    // In the shadow the ramp is dimmed towards its shadow band, and the highlight goes.
    // Ordered for ps1.1's two temporaries: x 0.4 + shadow (x 0.6 + highlight), x = base ramp sun.
    vec3 x = base.rgb * ramp * sun;
    outColor = vec4(x * 0.4 + lit * (x * 0.6 + inHighlight), 1.0); // opaque: the ramp has no alpha mask
#else
    float lit = (texture(shadowMap, vec3(inShadowCoord.xy + vec2(-0.5, -0.5) * frame.shadowBias.y, inShadowCoord.z)) +
                 texture(shadowMap, vec3(inShadowCoord.xy + vec2(0.5, -0.5) * frame.shadowBias.y, inShadowCoord.z)) +
                 texture(shadowMap, vec3(inShadowCoord.xy + vec2(-0.5, 0.5) * frame.shadowBias.y, inShadowCoord.z)) +
                 texture(shadowMap, vec3(inShadowCoord.xy + vec2(0.5, 0.5) * frame.shadowBias.y, inShadowCoord.z))) * 0.25;
    vec3 n = normalize(inNormal) * (gl_FrontFacing ? 1.0 : -1.0);
    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
    vec3 l = frame.sunDirection.xyz;
    // A shadowed pixel is lit like one turned from the sun: its half-Lambert stays in the
    // ramp's shadow band.
    float halfLambert = dot(n, l) * 0.5 + 0.5;
    float shaded = mix(min(halfLambert, SW_RAMP_SHADOW_LIMIT), halfLambert, lit);
    float falloff = min(shaded, dot(n, v) * SW_RAMP_OUTLINE_SHARPNESS);
    vec3 ramp = texture(falloffRamp, vec2(falloff, 0.5)).rgb;
    float highlight = pow(max(dot(n, normalize(l + v)), 0.0), material.params.y) * material.params.x;
    float spot = step(SW_RAMP_HIGHLIGHT_CUT, highlight) * step(0.0, dot(n, l)) * lit;
    outColor = vec4(base.rgb * sun * ramp + sun * spot, base.a);
#endif
}
