#version 450
// A vertex shader reading a texture (explicit LOD): vs3.0 only.
layout(location = 0) in vec4 position;
layout(set = 0, binding = 0) uniform sampler2D heightMap;
layout(set = 0, binding = 1) uniform Camera {
    mat4 viewProjection;
};

void main() {
    float height = textureLod(heightMap, position.xz, 0.0).r;
    gl_Position = viewProjection * (position + vec4(0.0, height, 0.0, 0.0));
}
