#version 460
// The glow added back over the frame (renderer/render/glow_pass.hpp).
#include "include/glow_push.glsl"

layout(set = 0, binding = 0) uniform sampler2D frame;
layout(set = 0, binding = 1) uniform sampler2D glowed;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(texture(frame, inUv).rgb + texture(glowed, inUv).rgb * glow.params.y, 1.0);
}
