#version 460
// Writes the display (what the renderer samples) for the tiles of the frame list: the
// tiles whose amounts changed since it was last written. Once a frame, not per substep.
#include "blood_common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

void main() {
    const uvec2 texel = frameListedTexel();
    if (!insideGrid(texel)) return;
    const uint index = texelIndex(texel);
    writeDisplay(index, loadAmount(index), loadStain(index));
}
