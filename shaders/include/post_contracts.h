// The post effects' bindings and push constants (renderer/passes/post): one table for
// C++ and the shaders. Each effect's set binds its images at 0, 1, ... in the order listed.
#ifndef SW_POST_CONTRACTS_H
#define SW_POST_CONTRACTS_H
#include "contract.h"

#define SW_EDGE_BINDING_COLOR 0 // the scene's colour (post_edges.frag)
#define SW_EDGE_BINDING_DEPTH 1 // and its depth

#define SW_GLOW_BINDING_SOURCE 0 // what the step reads (post_glow_*.frag)
#define SW_GLOW_BINDING_GLOW 1   // the combine step: the blurred glow

#define SW_GRADE_BINDING_FRAME 0 // the frame (post_grade.frag)
#define SW_GRADE_BINDING_LUT 1   // ps2.0 and ps3.0: the 3D table, on a square-root grid of linear light

#define SW_UPSCALE_BINDING_FRAME 0 // the frame at the render scale (post_upscale.frag)

SW_CONTRACT_BEGIN

SW_STRUCT(EdgePush) {
    vec4 texel;     // xy: one texel of the frame (1/width, 1/height)
    vec4 strengths; // x colour, y depth, w the colour threshold times the colour strength (edge_pass.hpp)
};

SW_STRUCT(GlowPush) {
    vec4 step;     // xy: the uv distance between blur taps
    vec4 settings; // x threshold (linear luminance), y strength (glow_pass.hpp)
};

SW_STRUCT(GradePush) {
    vec4 lutScaleOffset; // x, y: a [0, 1] coordinate to the table's texel centres (ps2.0, ps3.0)
    vec4 curve0;         // rgb: ps1.1's per-channel quadratic Bezier, its control points
    vec4 curve1;
    vec4 curve2;
};

SW_STRUCT(UpscalePush) {
    vec4 source; // xy: the scaled frame's size in texels, zw: one texel (1/width, 1/height)
};

SW_CONTRACT_END
#endif
