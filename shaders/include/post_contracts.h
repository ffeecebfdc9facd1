// The post effects' bindings and push constants (renderer/passes/post): one table for
// C++ and the shaders. Each effect's set binds its images at 0, 1, ... in the order listed.
#ifndef SW_POST_CONTRACTS_H
#define SW_POST_CONTRACTS_H
#include "contract.h"

#define SW_EDGE_BINDING_COLOR 0 // the scene's colour (post_edges.frag)
#define SW_EDGE_BINDING_DEPTH 1 // and its depth

#define SW_GLOW_BINDING_SOURCE 0 // what the step reads (post_glow_*.frag)
#define SW_GLOW_BINDING_GLOW 1   // the combine step: the blurred glow

SW_CONTRACT_BEGIN

SW_STRUCT(EdgePush) {
    vec4 texel;     // xy: one texel of the frame (1/width, 1/height)
    vec4 strengths; // x colour, y depth, w the colour threshold times the colour strength (edge_pass.hpp)
};

SW_STRUCT(GlowPush) {
    vec4 step;     // xy: the uv distance between blur taps
    vec4 settings; // x threshold (linear luminance), y strength (glow_pass.hpp)
};

SW_CONTRACT_END
#endif
