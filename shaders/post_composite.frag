#version 460
// The post chain's full-resolution pass (renderer/passes/post/composite_pass.hpp): the
// frame with what each effect asked is folded in, in this order, each when its define is 1.
//   COMPOSITE_EDGES: the edges darkened (edge_pass.hpp).
//     TIER 11: a Roberts cross of colour: |a - d|^2 + |b - c|^2 over the 2x2 taps.
//     TIER 20: Sobel on luminance: the 8 neighbours read unfiltered through the frame's
//              raw view (its sRGB bytes without the decode, half the cost of a decoded
//              tap on a CPU rasteriser), squared back to about linear light.
//     TIER 30: the same, and depth edges: the depth's Laplacian relative to 1 - depth
//              (proportional to 1/z), zero on planes, large at silhouettes and creases.
//   COMPOSITE_GLOW: the blurred glow added, one bilinear tap of its quarter-size image's
//              raw view (glow_pass.hpp), decoded by 0.75 x^2 + 0.25 x^3, within 0.005 of
//              sRGB's curve above 0.1 (squaring alone, as the edge taps do, brightens
//              the glow's mid-tones by a fifth).
//   COMPOSITE_GRADE: the colour grade (grade_pass.hpp).
//     TIER 30, 20: the 3D table, read at the colour's square root: a dependent read.
//     TIER 11:     each channel through its own quadratic Bezier: three lerps.
// ps1.1's 4 reads and 8 slots hold one of these per pass: the chain runs one pass each there.
#include "include/composite_push.glsl"

layout(set = 0, binding = SW_COMPOSITE_BINDING_FRAME) uniform sampler2D frame;
#if COMPOSITE_EDGES && TIER >= 20
layout(set = 0, binding = SW_COMPOSITE_BINDING_FRAME_RAW) uniform sampler2D frameRaw;
#endif
#if COMPOSITE_EDGES && TIER >= 30
layout(set = 0, binding = SW_COMPOSITE_BINDING_DEPTH) uniform sampler2D sceneDepth;
#endif
#if COMPOSITE_GLOW
layout(set = 0, binding = SW_COMPOSITE_BINDING_GLOW) uniform sampler2D glowed;
#endif
#if COMPOSITE_GRADE && TIER != 11
layout(set = 0, binding = SW_COMPOSITE_BINDING_LUT) uniform sampler3D table;
#endif

layout(location = 0) in vec2 inUv;
#if TIER == 11 && COMPOSITE_EDGES
layout(location = 1) in vec2 inUvRight;
layout(location = 2) in vec2 inUvDown;
layout(location = 3) in vec2 inUvDiagonal;
#endif
layout(location = 0) out vec4 outColor;

#if COMPOSITE_EDGES && TIER >= 20
float luminance(vec2 offset) {
    vec3 encoded = texture(frameRaw, inUv + offset * post.texel.xy).rgb;
    return dot(encoded * encoded, vec3(0.299, 0.587, 0.114));
}
#endif
#if COMPOSITE_EDGES && TIER >= 30
float depthAt(vec2 offset) { return texture(sceneDepth, inUv + offset * post.texel.xy).r; }
#endif

void main() {
    vec3 c = texture(frame, inUv).rgb;
#if COMPOSITE_EDGES
#if TIER == 11
    vec3 p = c - texture(frame, inUvDiagonal).rgb;
    vec3 q = texture(frame, inUvRight).rgb - texture(frame, inUvDown).rgb;
    // (difference - threshold) * strength as one mad: ps1.1 has 8 slots.
    float edge = clamp((dot(p, p) + dot(q, q)) * post.edges.x - post.edges.w, 0.0, 1.0);
#else
    float tl = luminance(vec2(-1.0, -1.0)), t = luminance(vec2(0.0, -1.0)), tr = luminance(vec2(1.0, -1.0));
    float l = luminance(vec2(-1.0, 0.0)), r = luminance(vec2(1.0, 0.0));
    float bl = luminance(vec2(-1.0, 1.0)), b = luminance(vec2(0.0, 1.0)), br = luminance(vec2(1.0, 1.0));
    float gx = (tr + 2.0 * r + br) - (tl + 2.0 * l + bl);
    float gy = (bl + 2.0 * b + br) - (tl + 2.0 * t + tr);
    // Sobel's weights sum to 4 a side: / 16 puts its square on the Roberts cross's scale.
    float edge = clamp((gx * gx + gy * gy) * (1.0 / 16.0) * post.edges.x - post.edges.w, 0.0, 1.0);
#if TIER >= 30
    float centre = depthAt(vec2(0.0));
    float laplacian = depthAt(vec2(-1.0, 0.0)) + depthAt(vec2(1.0, 0.0)) + depthAt(vec2(0.0, -1.0)) +
                      depthAt(vec2(0.0, 1.0)) - 4.0 * centre;
    edge = max(edge, clamp(abs(laplacian) / max(1.0 - centre, 1e-5) * post.edges.y, 0.0, 1.0));
#endif
#endif
    c *= 1.0 - edge;
#endif
#if COMPOSITE_GLOW
    vec3 glow = texture(glowed, inUv).rgb;
    c += glow * glow * (glow * 0.25 + 0.75) * post.glow.x;
#endif
#if COMPOSITE_GRADE
#if TIER == 11
    vec3 low = mix(post.curve0.rgb, post.curve1.rgb, c);
    vec3 high = mix(post.curve1.rgb, post.curve2.rgb, c);
    c = mix(low, high, c);
#else
    c = texture(table, sqrt(clamp(c, 0.0, 1.0)) * post.lutScaleOffset.x + post.lutScaleOffset.y).rgb;
#endif
#endif
    outColor = vec4(c, 1.0);
}
