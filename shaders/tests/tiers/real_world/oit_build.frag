#version 450
// Order-independent transparency, build: each fragment links itself in with atomics.
layout(early_fragment_tests) in;
struct Layer { vec4 color; float depth; uint next; };
layout(set = 0, binding = 0, r32ui) uniform coherent uimage2D heads;
layout(set = 0, binding = 1, std430) buffer Layers { uint used; uint capacity; Layer layers[]; };
layout(location = 0) in vec4 fragmentColor;
void main() {
    uint slot = atomicAdd(used, 1u);
    if (slot >= capacity || slot >= uint(layers.length())) return;
    uint previous = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), slot);
    layers[slot] = Layer(fragmentColor, gl_FragCoord.z, previous);
}
