// The particle billboards' binding and push constants (renderer/render/particle_pass.cpp,
// shaders/sims/particle_billboard.*). The vertex stage reads the first 96 bytes, ps3.0's
// fragment stage the last 32.
#ifndef SW_BILLBOARD_CONTRACT_H
#define SW_BILLBOARD_CONTRACT_H
#include "contract.h"

#define SW_BILLBOARD_BINDING_SCENE_DEPTH 0 // ps3.0: the scene's depth, read-only and sampled

SW_CONTRACT_BEGIN

SW_STRUCT(BillboardPush) {
    mat4 viewProjection;
    vec4 right;        // xyz: the camera's right, world space
    vec4 up;           // xyz: its up
    vec4 depthFromNdc; // the projection's (P22, P32, P23, P33): view distance from a depth-buffer value
    vec4 softness;     // x 1/width, y 1/height of the target, z 1/fade distance
};

SW_CONTRACT_END
#endif
