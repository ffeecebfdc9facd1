#version 460
// The colour grade (renderer/passes/post/grade_pass.hpp): the frame through a .cube table.
//   TIER 30, 20: the 3D table, read at the colour's square root (the table is resampled on
//                that grid, close to how sRGB spaces tones, so shadows keep their texels):
//                a dependent read, its output linear light.
//   TIER 11:     no dependent read: each channel through its own quadratic Bezier, fitted
//                to the table's grey axis: three lerps, the curve's control points constants.
#include "include/post_contracts.h"

layout(set = 0, binding = SW_GRADE_BINDING_FRAME) uniform sampler2D frame;
#if TIER != 11
layout(set = 0, binding = SW_GRADE_BINDING_LUT) uniform sampler3D table;
#endif
layout(push_constant, std430) uniform GradeBlock { GradePush grade; };

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 c = texture(frame, inUv).rgb;
#if TIER == 11
    vec3 low = mix(grade.curve0.rgb, grade.curve1.rgb, c);
    vec3 high = mix(grade.curve1.rgb, grade.curve2.rgb, c);
    outColor = vec4(mix(low, high, c), 1.0);
#else
    vec3 u = sqrt(clamp(c, 0.0, 1.0));
    outColor = vec4(texture(table, u * grade.lutScaleOffset.x + grade.lutScaleOffset.y).rgb, 1.0);
#endif
}
