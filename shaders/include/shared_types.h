// Included by C++ and GLSL alike, so the uniform layouts cannot drift apart.
// std140: only vec4, mat4 and scalars packed into vec4s.
#ifndef SW_SHARED_TYPES_H
#define SW_SHARED_TYPES_H
#include "contract.h"

SW_CONTRACT_BEGIN

#define SW_MAX_POINT_LIGHTS 4
// The ps1.1 falloff volume lights distances below this fraction of a light's radius as
// if at it (renderer/render/light_volume.hpp).
#define SW_LIGHT_VOLUME_NEAR_FRACTION 0.05

// The ramp shader (shaders/ramp.frag, renderer/render/falloff_ramp.hpp): the ramp is read
// at min(half-Lambert, N.V * sharpness), so the outline (the ramp below its second band,
// 0.16) is where N.V < 0.16 / sharpness; a highlight above the cut is drawn, one below
// is not; a shadowed pixel's coordinate is held below the limit (the shadow band).
#define SW_RAMP_OUTLINE_SHARPNESS 2.0
#define SW_RAMP_HIGHLIGHT_CUT 0.35
#define SW_RAMP_SHADOW_LIMIT 0.45

SW_STRUCT(PointLight) {
    vec4 positionRange;   // xyz world position, w range (0: unlimited)
    vec4 colorIntensity;  // rgb linear colour, w intensity
    vec4 directionCone;   // xyz spot direction (towards where it shines), w cos(outer cone); -2 for point lights
    vec4 coneScale;       // x 1/(cos inner - cos outer), y 1/range^2 (0: unlimited), zw unused
    vec4 passParams;      // ps1.1's per-light pass: rgb colour scaled for the falloff volume, w 1/(2 radius)
};

SW_STRUCT(FrameUniforms) {
    mat4 viewProjection;
    mat4 lightViewProjection;  // world -> shadow map clip space
    vec4 cameraPosition;       // xyz; w 1
    vec4 sunDirection;         // xyz unit vector towards the light, w intensity
    vec4 sunColor;             // rgb linear
    vec4 sunRadiance;          // rgb sunColor times the intensity: a constant where ps1.1 has no slot to multiply
    vec4 ambientColor;         // rgb linear
    vec4 shadowBias;           // x depth bias, y one shadow-map texel (1/size)
    vec4 bloodAtlasTexel;      // xy one texel of the blood field's atlas (1/size), for the film's gradient
    vec4 time;                 // x the time in seconds, which swaying vertices follow (include/sway.glsl)
};

// Apart from FrameUniforms, so the tiers that light only with the sun do not spend
// their uniform constants on lights they never read.
SW_STRUCT(LightUniforms) {
    vec4 lightCount; // x number of point lights in use, y how many of them ps1.1's multipass lighting adds in passes (the first)
    PointLight pointLights[SW_MAX_POINT_LIGHTS];
};

SW_STRUCT(MaterialUniforms) {
    vec4 baseColorFactor;
    vec4 emissiveNormalScale;  // rgb emissive factor, w normal scale
    vec4 params;               // x specular strength, y shininess, z alpha cutoff (0: opaque), w unused
    vec4 highlightRemap;       // ps1.1: x = shininess / 4, y = 1 - x (shaders/specular_pass.frag)
};

SW_STRUCT(DrawConstants) {
    mat4 model;
    // The inverse transpose of the model's upper 3x3, as three columns (xyz used): the
    // 16 bytes this saves against a mat4 hold the light index of a per-light pass.
    vec4 normalColumns[3];
    vec4 lightIndex;   // x: the point light a per-light pass adds (ps1.1); y: the sway amplitude (m, include/sway.glsl)
};

SW_CONTRACT_END
#endif
