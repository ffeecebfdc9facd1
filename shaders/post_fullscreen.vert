#version 460
// The full-screen triangle of the post effects that read their inputs at the pixel's own
// uv (renderer/render/fullscreen.hpp): the glow's passes.
layout(location = 0) in vec2 inPosition; // clip space

layout(location = 0) out vec2 outUv;

void main() {
    outUv = inPosition * 0.5 + 0.5;
    gl_Position = vec4(inPosition, 0.0, 1.0);
}
