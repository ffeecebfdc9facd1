// The tier analyzer on any words, as each stage at each tier: a report or InvalidSpirv.
#include "sw/tiers/analyzer.hpp"

#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    std::vector<uint32_t> words(size / 4);
    if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
    for (const sw::tiers::Stage stage : {sw::tiers::Stage::Vertex, sw::tiers::Stage::Fragment, sw::tiers::Stage::Compute})
        for (const sw::tiers::Tier tier : sw::tiers::kAllTiers) {
            try {
                (void)sw::tiers::analyze(words, stage, tier);
            } catch (const sw::tiers::InvalidSpirv&) {
            }
        }
    return 0;
}
