#version 450
// The course article's falloff + specular pixel shader (Cg, lines 21-35), in GLSL.
// fxc counts it as 1 texture + 8 arithmetic slots: tex1D; normalize (nrm, 3);
// dot (dp3, 1); pow (3); add (1). It fits ps2.0 and is too much for ps1.1, which has
// neither nrm nor pow.
layout(location = 0) in float inFalloffU;   // TEXCOORD0
layout(location = 1) in vec3 inNormal;      // TEXCOORD1
layout(location = 2) in vec3 inHalfVector;  // TEXCOORD2
layout(location = 0) out vec4 outColour;    // COLOR

layout(set = 0, binding = 0) uniform sampler1D falloffRamp;

void main() {
    vec4 falloffColour = texture(falloffRamp, inFalloffU);
    vec3 normal = normalize(inNormal);
    float specular = dot(inHalfVector, normal);
    specular = pow(specular, 100.0);
    outColour = falloffColour + specular;
}
