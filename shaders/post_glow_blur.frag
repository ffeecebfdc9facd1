#version 460
// One direction of the glow's separable blur (glow.step says which): binomial weights,
// 9 taps at ps3.0, 5 at ps2.0 (renderer/passes/post/glow_pass.hpp).
#include "include/glow_push.glsl"

layout(set = 0, binding = SW_GLOW_BINDING_SOURCE) uniform sampler2D glowSource;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

vec3 tap(float offset) { return texture(glowSource, inUv + glow.step.xy * offset).rgb; }

void main() {
#if TIER >= 30
    vec3 sum = (tap(-4.0) + tap(4.0)) * (1.0 / 256.0) + (tap(-3.0) + tap(3.0)) * (8.0 / 256.0) +
               (tap(-2.0) + tap(2.0)) * (28.0 / 256.0) + (tap(-1.0) + tap(1.0)) * (56.0 / 256.0) + tap(0.0) * (70.0 / 256.0);
#else
    vec3 sum = (tap(-2.0) + tap(2.0)) * (1.0 / 16.0) + (tap(-1.0) + tap(1.0)) * (4.0 / 16.0) + tap(0.0) * (6.0 / 16.0);
#endif
    outColor = vec4(sum, 1.0);
}
