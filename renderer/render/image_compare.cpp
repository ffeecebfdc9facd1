#include "image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace sw::render {

CompareResult compareWithGolden(const Rgba8Image& actual, const std::filesystem::path& golden,
                                const std::filesystem::path& outputDir, const Tolerance& tolerance) {
    CompareResult result;
    if (const char* update = std::getenv("SW_UPDATE_GOLDENS"); update && std::strcmp(update, "1") == 0) {
        writePng(golden, actual);
        result.matches = true;
        result.failingFraction = 0.0;
        result.message = "updated " + golden.string();
        return result;
    }
    if (!std::filesystem::exists(golden)) {
        result.message = golden.string() + ": no golden image (run with SW_UPDATE_GOLDENS=1 to create it)";
        return result;
    }
    const Rgba8Image expected = readPng(golden);
    const std::string stem = golden.stem().string();
    std::filesystem::create_directories(outputDir);
    if (expected.width != actual.width || expected.height != actual.height) {
        writePng(outputDir / (stem + ".actual.png"), actual);
        result.message = golden.string() + ": size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                         ", golden is " + std::to_string(expected.width) + "x" + std::to_string(expected.height);
        return result;
    }
    Rgba8Image diff{actual.width, actual.height, std::vector<uint8_t>(actual.pixels.size(), 255)};
    size_t failing = 0;
    int worst = 0;
    const size_t pixels = size_t{actual.width} * actual.height;
    for (size_t p = 0; p < pixels; ++p) {
        int pixelWorst = 0;
        for (int c = 0; c < 3; ++c)
            pixelWorst = std::max(pixelWorst, std::abs(int(actual.pixels[p * 4 + c]) - int(expected.pixels[p * 4 + c])));
        worst = std::max(worst, pixelWorst);
        const bool fails = pixelWorst > tolerance.channelTolerance;
        failing += fails;
        // Failing pixels red, others a dim copy of the golden: shows where and what.
        for (int c = 0; c < 3; ++c) diff.pixels[p * 4 + c] = fails ? (c == 0 ? 255 : 0) : expected.pixels[p * 4 + c] / 4;
    }
    result.failingFraction = static_cast<double>(failing) / static_cast<double>(pixels);
    result.maxChannelDifference = worst;
    result.matches = result.failingFraction <= tolerance.maxFailingFraction;
    char summary[256];
    std::snprintf(summary, sizeof summary, "%.4f%% of pixels differ by more than %d (allowed %.4f%%), largest difference %d",
                  result.failingFraction * 100.0, tolerance.channelTolerance, tolerance.maxFailingFraction * 100.0, worst);
    result.message = golden.string() + ": " + summary;
    if (!result.matches) {
        writePng(outputDir / (stem + ".actual.png"), actual);
        writePng(outputDir / (stem + ".diff.png"), diff);
        result.message += "; wrote " + (outputDir / (stem + ".actual.png")).string() + " and .diff.png";
    }
    return result;
}

} // namespace sw::render
