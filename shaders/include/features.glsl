// Derived switches for the feature defines in renderer/render/variant_key.hpp, so the
// vertex and fragment interfaces agree on what they pass.
#ifndef SW_FEATURES_GLSL
#define SW_FEATURES_GLSL
#if defined(HAS_BASE_COLOR_MAP) || defined(HAS_NORMAL_MAP) || defined(HAS_EMISSIVE_MAP)
#define USES_UV 1
#endif
#ifdef HAS_NORMAL_MAP
// TIER 30/20: the tangent frame per pixel. TIER 11: the sun in tangent space (dot3 bump).
#define USES_TANGENT 1
#endif
#endif
