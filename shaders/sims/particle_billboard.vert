#version 460
// A camera-facing quad per particle: instance attributes from particle_expand.comp
// (centre and size, premultiplied colour), corner per vertex of a 4-vertex strip. The
// camera's right and up vectors span the quad, so it faces the camera without a matrix.
layout(location = 0) in vec2 inCorner;       // per vertex: (+-1, +-1)
layout(location = 1) in vec4 inCentreSize;   // per instance: world centre, half size
layout(location = 2) in vec4 inColour;       // per instance: premultiplied rgb, alpha (0: additive)

#include "include/billboard_contract.h"
layout(push_constant, std430) uniform BillboardBlock { BillboardPush camera; };

layout(location = 0) out vec4 outColour;
layout(location = 1) out vec2 outCorner;
#if TIER == 20
// ps2.0 has no screen position register (vPos): the clip position, biased so that xy / w
// is the depth texture's coordinate and z / w the fragment's own depth, both after the
// per-pixel divide.
layout(location = 2) out vec4 outScreen;
#endif

void main() {
    vec3 world = inCentreSize.xyz + (camera.right.xyz * inCorner.x + camera.up.xyz * inCorner.y) * inCentreSize.w;
    outColour = inColour;
    outCorner = inCorner;
    gl_Position = camera.viewProjection * vec4(world, 1.0);
#if TIER == 20
    outScreen = vec4((gl_Position.xy + gl_Position.w) * 0.5, gl_Position.zw);
#endif
}
