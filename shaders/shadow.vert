#version 460
// Depth-only pass from the sun: positions only.
#include "include/bindings.glsl"

layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = frame.lightViewProjection * (draw.model * vec4(inPosition, 1.0));
}
