#version 450
// A tone-map in place on a storage image, reading a histogram's length at run time.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform image2D frame;
layout(set = 0, binding = 1, std430) readonly buffer Curve { float curve[]; };
void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(frame)))) return;
    vec4 c = imageLoad(frame, pixel);
    int last = curve.length() - 1;
    int index = clamp(int(dot(c.rgb, vec3(0.2126, 0.7152, 0.0722)) * float(last)), 0, last);
    imageStore(frame, pixel, vec4(c.rgb * curve[index], c.a));
}
