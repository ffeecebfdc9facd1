// Descriptor layout shared by the lit and shadow pipelines.
#ifndef SW_BINDINGS_GLSL
#define SW_BINDINGS_GLSL
#include "shared_types.h"

layout(set = 0, binding = 0, std140) uniform FrameBlock { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 2, std140) uniform LightBlock { LightUniforms lights; };
layout(set = 0, binding = 3) uniform samplerCube normalizationCube; // ps1.1 (normalization_cube.hpp)
layout(set = 0, binding = 5) uniform sampler2D falloffRamp;        // ramp.frag (falloff_ramp.hpp)

layout(set = 1, binding = 0, std140) uniform MaterialBlock { MaterialUniforms material; };
layout(set = 1, binding = 1) uniform sampler2D baseColorTexture;
layout(set = 1, binding = 2) uniform sampler2D normalTexture;
layout(set = 1, binding = 3) uniform sampler2D emissiveTexture;

layout(push_constant, std430) uniform DrawBlock { DrawConstants draw; };

mat3 normalMatrix() { return mat3(draw.normalColumns[0].xyz, draw.normalColumns[1].xyz, draw.normalColumns[2].xyz); }
#endif
