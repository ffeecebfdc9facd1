// Animated vertices (VERTEX_SWAY, materials with extras.sway = an amplitude in metres):
// cloth and grass swinging in a wind from a time uniform (frame.time.x, seconds).
// The weight is TEXCOORD_0's v: 0 stays put (a banner's top edge, a blade's root), 1
// swings fully. Every pass that draws the surface sways it the same way (lit, shadow,
// ps1.1's highlight and light passes), from the unswayed world position, so their depths
// agree. Per vertex tier:
//   vs3.0: a swing and a faster gust (two sines);
//   vs2.0: one sine (the sincos macro, 8 slots);
//   vs1.1: no sincos: a parabola per half period, within 0.06 of the sine.
#ifndef SW_SWAY_GLSL
#define SW_SWAY_GLSL
#ifdef VERTEX_SWAY
// Wind along +x, a little toward the camera; the phase travels along the wind, so a row
// of banners ripples rather than swinging as one.
const vec3 SWAY_DIRECTION = vec3(0.94, 0.0, 0.34);
const float SWAY_SPEED = 1.7;      // radians per second
const float SWAY_WAVENUMBER = 0.8; // radians per metre

float swayWave(float phase) {
#if TIER >= 30
    return sin(phase) * 0.8 + sin(phase * 2.3 + 1.7) * 0.2;
#elif TIER >= 20
    return sin(phase);
#else
    float x = fract(phase * 0.15915494) * 2.0 - 1.0; // phase / 2 pi, folded onto [-1, 1)
    return -4.0 * x * (1.0 - abs(x));                // sin(phase) = -sin(pi x)
#endif
}

// draw.lightIndex.y is the draw's sway amplitude (DrawConstants).
vec4 swayed(vec4 world, float weight) {
    float phase = frame.time.x * SWAY_SPEED + (world.x + world.z) * SWAY_WAVENUMBER;
    return vec4(world.xyz + SWAY_DIRECTION * (draw.lightIndex.y * clamp(weight, 0.0, 1.0) * swayWave(phase)), world.w);
}
#endif
#endif
