#version 460
// A round, soft-edged spot: the colour fades as 1 - r^2 from the quad's centre. Colours
// are premultiplied, so one blend state draws both kinds of effect: an additive effect
// carries alpha 0 (ONE, ONE_MINUS_SRC_ALPHA then adds it), an alpha effect its alpha.
// At ps1.1 the pipeline blends ONE, ONE: everything adds, and order does not matter.
// At ps2.0 and ps3.0 the spot also fades as it nears the scene behind it (soft particles),
// so a billboard cutting into a wall shows no hard line: one read of the scene's depth, at
// the pixel's screen position (gl_FragCoord at ps3.0; at ps2.0, which has no vPos, the
// clip position from the vertex divided here: a dependent read).
layout(location = 0) in vec4 inColour;
layout(location = 1) in vec2 inCorner;
#if TIER == 20
layout(location = 2) in vec4 inScreen;
#endif

layout(location = 0) out vec4 outColour;

#if TIER >= 20
#include "include/billboard_contract.h"
layout(set = 0, binding = SW_BILLBOARD_BINDING_SCENE_DEPTH) uniform sampler2D sceneDepth;
layout(push_constant, std430) uniform BillboardBlock { BillboardPush soft; };

// A depth-buffer value's distance from the eye along the view direction.
float viewDistance(float d) {
    return (d * soft.depthFromNdc.w - soft.depthFromNdc.y) / (d * soft.depthFromNdc.z - soft.depthFromNdc.x);
}
#endif

void main() {
    float falloff = clamp(1.0 - dot(inCorner, inCorner), 0.0, 1.0);
#if TIER >= 30
    const float scene = viewDistance(texture(sceneDepth, gl_FragCoord.xy * soft.softness.xy).r);
    falloff *= clamp((scene - viewDistance(gl_FragCoord.z)) * soft.softness.z, 0.0, 1.0);
#elif TIER == 20
    const float w = 1.0 / inScreen.w;
    const float scene = viewDistance(texture(sceneDepth, inScreen.xy * w).r);
    falloff *= clamp((scene - viewDistance(inScreen.z * w)) * soft.softness.z, 0.0, 1.0);
#endif
    outColour = inColour * falloff;
}
