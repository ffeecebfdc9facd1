#version 460
// Per-pixel Blinn-Phong with a tangent-space normal map, one shadowed sun and a few
// unshadowed point or spot lights. Output is linear; the sRGB target encodes it.
#include "include/bindings.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv;
layout(location = 4) in vec4 inShadowCoord;

layout(location = 0) out vec4 outColor;

float sunShadow() {
    if (frame.shadowParams.z < 0.5) return 1.0;
    vec3 coord = inShadowCoord.xyz / inShadowCoord.w;
    vec2 uv = coord.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || coord.z > 1.0) return 1.0;
    // 2x2 hardware-compare taps: smooth enough at this tier, one fetch each.
    float texel = frame.shadowParams.y;
    float depth = coord.z - frame.shadowParams.x;
    float lit = 0.0;
    lit += texture(shadowMap, vec3(uv + vec2(-0.5, -0.5) * texel, depth));
    lit += texture(shadowMap, vec3(uv + vec2(0.5, -0.5) * texel, depth));
    lit += texture(shadowMap, vec3(uv + vec2(-0.5, 0.5) * texel, depth));
    lit += texture(shadowMap, vec3(uv + vec2(0.5, 0.5) * texel, depth));
    return lit * 0.25;
}

vec3 blinnPhong(vec3 n, vec3 v, vec3 l, vec3 radiance, vec3 albedo) {
    float diffuse = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), material.params.y) * material.params.x : 0.0;
    return radiance * (albedo * diffuse + vec3(specular));
}

void main() {
    vec4 base = material.baseColorFactor * texture(baseColorTexture, inUv);
    if (material.params.z > 0.0 && base.a < material.params.z) discard;

    vec3 n = normalize(inNormal);
    vec3 t = inTangent.xyz - n * dot(n, inTangent.xyz);
    if (dot(t, t) > 1e-8) {
        t = normalize(t);
        vec3 b = cross(n, t) * (inTangent.w < 0.0 ? -1.0 : 1.0);
        vec3 m = texture(normalTexture, inUv).xyz * 2.0 - 1.0;
        m.xy *= material.emissiveNormalScale.w;
        n = normalize(mat3(t, b, n) * m);
    }
    if (!gl_FrontFacing) n = -n;

    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
    vec3 color = frame.ambientColor.rgb * base.rgb;
    color += blinnPhong(n, v, frame.sunDirection.xyz, frame.sunColor.rgb * frame.sunDirection.w * sunShadow(), base.rgb);

    int count = int(frame.lightCount.x);
    for (int i = 0; i < count; ++i) {
        PointLight light = frame.pointLights[i];
        vec3 toLight = light.positionRange.xyz - inWorldPosition;
        float distance2 = max(dot(toLight, toLight), 1e-4);
        vec3 l = toLight * inversesqrt(distance2);
        float attenuation = 1.0 / distance2;
        if (light.positionRange.w > 0.0) {
            float ratio = sqrt(distance2) / light.positionRange.w;
            attenuation *= clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
        }
        if (light.directionCone.w > -1.5) {
            float cosAngle = dot(-l, light.directionCone.xyz);
            attenuation *= clamp((cosAngle - light.directionCone.w) * light.coneScale.x, 0.0, 1.0);
        }
        color += blinnPhong(n, v, l, light.colorIntensity.rgb * light.colorIntensity.w * attenuation, base.rgb);
    }

    color += material.emissiveNormalScale.rgb * texture(emissiveTexture, inUv).rgb;
    outColor = vec4(color, base.a);
}
