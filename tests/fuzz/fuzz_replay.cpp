// The replay format (header, run-length input lines, state hashes).
#include "fuzz_parser.hpp"
#include "sim/replay_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    return sw::fuzz::parsedOrRefused<sw::game::ReplayError>(
        data, size, [](std::string_view text) { (void)sw::game::parseReplay(text, "fuzz.replay"); });
}
