#include "transparent_pass.hpp"

#include <algorithm>

namespace sw::render {

void declareTransparentPass(FrameState& frame) {
    if (frame.transparent.empty()) return;
    graph::PassBuilder pass = frame.graph.addPass("transparent", graph::PassKind::Graphics);
    frame.color = pass.color(frame.color);
    pass.depthReadOnly(frame.depth);
    const bool sampled = std::any_of(frame.transparent.begin(), frame.transparent.end(),
                                     [](const TransparentDraw& draw) { return draw.readsDepth; });
    if (sampled) pass.sample(frame.depth);
    for (const TransparentDraw& draw : frame.transparent) draw.declare(pass);
    frame.stats.transparentPassRun = true;
    pass.record([draws = frame.transparent, depth = frame.depth, sampled](graph::PassContext& context) {
        const SampledDepth none{};
        const SampledDepth readable{context.view(depth), context.layout(depth), context.extent(depth)};
        for (const TransparentDraw& draw : draws) draw.draw(context, draw.readsDepth && sampled ? readable : none);
    });
}

} // namespace sw::render
