#version 450
// Flow control of every shape: a switch, a do-while with break and continue, a discard,
// derivatives, and integer bit operations.
layout(set = 0, binding = 0) uniform Params { int mode; uint bits; float threshold; } params;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
    vec3 c;
    switch (params.mode) {
    case 0: c = vec3(uv, 0.0); break;
    case 1: c = vec3(fwidth(uv) * 100.0, 1.0); break;
    case 2:
    case 3: c = vec3(dFdx(uv.x), dFdy(uv.y), 0.5); break;
    default: c = vec3(1.0);
    }
    int i = 0;
    do {
        ++i;
        if (((params.bits >> uint(i)) & 1u) == 0u) continue;
        c *= 0.9;
        if (c.r < params.threshold) break;
    } while (i < 16);
    if (bitCount(params.bits) == 0) discard;
    color = vec4(c, 1.0);
}
