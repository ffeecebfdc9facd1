// Derived switches for the feature defines in renderer/render/variant_key.hpp, so the
// vertex and fragment interfaces agree on what they pass.
#ifndef SW_FEATURES_GLSL
#define SW_FEATURES_GLSL
#if defined(HAS_BASE_COLOR_MAP) || defined(HAS_NORMAL_MAP) || defined(HAS_EMISSIVE_MAP)
#define USES_UV 1
#endif
// The vertex stage reads TEXCOORD_0 for the UVs it passes on, or for the sway's weight.
#if defined(USES_UV) || defined(VERTEX_SWAY)
#define READS_UV 1
#endif
#ifdef HAS_NORMAL_MAP
// TIER 30/20: the tangent frame per pixel. TIER 11: the sun in tangent space (dot3 bump).
#define USES_TANGENT 1
#endif
#if TIER == 20 && !defined(POINT_LIGHTS) && !defined(RAMP_SHADING) && !defined(UNLIT_SHADING)
#error "POINT_LIGHTS must be defined at ps2.0: both stages change with the per-pixel light"
#endif
// ps1.1's one-pass lighting with the nearest point light per pixel (POINT_LIGHTS 1): its
// falloff coordinate and colour take two of ps1.1's six interpolants. With a normal map
// the sun's radiance becomes a constant (frame.sunRadiance); with texture coordinates
// the sun's highlight and the emissive factor join the ambient light, times the base
// colour (PS11_FOLDS_SPECULAR), and a normal-mapped draw has no highlight.
#if TIER == 11 && defined(POINT_LIGHTS)
#if POINT_LIGHTS >= 1
#define PS11_PIXEL_POINT_LIGHT 1
#if defined(USES_UV)
#define PS11_FOLDS_SPECULAR 1
#endif
#endif
#endif
// Location 0: the world position, except at ps2.0 without a per-pixel point light (its
// half vectors come from the vertex); at ps1.1 it carries the sun's light instead, except
// where that is the constant above.
#if TIER == 20
#if POINT_LIGHTS >= 1
#define PASSES_LOCATION_0 1
#endif
#elif !(defined(PS11_PIXEL_POINT_LIGHT) && defined(HAS_NORMAL_MAP))
#define PASSES_LOCATION_0 1
#endif
#endif
