#version 460
// The post chain's full-resolution pass (renderer/passes/post/composite_pass.hpp). At ps1.1
// the edges' four Roberts-cross taps come from here: its pixel shader reads interpolants only.
layout(location = 0) in vec2 inPosition; // clip space

#include "include/composite_push.glsl"

layout(location = 0) out vec2 outUv;
#if TIER == 11 && COMPOSITE_EDGES
layout(location = 1) out vec2 outUvRight;
layout(location = 2) out vec2 outUvDown;
layout(location = 3) out vec2 outUvDiagonal;
#endif

void main() {
    outUv = inPosition * 0.5 + 0.5;
#if TIER == 11 && COMPOSITE_EDGES
    outUvRight = outUv + vec2(post.texel.x, 0.0);
    outUvDown = outUv + vec2(0.0, post.texel.y);
    outUvDiagonal = outUv + post.texel.xy;
#endif
    gl_Position = vec4(inPosition, 0.0, 1.0);
}
