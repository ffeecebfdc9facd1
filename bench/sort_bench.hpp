#pragma once
// `swbench sort`: ps3.0's back-to-front sort of the alive particles (render::ParticleSort)
// against the alive count, in a pool of fixed capacity, so the figure shows what the
// indirect network skips when few are alive.
#include <cstdint>
#include <string>
#include <vector>

namespace sw::vk { class Context; }

namespace sw::bench {

struct SortSetting {
    uint32_t capacity = 1u << 16;
    uint32_t alive = 1000;
};

struct SortResult {
    double msPerSort = 0.0;     // median of the timed sorts
    uint32_t dispatches = 0;    // recorded per sort (the network for the capacity)
    uint32_t dispatchesRun = 0; // of those, with workgroups at this alive count
    bool ordered = false;       // the result read back is far to near
};

std::vector<SortSetting> sortSettings(bool quick);
SortResult runSortSetting(vk::Context& context, const SortSetting& setting);
std::string sortJson(const SortSetting& setting, const SortResult& result);
std::string sortTableHeader();
std::string sortTableRow(const SortSetting& setting, const SortResult& result);

} // namespace sw::bench
