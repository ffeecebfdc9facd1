#version 460
// The glow's bright pass, into a quarter-resolution target (renderer/passes/post/glow_pass.hpp):
// four bilinear taps between the frame's texels cover the 4x4 block under the texel, each
// thresholded before they are averaged (a lamp a pixel wide still glows); what is brighter
// than the threshold keeps its hue, scaled by how far above it is.
#include "include/glow_push.glsl"

layout(set = 0, binding = SW_GLOW_BINDING_SOURCE) uniform sampler2D frame;

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

vec3 bright(vec2 offset) {
    vec3 c = texture(frame, inUv + offset * glow.step.xy).rgb;
    float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
    return c * (max(luminance - glow.settings.x, 0.0) / max(luminance, 1e-4));
}

void main() {
    vec3 sum = bright(vec2(-1.0, -1.0)) + bright(vec2(1.0, -1.0)) + bright(vec2(-1.0, 1.0)) + bright(vec2(1.0, 1.0));
    outColor = vec4(sum * 0.25, 1.0);
}
