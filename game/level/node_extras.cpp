#include "level/node_extras.hpp"

#include <cmath>
#include <limits>

namespace sw::game::level_detail {
namespace {

std::string inQuotes(std::string_view key) { return "'" + std::string(key) + "'"; }

} // namespace

NodeExtras::NodeExtras(const std::string& file, const scene::Node& node, int nodeIndex)
    : file_(file), node_(node), nodeIndex_(nodeIndex) {
    if (node.extrasJson.empty()) return;
    // sw_scene wrote this text itself from parsed JSON, so it parses; a failure here would
    // be a loader bug, still reported against the node rather than crashing.
    json_ = nlohmann::json::parse(node.extrasJson, nullptr, false);
    if (json_.is_discarded()) fail("extras are not valid JSON");
    if (!json_.is_object()) fail("extras must be a JSON object, got " + std::string(json_.type_name()));
}

void NodeExtras::fail(const std::string& problem) const {
    const std::string name = node_.name.empty() ? "(unnamed)" : "'" + node_.name + "'";
    throw LevelFileError(file_ + ": node " + name + " (nodes[" + std::to_string(nodeIndex_) + "]): " + problem);
}

const nlohmann::json& NodeExtras::field(std::string_view key) const {
    if (!has(key)) fail("missing " + inQuotes(key));
    return json_.at(std::string(key));
}

std::string NodeExtras::requireString(std::string_view key) const {
    const nlohmann::json& value = field(key);
    if (!value.is_string()) fail(inQuotes(key) + " must be a string, got " + std::string(value.type_name()));
    return value.get<std::string>();
}

float NodeExtras::requireNumber(std::string_view key) const {
    const nlohmann::json& value = field(key);
    if (!value.is_number()) fail(inQuotes(key) + " must be a number, got " + std::string(value.type_name()));
    const double number = value.get<double>();
    if (!std::isfinite(number) || std::fabs(number) > 1.0e6) fail(inQuotes(key) + " must be a finite number within 1e6");
    return static_cast<float>(number);
}

float NodeExtras::optionalNumber(std::string_view key, float fallback) const {
    return has(key) ? requireNumber(key) : fallback;
}

int NodeExtras::requireInteger(std::string_view key, int min, int max) const {
    const nlohmann::json& value = field(key);
    // Blender writes whole-number custom properties as integers, but 6.0 is meant as 6 too.
    const bool whole = value.is_number_integer() ||
                       (value.is_number_float() && std::floor(value.get<double>()) == value.get<double>());
    if (!whole) fail(inQuotes(key) + " must be a whole number, got " + value.dump());
    const double number = value.get<double>();
    if (number < min || number > max)
        fail(inQuotes(key) + " must be " + std::to_string(min) + " to " + std::to_string(max) + ", got " + value.dump());
    return static_cast<int>(number);
}

glm::vec2 NodeExtras::requireRange(std::string_view key) const {
    const nlohmann::json& value = field(key);
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
        fail(inQuotes(key) + " must be an array of two numbers [from, to], got " + value.dump());
    const glm::vec2 range{value[0].get<float>(), value[1].get<float>()};
    if (!std::isfinite(range.x) || !std::isfinite(range.y) || range.x > range.y)
        fail(inQuotes(key) + " must be [from, to] with from <= to, got " + value.dump());
    return range;
}

void NodeExtras::allowOnly(std::initializer_list<std::string_view> keys) const {
    if (!json_.is_object()) return;
    for (const auto& [key, value] : json_.items()) {
        bool known = false;
        for (std::string_view allowed : keys) known = known || key == allowed;
        if (known) continue;
        std::string list;
        for (std::string_view allowed : keys) list += (list.empty() ? "" : ", ") + std::string(allowed);
        fail("unknown key " + inQuotes(key) + " (this kind of node takes " + list + ")");
    }
}

glm::vec3 NodeExtras::origin() const { return glm::vec3(node_.world[3]); }

Aabb NodeExtras::box() const {
    const scene::Bounds bounds = scene::transformBounds({glm::vec3(-1.0f), glm::vec3(1.0f)}, node_.world);
    const Aabb box{{bounds.min.x, bounds.min.y}, {bounds.max.x, bounds.max.y}};
    const glm::vec2 size = box.max - box.min;
    if (!(size.x > 1.0e-4f && size.y > 1.0e-4f) || !std::isfinite(size.x) || !std::isfinite(size.y))
        fail("its box is empty or not finite (the box is the node's scaled unit cube; is a scale 0?)");
    return box;
}

} // namespace sw::game::level_detail
