#version 460
// The blood on a surface as a transmittance, multiplied over everything the lit passes
// drew there (blend DST_COLOR, ZERO): the wet film tints red, the dried stain darkens
// to brown. One texture read, so it is the whole look at ps1.1 (a flat stain) and the
// first of two passes at ps2.0 and ps3.0.
#include "include/blood_bindings.glsl"

layout(location = 0) in vec2 inAtlasUv;
layout(location = 0) out vec4 outColor;

// What full coverage lets through, per channel (linear).
const vec3 WET_TRANSMITTANCE = vec3(0.32, 0.02, 0.015);
const vec3 STAIN_TRANSMITTANCE = vec3(0.20, 0.07, 0.05);

void main() {
    vec4 blood = texture(bloodDisplay, inAtlasUv);
    // Where there is no blood the pixel keeps its colour: no blend (texkill at ps1.1).
    if (blood.r + blood.g <= 0.0) discard;
    vec3 wet = mix(vec3(1.0), WET_TRANSMITTANCE, blood.r);
    outColor = vec4(wet * mix(vec3(1.0), STAIN_TRANSMITTANCE, blood.g), 1.0);
}
