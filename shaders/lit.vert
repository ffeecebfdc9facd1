#version 460
// TIER 30 and 20 pass what the fragment shader lights per pixel. TIER 11 (vs1.1) also
// lights per vertex, because a ps1.1 pixel shader cannot normalize or divide.
#include "include/bindings.glsl"
#include "include/features.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
#ifdef USES_TANGENT
layout(location = 2) in vec4 inTangent;
#endif
#ifdef USES_UV
layout(location = 3) in vec2 inUv;
#endif

layout(location = 0) out vec3 outWorldPosition; // TIER 11: the sun's light at the vertex
layout(location = 1) out vec3 outNormal;        // TIER 11: ambient light
#ifdef USES_TANGENT
layout(location = 2) out vec4 outTangent;
#endif
#ifdef USES_UV
layout(location = 3) out vec2 outUv;
#endif
layout(location = 4) out vec4 outShadowCoord;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
#ifdef USES_UV
    outUv = inUv;
#endif
    vec4 shadowClip = frame.lightViewProjection * world;
#if TIER == 11
    // The sun's projection is orthographic (w = 1): the texture coordinate is ready to
    // use unmodified, as ps1.1 requires. xyz: shadow map uv and depth.
    outShadowCoord = vec4(shadowClip.xy * 0.5 + 0.5, shadowClip.z - frame.shadowParams.x, 1.0);
    vec3 n = normalize(mat3(draw.normalMatrix) * inNormal);
    float diffuse = max(dot(n, frame.sunDirection.xyz), 0.0) * frame.sunDirection.w;
    outWorldPosition = frame.sunColor.rgb * diffuse;
    outNormal = frame.ambientColor.rgb;
#else
    outShadowCoord = shadowClip;
    outWorldPosition = world.xyz;
    outNormal = mat3(draw.normalMatrix) * inNormal;
#ifdef USES_TANGENT
    outTangent = vec4(mat3(draw.model) * inTangent.xyz, inTangent.w);
#endif
#endif
    gl_Position = frame.viewProjection * world;
}
