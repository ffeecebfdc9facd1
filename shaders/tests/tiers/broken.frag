#version 450
// Does not compile on purpose: tierc must exit 2 and name this file and line.
layout(location = 0) out vec4 colour;
void main() {
    colour = undefinedValue;
}
