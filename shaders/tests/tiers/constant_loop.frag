#version 450
// A loop with a constant trip count: the compiler unrolls it (as fxc did for ps2.0),
// so what is left is 4 straight-line mads, no flow control.
layout(location = 0) in vec4 a;
layout(location = 1) in vec4 b;
layout(location = 0) out vec4 colour;

void main() {
    vec4 sum = a;
    for (int i = 0; i < 4; ++i)
        sum = sum * a + b;
    colour = sum;
}
