#version 460
// swbench raster: one triangle over the whole target at depth 0.5, with a texture
// coordinate that magnifies a 64-texel texture about eightfold (as the level's walls do)
// and a world position across a 16 m wall for the light probe.
layout(location = 0) in vec2 inPosition; // clip space

// Only what the probe (PROBE, as in raster_probe.frag) reads; the frame probes' coordinate
// maps texel to pixel.
#if PROBE >= 2 && PROBE != 5
layout(location = 0) out vec2 outUv;
#elif PROBE == 5
layout(location = 1) out vec3 outWorldPosition;
layout(location = 2) out vec3 outNormal;
#endif

void main() {
#if PROBE >= 2 && PROBE <= 4
    outUv = (inPosition * 0.5 + 0.5) * vec2(2.5, 1.4);
#elif PROBE >= 6
    outUv = inPosition * 0.5 + 0.5;
#elif PROBE == 5
    outWorldPosition = vec3(inPosition * vec2(8.0, 4.5), 0.0);
    outNormal = vec3(0.0, 0.0, 1.0);
#endif
    gl_Position = vec4(inPosition, 0.5, 1.0);
}
