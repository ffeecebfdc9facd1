#version 450
// The course article's falloff + specular vertex shader (Cg, lines 1-20), in GLSL.
layout(location = 0) in vec4 inPosition; // POSITION
layout(location = 1) in vec3 inNormal;   // NORMAL
layout(location = 0) out float outFalloffU;  // TEXCOORD0
layout(location = 1) out vec3 outNormal;     // TEXCOORD1
layout(location = 2) out vec3 outHalfVector; // TEXCOORD2

layout(set = 0, binding = 0) uniform Object {
    mat4 transformationMatrix;
    vec3 lightPosition;
    vec3 eyePosition;
};

void main() {
    gl_Position = transformationMatrix * inPosition;
    vec3 eyeVector = normalize(eyePosition - inPosition.xyz);
    outFalloffU = dot(inNormal, eyeVector);
    vec3 lightDir = normalize(lightPosition - inPosition.xyz);
    outHalfVector = normalize(lightDir + eyeVector);
    outNormal = inNormal;
}
