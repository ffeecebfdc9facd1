#version 460
// swbench raster's fragment probes, one per PROBE value: what one full-screen pass costs
// on the device when it shades nothing (1), reads textures (2, 3), compares a shadow map
// (4), evaluates one ps3.0 point light's Blinn-Phong without a texture (5), or reads a
// target-sized texture as a post pass reads the frame: one tap at a texel's centre (6),
// four between texels (7), four at the neighbours (8); the sampler picks the filter.
layout(set = 0, binding = 0) uniform sampler2D colourTexture;      // 64x64 sRGB, mipmapped, repeat
layout(set = 0, binding = 1) uniform sampler2DShadow shadowTexture; // depth with a compare

#if PROBE >= 2 && PROBE != 5
layout(location = 0) in vec2 inUv;
#elif PROBE == 5
layout(location = 1) in vec3 inWorldPosition;
layout(location = 2) in vec3 inNormal;
#endif

layout(location = 0) out vec4 outColour;

void main() {
#if PROBE == 1
    outColour = vec4(0.25, 0.5, 0.75, 1.0);
#elif PROBE == 2
    outColour = texture(colourTexture, inUv);
#elif PROBE == 3
    outColour = (texture(colourTexture, inUv) + texture(colourTexture, inUv * 1.3 + 0.1) +
                 texture(colourTexture, inUv * 0.7 + 0.2) + texture(colourTexture, inUv.yx + 0.3)) * 0.25;
#elif PROBE == 4
    outColour = vec4(texture(shadowTexture, vec3(inUv * 0.4, 0.5)));
#elif PROBE == 5
    const vec3 lightPosition = vec3(1.0, 2.0, 3.0);
    const vec3 eye = vec3(0.0, 0.0, 10.0);
    vec3 n = normalize(inNormal);
    vec3 v = normalize(eye - inWorldPosition);
    vec3 toLight = lightPosition - inWorldPosition;
    float distance2 = max(dot(toLight, toLight), 1e-4);
    vec3 l = toLight * inversesqrt(distance2);
    float ratio2 = distance2 * (1.0 / 196.0);
    float attenuation = clamp(1.0 - ratio2 * ratio2, 0.0, 1.0) / distance2;
    float diffuse = max(dot(n, l), 0.0);
    float specular = pow(max(dot(n, normalize(l + v)), 0.0), 32.0) * step(0.0, dot(n, l));
    outColour = vec4(vec3(0.8, 0.9, 1.0) * (40.0 * attenuation) * (0.5 * diffuse + specular), 1.0);
#elif PROBE == 6
    outColour = texture(colourTexture, inUv);
#elif PROBE == 7
    vec2 half_ = 0.5 * vec2(dFdx(inUv.x), dFdy(inUv.y)); // one texel: the coordinate maps texel to pixel
    outColour = (texture(colourTexture, inUv + vec2(-half_.x, -half_.y)) + texture(colourTexture, inUv + vec2(half_.x, -half_.y)) +
                 texture(colourTexture, inUv + vec2(-half_.x, half_.y)) + texture(colourTexture, inUv + half_)) * 0.25;
#elif PROBE == 8
    vec2 texel = vec2(dFdx(inUv.x), dFdy(inUv.y));
    outColour = (texture(colourTexture, inUv + vec2(texel.x, 0.0)) + texture(colourTexture, inUv - vec2(texel.x, 0.0)) +
                 texture(colourTexture, inUv + vec2(0.0, texel.y)) + texture(colourTexture, inUv - vec2(0.0, texel.y))) * 0.25;
#else
#error "PROBE must be 1 to 8"
#endif
}
