#version 460
// The glow added back over the frame (renderer/passes/post/glow_pass.hpp).
#include "include/glow_push.glsl"

layout(set = 0, binding = SW_GLOW_BINDING_SOURCE) uniform sampler2D frame;
layout(set = 0, binding = SW_GLOW_BINDING_GLOW) uniform sampler2D glowed;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(texture(frame, inUv).rgb + texture(glowed, inUv).rgb * glow.settings.y, 1.0);
}
