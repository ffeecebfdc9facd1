// The post effects' bindings and push constants (renderer/passes/post): one table for
// C++ and the shaders. Each effect's set binds its images at 0, 1, ... in the order listed.
#ifndef SW_POST_CONTRACTS_H
#define SW_POST_CONTRACTS_H
#include "contract.h"

#define SW_GLOW_BINDING_SOURCE 0 // what a glow step reads (post_glow_*.frag)

// The post chain's full-resolution pass (post_composite.frag): every binding is written,
// the ones a variant does not read with the frame's view.
#define SW_COMPOSITE_BINDING_FRAME 0     // the frame as the scene left it (linear light)
#define SW_COMPOSITE_BINDING_FRAME_RAW 1 // the same bytes without the sRGB decode: the edge taps
#define SW_COMPOSITE_BINDING_DEPTH 2     // ps3.0's depth edges
#define SW_COMPOSITE_BINDING_GLOW 3      // the blurred glow's raw view, at a quarter of the frame's size
#define SW_COMPOSITE_BINDING_LUT 4       // the grade's 3D table (ps2.0, ps3.0), on a square-root grid of linear light
#define SW_COMPOSITE_BINDINGS 5

#define SW_UPSCALE_BINDING_FRAME 0 // the frame at the render scale (post_upscale.frag)

SW_CONTRACT_BEGIN

SW_STRUCT(GlowPush) {
    vec4 step;     // xy: the uv distance between blur taps; the bright pass: one texel of the frame
    vec4 settings; // x threshold (linear luminance) (glow_pass.hpp)
};

SW_STRUCT(CompositePush) {
    vec4 texel;          // xy: one texel of the frame (1/width, 1/height)
    vec4 edges;          // x colour strength, y depth strength, w the colour threshold times the colour strength (edge_pass.hpp)
    vec4 glow;           // x the blurred glow's weight (glow_pass.hpp)
    vec4 lutScaleOffset; // x, y: a [0, 1] coordinate to the grade table's texel centres (ps2.0, ps3.0)
    vec4 curve0;         // rgb: ps1.1's per-channel quadratic Bezier, its control points (grade_pass.hpp)
    vec4 curve1;
    vec4 curve2;
};

SW_STRUCT(UpscalePush) {
    vec4 source; // xy: the scaled frame's size in texels, zw: one texel (1/width, 1/height)
};

SW_CONTRACT_END
#endif
