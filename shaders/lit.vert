#version 460
#include "include/bindings.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec2 outUv;
layout(location = 4) out vec4 outShadowCoord;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    outWorldPosition = world.xyz;
    outNormal = mat3(draw.normalMatrix) * inNormal;
    outTangent = vec4(mat3(draw.model) * inTangent.xyz, inTangent.w);
    outUv = inUv;
    outShadowCoord = frame.lightViewProjection * world;
    gl_Position = frame.viewProjection * world;
}
