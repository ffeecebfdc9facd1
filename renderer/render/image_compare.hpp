#pragma once
// Golden-image comparison: a pixel fails when any channel differs by more than
// `channelTolerance`; the images match when at most `maxFailingFraction` of pixels fail.
#include "image_file.hpp"

#include <filesystem>
#include <string>

namespace sw::render {

struct Tolerance {
    int channelTolerance = 8;          // of 255: absorbs rasteriser and filtering differences
    double maxFailingFraction = 0.005; // 0.5% of pixels: a few edge pixels, never a changed feature
};

struct CompareResult {
    bool matches = false;
    double failingFraction = 1.0;
    int maxChannelDifference = 255;
    std::string message;
};

// Compares `actual` with the golden PNG. On a mismatch writes NAME.actual.png and
// NAME.diff.png into `outputDir` and says where. With SW_UPDATE_GOLDENS=1 it rewrites the golden instead.
CompareResult compareWithGolden(const Rgba8Image& actual, const std::filesystem::path& golden,
                                const std::filesystem::path& outputDir, const Tolerance& tolerance = {});

} // namespace sw::render
