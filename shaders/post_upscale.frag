#version 460
// The 3D frame, rendered at --render-scale, brought to the output's size before the HUD
// (renderer/passes/upscale_pass.hpp).
//   TIER 11: one bilinear tap (a ps1.1 pixel reads at its interpolant).
//   TIER 20, 30: Catmull-Rom, sharper than bilinear: its 4x4 texels as bilinear taps, the
//            middle two weights of each axis merged into one tap between them, the four
//            corner taps left out (five reads).
#include "include/post_contracts.h"

layout(set = 0, binding = SW_UPSCALE_BINDING_FRAME) uniform sampler2D frameTexture;
layout(push_constant, std430) uniform UpscaleBlock { UpscalePush upscale; };

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

#if TIER == 11
void main() { outColor = texture(frameTexture, inUv); }
#else
void main() {
    vec2 texel = inUv * upscale.source.xy - 0.5;
    vec2 origin = floor(texel);
    vec2 f = texel - origin;
    // Catmull-Rom's weights for the texels at -1, 0, 1, 2 from the origin.
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);
    vec2 w12 = w1 + w2;
    // The uvs of the three taps per axis: the outer texels' centres, and the point between
    // the middle two where bilinear filtering weighs them w1 : w2.
    vec2 uv0 = (origin - 0.5) * upscale.source.zw;
    vec2 uv12 = (origin + 0.5 + w2 / w12) * upscale.source.zw;
    vec2 uv3 = (origin + 2.5) * upscale.source.zw;
    // The four corner taps weigh little (w0 * w3 and the like): left out, the other five
    // renormalized, Catmull-Rom at a little over half the reads.
    float centre = w12.x * w12.y;
    vec4 color = texture(frameTexture, uv12) * centre +
                 texture(frameTexture, vec2(uv0.x, uv12.y)) * (w0.x * w12.y) +
                 texture(frameTexture, vec2(uv3.x, uv12.y)) * (w3.x * w12.y) +
                 texture(frameTexture, vec2(uv12.x, uv0.y)) * (w12.x * w0.y) +
                 texture(frameTexture, vec2(uv12.x, uv3.y)) * (w12.x * w3.y);
    color /= centre + w12.y * (w0.x + w3.x) + w12.x * (w0.y + w3.y);
    // The negative lobes can overshoot at a hard edge: held to what the target stores.
    outColor = clamp(color, 0.0, 1.0);
}
#endif
