#pragma once
// Typed, checked access to one node's extras: every failure names the file and the node,
// and keys that the entity does not know are errors (a misspelt key would otherwise
// silently keep a default).
#include "level/level_file.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <string_view>

namespace sw::game::level_detail {

class NodeExtras {
public:
    NodeExtras(const std::string& file, const scene::Node& node, int nodeIndex);

    bool empty() const { return json_.is_null(); }
    bool has(std::string_view key) const { return json_.is_object() && json_.contains(key); }

    std::string requireString(std::string_view key) const;
    float requireNumber(std::string_view key) const;
    float optionalNumber(std::string_view key, float fallback) const;
    int requireInteger(std::string_view key, int min, int max) const;
    // A two-number array [a, b] with a <= b.
    glm::vec2 requireRange(std::string_view key) const;
    void allowOnly(std::initializer_list<std::string_view> keys) const;

    // Where the node sits: its world-space origin, and the x-y bounds of its unit cube [-1, 1]^3.
    glm::vec3 origin() const;
    Aabb box() const;

    [[noreturn]] void fail(const std::string& problem) const;
    const std::string& nodeName() const { return node_.name; }

private:
    const nlohmann::json& field(std::string_view key) const;

    const std::string& file_;
    const scene::Node& node_;
    int nodeIndex_;
    nlohmann::json json_;
};

} // namespace sw::game::level_detail
