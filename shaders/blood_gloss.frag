#version 460
// The wet film's highlight, added over the stain pass (ps2.0 and ps3.0): the surface
// normal bent by the gradient of the film's coverage, so drops and runs catch the sun
// at their edges, and a glossy Blinn-Phong lobe scaled by how wet the texel is. Dried
// stain adds nothing here: it is matte.
//   ps3.0: the gradient from central differences (4 taps), the view vector per pixel,
//          and the sun's shadow filtered from 4 taps.
//   ps2.0: forward differences (3 taps), the half vector from the vertex, one shadow tap.
// The atlas's axes are taken as the surface's tangent frame (the level generator lays
// the atlas out along TEXCOORD_0's axes); frame.bloodAtlasTexel.xy is one atlas texel.
#include "include/blood_bindings.glsl"

layout(location = 0) in vec2 inAtlasUv;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec4 inShadowCoord;
#if TIER >= 30
layout(location = 4) in vec3 inWorldPosition;
#else
layout(location = 4) in vec3 inSunHalf;
#endif
layout(location = 0) out vec4 outColor;

const float FILM_BUMP = 3.0;        // normal tilt per unit of coverage change across a texel
const float FILM_SHININESS = 96.0;
const float FILM_GLOSS = 1.6;

void main() {
    vec2 texel = frame.bloodAtlasTexel.xy;
    float wet = texture(bloodDisplay, inAtlasUv).r;
#if TIER >= 30
    // ps3.0 branches: a dry pixel (most of the scissored region) skips the rest. The
    // taps below take an explicit LOD: implicit-LOD sampling is not allowed in
    // non-uniform flow control (the display has one level).
    if (wet <= 0.0) discard;
    float left = textureLod(bloodDisplay, inAtlasUv - vec2(texel.x, 0.0), 0.0).r;
    float right = textureLod(bloodDisplay, inAtlasUv + vec2(texel.x, 0.0), 0.0).r;
    float down = textureLod(bloodDisplay, inAtlasUv - vec2(0.0, texel.y), 0.0).r;
    float up = textureLod(bloodDisplay, inAtlasUv + vec2(0.0, texel.y), 0.0).r;
    vec2 gradient = vec2(right - left, up - down) * 0.5;
    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
    vec3 h = normalize(frame.sunDirection.xyz + v);
    vec2 shadowTexel = vec2(frame.shadowBias.y * 0.5);
    float shadow = 0.25 * (textureLod(shadowMap, vec3(inShadowCoord.xy + vec2(-shadowTexel.x, -shadowTexel.y), inShadowCoord.z), 0.0) +
                           textureLod(shadowMap, vec3(inShadowCoord.xy + vec2(shadowTexel.x, -shadowTexel.y), inShadowCoord.z), 0.0) +
                           textureLod(shadowMap, vec3(inShadowCoord.xy + vec2(-shadowTexel.x, shadowTexel.y), inShadowCoord.z), 0.0) +
                           textureLod(shadowMap, vec3(inShadowCoord.xy + vec2(shadowTexel.x, shadowTexel.y), inShadowCoord.z), 0.0));
#else
    float right = texture(bloodDisplay, inAtlasUv + vec2(texel.x, 0.0)).r;
    float up = texture(bloodDisplay, inAtlasUv + vec2(0.0, texel.y)).r;
    vec2 gradient = vec2(right - wet, up - wet);
    vec3 h = normalize(inSunHalf);
    float shadow = texture(shadowMap, inShadowCoord.xyz);
#endif
    vec3 n = normalize(inNormal);
    vec3 t = inTangent.xyz;
    vec3 b = cross(n, t) * inTangent.w;
    n = normalize(n - (t * gradient.x + b * gradient.y) * FILM_BUMP);
    float facing = step(0.0, dot(n, frame.sunDirection.xyz));
    float highlight = pow(max(dot(n, h), 0.0), FILM_SHININESS) * FILM_GLOSS * wet * facing;
    outColor = vec4(frame.sunColor.rgb * (frame.sunDirection.w * shadow * highlight), 0.0);
}
