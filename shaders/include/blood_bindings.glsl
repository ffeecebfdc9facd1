// Descriptors of the blood film passes (renderer/render/blood_film_pass.hpp): set 0 is
// the scene's frame set, bound as the lit pass left it; set 1 holds the blood field's
// display (r: the wet film's coverage, g: the stain's; sims_shared.h SW_BLOOD_DISPLAY_*).
#ifndef SW_BLOOD_BINDINGS_GLSL
#define SW_BLOOD_BINDINGS_GLSL
#include "scene_bindings.h"
#include "shared_types.h"

layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_UNIFORMS, std140) uniform FrameBlock { FrameUniforms frame; };
layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_SHADOW_MAP) uniform sampler2DShadow shadowMap;
layout(set = SW_SET_BLOOD_FILM, binding = SW_BLOOD_FILM_BINDING_DISPLAY) uniform sampler2D bloodDisplay;

layout(push_constant, std430) uniform DrawBlock { DrawConstants draw; };

mat3 normalMatrix() { return mat3(draw.normalColumns[0].xyz, draw.normalColumns[1].xyz, draw.normalColumns[2].xyz); }
#endif
