#pragma once
// LDR-FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images",
// HPG 2020) in C++, at FLIP's default 67 pixels per degree: colour differences after the
// eye's spatial filtering, raised where edges or points differ. The auto tier takes each
// candidate's error with it, without a Python process; it agrees with NVIDIA's
// flip-evaluator to within 5e-4 (tests/render/perceptual_error_test.cpp, and every image
// of docs/quality.md). The blue-yellow filter's two Gaussians are merged into one.
#include "image_file.hpp"

#include <memory>

namespace sw::render {

struct PerceptualError {
    double mean = 0.0; // over every pixel, 0 (identical) to 1
    double p95 = 0.0;  // the 95th percentile of the per-pixel error
};

// The reference's filtered colours and features, computed once for many comparisons.
class PerceptualReference {
public:
    explicit PerceptualReference(const Rgba8Image& reference);
    ~PerceptualReference();
    PerceptualReference(PerceptualReference&&) noexcept;
    PerceptualReference& operator=(PerceptualReference&&) noexcept;
    // `test` must be the reference's size (std::invalid_argument otherwise); alpha is ignored.
    PerceptualError compare(const Rgba8Image& test) const;

    struct Planes; // an image's filtered colour and its edge and point strengths

private:
    std::unique_ptr<Planes> reference_;
};

PerceptualError perceptualError(const Rgba8Image& reference, const Rgba8Image& test);

} // namespace sw::render
