// The glow passes' push constants (renderer/render/glow_pass.cpp, GlowPush).
layout(push_constant, std430) uniform GlowBlock {
    vec4 step;   // xy: uv distance between blur taps
    vec4 params; // x threshold (linear luminance), y strength
} glow;
