// Descriptor layout shared by the lit and shadow pipelines.
#ifndef SW_BINDINGS_GLSL
#define SW_BINDINGS_GLSL
#include "scene_bindings.h"
#include "shared_types.h"

layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_UNIFORMS, std140) uniform FrameBlock { FrameUniforms frame; };
layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_SHADOW_MAP) uniform sampler2DShadow shadowMap;
layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_LIGHTS, std140) uniform LightBlock { LightUniforms lights; };
layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_NORMALIZATION_CUBE) uniform samplerCube normalizationCube; // ps1.1 (normalization_cube.hpp)
layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_FALLOFF_RAMP) uniform sampler2D falloffRamp;        // ramp.frag (falloff_ramp.hpp)
layout(set = SW_SET_FRAME, binding = SW_FRAME_BINDING_LIGHT_VOLUME) uniform sampler3D lightFalloff;      // ps1.1 (light_volume.hpp)

layout(set = SW_SET_MATERIAL, binding = SW_MATERIAL_BINDING_UNIFORMS, std140) uniform MaterialBlock { MaterialUniforms material; };
layout(set = SW_SET_MATERIAL, binding = SW_MATERIAL_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(set = SW_SET_MATERIAL, binding = SW_MATERIAL_BINDING_NORMAL) uniform sampler2D normalTexture;
layout(set = SW_SET_MATERIAL, binding = SW_MATERIAL_BINDING_EMISSIVE) uniform sampler2D emissiveTexture;

layout(push_constant, std430) uniform DrawBlock { DrawConstants draw; };

mat3 normalMatrix() { return mat3(draw.normalColumns[0].xyz, draw.normalColumns[1].xyz, draw.normalColumns[2].xyz); }
#endif
