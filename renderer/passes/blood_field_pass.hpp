#pragma once
// The blood field in a frame. When it runs, the compute pass "blood field" (its substeps,
// its drying, deposits it takes from a particle step) ends by copying the field's display
// into the display image, which the blood film then samples; its host readbacks make it a
// pass the graph never culls. Asleep, the film shows the display as it is.
#include "frame_state.hpp"

#include "blood_gpu.hpp"

namespace sw::render {

// Adds the pass (the caller records its work) and sets frame.bloodFilm to the display it leaves.
graph::PassBuilder declareBloodFieldPass(FrameState& frame, sims::GpuBlood& field);
// No pass this frame: frame.bloodFilm shows the display as earlier frames left it.
void showBloodField(FrameState& frame, sims::GpuBlood& field);

} // namespace sw::render
