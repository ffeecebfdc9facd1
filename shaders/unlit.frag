#version 460
// KHR_materials_unlit: the base colour (factor times map) as it is, with no light, shadow
// or emission, as the extension defines it for photogrammetry, baked lighting and
// stylised art. The same at every tier: one texture read and one multiply fit ps1.1, and
// a mask's discard is its texkill.
#include "include/bindings.glsl"
#include "include/features.glsl"

#ifdef USES_UV
layout(location = 3) in vec2 inUv;
#endif

layout(location = 0) out vec4 outColor;

void main() {
#ifdef HAS_BASE_COLOR_MAP
    vec4 base = material.baseColorFactor * texture(baseColorTexture, inUv);
#else
    vec4 base = material.baseColorFactor;
#endif
#ifdef ALPHA_MASK
    if (base.a < material.params.z) discard;
#endif
    outColor = base;
}
