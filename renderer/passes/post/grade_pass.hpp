#pragma once
// The colour-grade post effect: the finished frame through a .cube lookup table
// (`--grade FILE`, cube_lut.hpp), the last term of the post chain's composite pass
// (composite_pass.hpp), as the tier allows:
//   ps2.0, ps3.0: the table as a 3D texture, one dependent read per pixel. It is
//                 resampled from the file's display-encoded grid to a square-root grid
//                 of linear light, so the pass reads linear colour and writes linear
//                 colour (the sRGB target encodes it) without an encode or decode of its own;
//   ps1.1:        no dependent reads: each channel through a quadratic Bezier fitted to the
//                 table's grey axis (three lerps). A table that mixes channels (a
//                 saturation change) keeps only its tone and tint there.
#include "cube_lut.hpp"
#include "post_effect.hpp"

#include <array>

namespace sw::render {

// The one table of the grade's resampling.
struct GradeSettings {
    uint32_t textureSize = 32;   // texels per axis of the resampled 3D table
    uint32_t curveSamples = 256; // points of the grey axis ps1.1's curves are fitted to
};
inline constexpr GradeSettings kGradeSettings{};

// ps1.1's curves: per channel, the quadratic Bezier's three control points.
struct GradeCurves {
    std::array<Rgb, 3> points;
};
GradeCurves fitGradeCurves(const CubeLut& lut);
// Linear light in, linear light out: what the 3D texture holds at grid point `u` (the
// square root of linear light).
Rgb gradedLinear(const CubeLut& lut, const Rgb& linear);

class GradePass : public PostEffect {
public:
    explicit GradePass(const PostEffectSetup& setup);
    void declare(FrameState& frame, CompositeTerms& terms) override;

private:
    CompositeTerms::Grade term_;
    vk::GpuImage table_; // ps2.0, ps3.0
};

} // namespace sw::render
