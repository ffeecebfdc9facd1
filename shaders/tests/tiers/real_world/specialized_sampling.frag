#version 450
// Specialization constants steering a blur, with explicit LOD, offsets, a gather, an
// integer fetch and a size query.
layout(constant_id = 0) const int TAPS = 5;
layout(constant_id = 1) const bool USE_GATHER = true;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1) uniform texture2D raw;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < TAPS; ++i) sum += textureLod(source, uv + vec2(float(i - TAPS / 2) / 512.0, 0.0), 0.0);
    sum += textureOffset(source, uv, ivec2(1, -1));
    if (USE_GATHER) sum += textureGather(source, uv, 1);
    ivec2 size = textureSize(source, 0);
    sum += texelFetch(source, ivec2(uv * vec2(size)), 0);
    color = sum / float(TAPS + 6);
}
