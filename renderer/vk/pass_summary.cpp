#include "pass_summary.hpp"

#include <algorithm>

namespace sw::vk {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

FrameSummary summarizeFrames(const std::vector<std::vector<PassTime>>& frames, size_t skipFirst) {
    if (frames.size() <= skipFirst) skipFirst = 0;
    struct Samples {
        std::string name;
        std::vector<double> milliseconds, fragments;
    };
    std::vector<Samples> passes;
    std::vector<double> totals;
    for (size_t f = 0; f < frames.size(); ++f) {
        double total = 0.0;
        for (const PassTime& pass : frames[f]) {
            total += pass.milliseconds;
            auto it = std::find_if(passes.begin(), passes.end(), [&](const Samples& s) { return s.name == pass.name; });
            if (it == passes.end()) it = passes.insert(passes.end(), {pass.name, {}, {}});
            it->milliseconds.push_back(pass.milliseconds);
            if (pass.fragments >= 0) it->fragments.push_back(static_cast<double>(pass.fragments));
        }
        if (f >= skipFirst) totals.push_back(total);
    }
    FrameSummary summary;
    summary.milliseconds = median(totals);
    for (Samples& pass : passes) {
        const size_t ran = pass.milliseconds.size();
        const int64_t fragments = pass.fragments.empty() ? -1 : static_cast<int64_t>(median(std::move(pass.fragments)));
        summary.passes.push_back({pass.name, median(std::move(pass.milliseconds)), fragments, ran});
    }
    return summary;
}

} // namespace sw::vk
