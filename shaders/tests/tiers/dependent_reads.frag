#version 450
// Four levels of texture indirection, each read at the previous result: the most
// ps2.0 allows (tests/tiers: a fifth level is rejected).
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform sampler2D lookup;

void main() {
    vec4 level1 = texture(lookup, uv);
    vec4 level2 = texture(lookup, level1.xy);
    vec4 level3 = texture(lookup, level2.zw);
    vec4 level4 = texture(lookup, level3.xy);
    colour = level4;
}
