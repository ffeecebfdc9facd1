// image-compare ACTUAL.png GOLDEN.png OUTPUT_DIR: the renderer's golden comparison for
// images made outside a test binary (a window screenshot). Exit 0 when they match, 1
// when not (actual and diff images written to OUTPUT_DIR), 2 when a file is unreadable.
// SW_UPDATE_GOLDENS=1 rewrites the golden instead.
#include "image_compare.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: image-compare ACTUAL.png GOLDEN.png OUTPUT_DIR\n");
        return 2;
    }
    try {
        const sw::render::Rgba8Image actual = sw::render::readPng(argv[1]);
        const auto result = sw::render::compareWithGolden(actual, argv[2], argv[3]);
        std::printf("%s: %.4f%% of pixels differ (largest channel difference %d): %s\n", argv[1],
                    100.0 * result.failingFraction, result.maxChannelDifference, result.matches ? "match" : "MISMATCH");
        if (!result.matches) std::printf("%s\n", result.message.c_str());
        return result.matches ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
        return 2;
    }
}
