#version 460
// A round, soft-edged spot: the colour fades as 1 - r^2 from the quad's centre. Colours
// are premultiplied, so one blend state draws both kinds of effect: an additive effect
// carries alpha 0 (ONE, ONE_MINUS_SRC_ALPHA then adds it), an alpha effect its alpha.
// Below ps3.0 the pipeline blends ONE, ONE: everything adds, and order does not matter.
layout(location = 0) in vec4 inColour;
layout(location = 1) in vec2 inCorner;

layout(location = 0) out vec4 outColour;

void main() {
    float falloff = clamp(1.0 - dot(inCorner, inCorner), 0.0, 1.0);
    outColour = inColour * falloff;
}
