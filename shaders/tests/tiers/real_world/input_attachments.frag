#version 450
// A deferred resolve reading the G-buffer of the same render pass.
layout(input_attachment_index = 0, set = 0, binding = 0) uniform subpassInput albedo;
layout(input_attachment_index = 1, set = 0, binding = 1) uniform subpassInput normals;
layout(input_attachment_index = 2, set = 0, binding = 2) uniform subpassInput depth;
layout(location = 0) out vec4 color;
void main() {
    vec3 n = normalize(subpassLoad(normals).xyz * 2.0 - 1.0);
    float lambert = max(dot(n, normalize(vec3(0.3, 1.0, 0.2))), 0.0);
    color = vec4(subpassLoad(albedo).rgb * lambert * (1.0 - subpassLoad(depth).r), 1.0);
}
