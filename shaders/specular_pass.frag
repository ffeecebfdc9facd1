#version 460
// ps1.1's additive highlight: (N.H)^shininess as ps1.x hardware could afford it, one
// saturated mad that remaps N.H and two squarings: (1 - (1 - x) * s/4)^4 ~ x^s near x = 1
// (material.highlightRemap holds s/4 and 1 - s/4). The interpolated half vector is
// normalized by a normalization cube map, the ps1.x way.
#include "include/bindings.glsl"

layout(location = 0) in vec3 inHalfVector;
layout(location = 1) in vec3 inSpecularColor;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inShadowCoord;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = texture(normalTexture, inUv).xyz * 2.0 - 1.0;
    vec3 h = texture(normalizationCube, inHalfVector).xyz * 2.0 - 1.0;
    float x = dot(n, h);
    float s = clamp(x * material.highlightRemap.x + material.highlightRemap.y, 0.0, 1.0);
    s *= s;
    s *= s;
    float lit = texture(shadowMap, inShadowCoord.xyz);
    outColor = vec4(inSpecularColor * (s * lit), 0.0);
}
