#version 450
// Eight multiply-adds of interpolants: the whole ps1.1 arithmetic budget (8 slots).
// With -D EXTRA_MAD a ninth, one too many.
layout(location = 0) in vec4 a;
layout(location = 1) in vec4 b;
layout(location = 2) in vec4 c;
layout(location = 0) out vec4 colour;

void main() {
    vec4 r = a * b + c;
    r = r * b + c;
    r = r * a + c;
    r = r * b + a;
    r = r * c + b;
    r = r * a + b;
    r = r * c + a;
    r = r * b + c;
#ifdef EXTRA_MAD
    r = r * a + c;
#endif
    colour = r;
}
