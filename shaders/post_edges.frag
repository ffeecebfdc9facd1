#version 460
// The edge post effect (renderer/passes/post/edge_pass.hpp): the lit frame with its edges darkened.
//   TIER 11: a Roberts cross of colour: |a - d|^2 + |b - c|^2 over the 2x2 taps.
//   TIER 20: Sobel on luminance, 3x3 taps at offsets computed here.
//   TIER 30: the same, and depth edges: the depth's Laplacian relative to 1 - depth
//            (proportional to 1/z), zero on planes, large at silhouettes and creases.
#include "include/edge_push.glsl"
layout(set = 0, binding = SW_EDGE_BINDING_COLOR) uniform sampler2D sceneColor;
layout(set = 0, binding = SW_EDGE_BINDING_DEPTH) uniform sampler2D sceneDepth;


layout(location = 0) in vec2 inUv;
#if TIER == 11
layout(location = 1) in vec2 inUvRight;
layout(location = 2) in vec2 inUvDown;
layout(location = 3) in vec2 inUvDiagonal;
#endif

layout(location = 0) out vec4 outColor;

#if TIER >= 20
float luminance(vec2 offset) {
    return dot(texture(sceneColor, inUv + offset * post.texel.xy).rgb, vec3(0.299, 0.587, 0.114));
}
#endif

#if TIER >= 30
float depthAt(vec2 offset) { return texture(sceneDepth, inUv + offset * post.texel.xy).r; }
#endif

void main() {
#if TIER == 11
    vec3 a = texture(sceneColor, inUv).rgb;
    vec3 b = texture(sceneColor, inUvRight).rgb;
    vec3 c = texture(sceneColor, inUvDown).rgb;
    vec3 d = texture(sceneColor, inUvDiagonal).rgb;
    vec3 p = a - d;
    vec3 q = b - c;
    // (difference - threshold) * strength as one mad: ps1.1 has 8 slots.
    float edge = clamp((dot(p, p) + dot(q, q)) * post.strengths.x - post.strengths.w, 0.0, 1.0);
    outColor = vec4(a * (1.0 - edge), 1.0);
#else
    float tl = luminance(vec2(-1.0, -1.0)), t = luminance(vec2(0.0, -1.0)), tr = luminance(vec2(1.0, -1.0));
    float l = luminance(vec2(-1.0, 0.0)), r = luminance(vec2(1.0, 0.0));
    float bl = luminance(vec2(-1.0, 1.0)), b = luminance(vec2(0.0, 1.0)), br = luminance(vec2(1.0, 1.0));
    float gx = (tr + 2.0 * r + br) - (tl + 2.0 * l + bl);
    float gy = (bl + 2.0 * b + br) - (tl + 2.0 * t + tr);
    // Sobel's weights sum to 4 a side: / 16 puts its square on the Roberts cross's scale.
    float edge = clamp((gx * gx + gy * gy) * (1.0 / 16.0) * post.strengths.x - post.strengths.w, 0.0, 1.0);
#if TIER >= 30
    float centre = depthAt(vec2(0.0));
    float laplacian = depthAt(vec2(-1.0, 0.0)) + depthAt(vec2(1.0, 0.0)) + depthAt(vec2(0.0, -1.0)) +
                      depthAt(vec2(0.0, 1.0)) - 4.0 * centre;
    edge = max(edge, clamp(abs(laplacian) / max(1.0 - centre, 1e-5) * post.strengths.y, 0.0, 1.0));
#endif
    outColor = vec4(texture(sceneColor, inUv).rgb * (1.0 - edge), 1.0);
#endif
}
