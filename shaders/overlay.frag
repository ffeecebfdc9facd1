#version 460
// The atlas holds premultiplied white coverage, so one multiply tints glyphs and fills
// rectangles alike: a single texture read and a single arithmetic slot at every tier.
#include "include/overlay_contract.h"
layout(set = 0, binding = SW_OVERLAY_BINDING_FONT) uniform sampler2D fontAtlas;

layout(location = 0) in vec4 inColour;
layout(location = 1) in vec2 inUv;

layout(location = 0) out vec4 outColour;

void main() {
    outColour = inColour * texture(fontAtlas, inUv);
}
