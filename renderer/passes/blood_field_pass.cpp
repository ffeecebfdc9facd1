#include "blood_field_pass.hpp"

namespace sw::render {
namespace {

graph::ImageRef importDisplay(FrameState& frame, sims::GpuBlood& field) {
    vk::GpuImage& display = field.displayImage();
    return frame.graph.importImage("blood display",
                                   {display.get(), display.view(), display.desc().format, display.extent(), &display.history()});
}

} // namespace

graph::PassBuilder declareBloodFieldPass(FrameState& frame, sims::GpuBlood& field) {
    const graph::ImageRef display = importDisplay(frame, field);
    graph::PassBuilder pass = frame.graph.addPass("blood field", graph::PassKind::Compute);
    pass.hasSideEffects(); // activity read back by the host, the field's own buffers
    const graph::ImageRef updated = pass.write(display, graph::Use::TransferDestination, graph::Load::Discard);
    frame.bloodFilm = BloodFilmInput{updated, field.displayImage().extent(), nullptr};
    return pass;
}

void showBloodField(FrameState& frame, sims::GpuBlood& field) {
    frame.bloodFilm = BloodFilmInput{importDisplay(frame, field), field.displayImage().extent(), nullptr};
}

} // namespace sw::render
