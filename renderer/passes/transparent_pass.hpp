#pragma once
// The blended draws that follow the opaque scene and the blood film (particles), in a
// pass of their own over the lit colour. The scene's depth is attached read-only: tested,
// never written; where a draw samples it too (soft particles at ps2.0 and ps3.0) the same image is
// the depth test's attachment and the draw's texture at once. A frame without blended
// draws has no such pass.
#include "frame_state.hpp"

namespace sw::render {

void declareTransparentPass(FrameState& frame);

} // namespace sw::render
