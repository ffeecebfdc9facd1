#version 460
// The 2D overlay (HUD, menus): one instance per quad, placed in pixels from the top-left
// corner and mapped to clip space here. The corners are a vertex buffer, not
// gl_VertexIndex bits: vs1.1 has no integer arithmetic.
layout(location = 0) in vec2 inCorner; // per vertex: (0 or 1, 0 or 1)
layout(location = 1) in vec4 inRect;   // per instance: x, y, width, height in pixels
layout(location = 2) in vec4 inAtlas;  // u0, v0, u1, v1
layout(location = 3) in vec4 inColour; // premultiplied

#include "include/overlay_contract.h"
layout(push_constant, std430) uniform OverlayBlock { OverlayPush target; };

layout(location = 0) out vec4 outColour;
layout(location = 1) out vec2 outUv;

void main() {
    vec2 pixel = inRect.xy + inCorner * inRect.zw;
    outUv = mix(inAtlas.xy, inAtlas.zw, inCorner);
    outColour = inColour;
    gl_Position = vec4(pixel * target.pixelToClip.xy + target.pixelToClip.zw, 0.0, 1.0);
}
