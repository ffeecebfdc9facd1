#version 460
// The glow's bright pass, into a half-resolution target: one bilinear tap averages the
// 2x2 texels under it; what is brighter than the threshold keeps its hue, scaled by how
// far above it is (renderer/passes/post/glow_pass.hpp).
#include "include/glow_push.glsl"

layout(set = 0, binding = SW_GLOW_BINDING_SOURCE) uniform sampler2D frame;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 c = texture(frame, inUv).rgb;
    float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
    outColor = vec4(c * (max(luminance - glow.settings.x, 0.0) / max(luminance, 1e-4)), 1.0);
}
