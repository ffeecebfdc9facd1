#version 450
// `if (c) discard;` is texkill, which every tier has: no flow control.
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform sampler2D albedo;

void main() {
    vec4 texel = texture(albedo, uv);
    if (texel.a < 0.5)
        discard;
    colour = texel;
}
