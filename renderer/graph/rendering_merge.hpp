#pragma once
// Consecutive graphics passes that draw into the same attachments share one rendering:
// the blood film and the blended draws over the lit pass's colour and depth. Between
// them no end and begin, and no barrier for what rasterization order already orders
// (each pixel's blending and depth tests, in submission order, after an attachment
// write by an earlier pass of the group). Barriers on resources that no pass of the
// group has touched move before the first pass's rendering; anything else ends the
// group. On a tiler the attachments then stay on chip; on lavapipe, where every barrier
// waits for the rasteriser threads to finish, the frame waits less. The price: a moved
// barrier holds back the first pass too (the lit pass waits for the blood field that
// only the film samples), so a GPU overlaps a little less compute with it.
#include "graph_plan.hpp"

#include <set>

namespace sw::graph {

class RenderingMerger {
public:
    RenderingMerger(const GraphDecl& decl, const std::vector<bool>& needed, FramePlan& plan);
    // The pass planned last (plan.passes.back()): it joins the open rendering or starts
    // one. `before` is every resource's state as that pass found it: a barrier dropped
    // for a read makes nothing visible, so the state keeps the visibility it had.
    void add(std::vector<ResourceHistory>& states, const std::vector<ResourceHistory>& before);
    // After the last pass: the open rendering's store ops.
    void finish();

private:
    struct Group {
        size_t first = 0;           // index into plan.passes
        size_t size = 0;
        std::vector<bool> members;  // per declared pass
        std::set<uint32_t> touched; // every resource a member uses
        std::set<uint32_t> written; // the attachments a member wrote
    };
    bool canJoin(const PlannedPass& next, std::vector<PlannedBarrier>& moved) const;
    void join(uint32_t pass);
    void close();
    const GraphDecl& decl_;
    const std::vector<bool>& needed_;
    FramePlan& plan_;
    Group group_;
    bool open_ = false;
};

} // namespace sw::graph
