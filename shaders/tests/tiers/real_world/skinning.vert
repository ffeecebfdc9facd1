#version 450
// Skinning with a large uniform array of joints and push constants.
layout(set = 0, binding = 0) uniform Joints { mat4 joints[128]; };
layout(push_constant) uniform Draw { mat4 viewProjection; uint firstJoint; } draw;
layout(location = 0) in vec3 position;
layout(location = 1) in uvec4 jointIndices;
layout(location = 2) in vec4 weights;
layout(location = 0) out vec3 worldPosition;
void main() {
    mat4 skin = mat4(0.0);
    for (int i = 0; i < 4; ++i) skin += weights[i] * joints[draw.firstJoint + jointIndices[i]];
    vec4 world = skin * vec4(position, 1.0);
    worldPosition = world.xyz;
    gl_Position = draw.viewProjection * world;
}
