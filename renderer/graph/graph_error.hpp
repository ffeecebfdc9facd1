#pragma once
// A frame the graph refuses to run: a read of what nothing writes, two writers of one
// version, a cycle, a resource used in two ways one pass cannot have. The message names
// the passes and the resource.
#include <stdexcept>
#include <string>

namespace sw::graph {

class GraphError : public std::runtime_error {
public:
    explicit GraphError(const std::string& message) : std::runtime_error("frame graph: " + message) {}
};

} // namespace sw::graph
