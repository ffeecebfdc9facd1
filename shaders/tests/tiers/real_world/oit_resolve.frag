#version 450
// Order-independent transparency, resolve: a linked list per pixel, sorted in a local array.
#define MAX_LAYERS 128
struct Layer { vec4 color; float depth; uint next; };
layout(set = 0, binding = 0, r32ui) uniform uimage2D heads;
layout(set = 0, binding = 1, std430) readonly buffer Layers { Layer layers[]; };
layout(location = 0) out vec4 color;
void main() {
    Layer sorted[MAX_LAYERS];
    int count = 0;
    for (uint at = imageLoad(heads, ivec2(gl_FragCoord.xy)).r; at != 0xFFFFFFFFu && count < MAX_LAYERS; ++count) {
        sorted[count] = layers[at];
        at = sorted[count].next;
    }
    for (int i = 1; i < count; ++i) {
        Layer moving = sorted[i];
        int j = i;
        for (; j > 0 && moving.depth > sorted[j - 1].depth; --j) sorted[j] = sorted[j - 1];
        sorted[j] = moving;
    }
    vec4 result = vec4(0.0, 0.0, 0.0, 1.0);
    for (int i = 0; i < count; ++i) result.rgb = mix(result.rgb, sorted[i].color.rgb, sorted[i].color.a);
    color = result;
}
