#version 450
// A loop whose trip count is a uniform: real flow control, so ps3.0 only.
layout(location = 0) in vec4 a;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform Params {
    int count;
    vec4 bias;
};

void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < count; ++i)
        sum = sum * a + bias;
    colour = sum;
}
