// The colour grade's .cube table parser.
#include "fuzz_parser.hpp"
#include "passes/post/cube_lut.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    return sw::fuzz::parsedOrRefused<sw::render::CubeLutError>(
        data, size, [](std::string_view text) { (void)sw::render::parseCubeLut(text, "fuzz.cube"); });
}
