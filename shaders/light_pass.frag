#version 460
// One point light at ps1.1, added over the lit surface (see light_pass.vert).
#include "include/bindings.glsl"
#include "include/features.glsl"


layout(location = 0) in vec3 inToLight;
layout(location = 1) in vec3 inFalloffCoord;
layout(location = 2) in vec3 inColor;
#ifdef USES_UV
layout(location = 3) in vec2 inUv;
#endif

layout(location = 0) out vec4 outColor;

void main() {
    vec3 l = texture(normalizationCube, inToLight).xyz * 2.0 - 1.0;
#ifdef HAS_NORMAL_MAP
    vec3 n = texture(normalTexture, inUv).xyz * 2.0 - 1.0;
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
#else
    float diffuse = clamp(l.z, 0.0, 1.0);
#endif
    float falloff = texture(lightFalloff, inFalloffCoord).r;
#ifdef HAS_BASE_COLOR_MAP
    vec3 albedo = texture(baseColorTexture, inUv).rgb;
    outColor = vec4(inColor * albedo * (diffuse * falloff), 0.0);
#else
    outColor = vec4(inColor * (diffuse * falloff), 0.0);
#endif
}
