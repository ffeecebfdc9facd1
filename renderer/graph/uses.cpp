#include "uses.hpp"

#include <array>
#include <string>

namespace sw::graph {
namespace {

constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkImageUsageFlags kNoImageUsage = 0;
constexpr VkBufferUsageFlags kNoBufferUsage = 0;

// Indexed by Use. Stages of 0 come from the pass's shader stages (stagesOf).
constexpr std::array<UseInfo, 15> kUses{{
    {"sampled", 0, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
     VK_IMAGE_USAGE_SAMPLED_BIT, kNoBufferUsage, false, false},
    {"storage read", 0, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT,
     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, false},
    {"storage write", 0, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT,
     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, false},
    {"storage read-write", 0, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, false},
    {"uniform", 0, VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, kNoImageUsage,
     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, false, false},
    {"colour attachment", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, kNoBufferUsage, true, true},
    {"depth attachment", kDepthTests,
     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, kNoBufferUsage, true, true},
    {"read-only depth", kDepthTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
     VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, kNoBufferUsage, false, true},
    {"transfer source", VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, false, false},
    {"transfer destination", VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, false},
    {"indirect arguments", VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, kNoImageUsage, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, false, false},
    {"vertex input", VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, kNoImageUsage, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false, false},
    {"index input", VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
     kNoImageUsage, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, false, false},
    {"host read", VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, kNoImageUsage,
     kNoBufferUsage, false, false},
    {"present", VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, kNoImageUsage,
     kNoBufferUsage, false, false},
}};

} // namespace

const UseInfo& useInfo(Use use) { return kUses[static_cast<size_t>(use)]; }

VkPipelineStageFlags2 stagesOf(Use use, VkShaderStageFlags shaderStages) {
    const UseInfo& info = useInfo(use);
    if (info.stages != 0 || use == Use::Present) return info.stages;
    VkPipelineStageFlags2 stages = 0;
    if (shaderStages & VK_SHADER_STAGE_VERTEX_BIT) stages |= VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
    if (shaderStages & VK_SHADER_STAGE_FRAGMENT_BIT) stages |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    if (shaderStages & VK_SHADER_STAGE_COMPUTE_BIT) stages |= VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    return stages;
}

std::string_view layoutName(VkImageLayout layout) {
    switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED: return "undefined";
    case VK_IMAGE_LAYOUT_GENERAL: return "general";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL: return "colour attachment";
    case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL: return "depth attachment";
    case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL: return "depth read-only";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL: return "shader read-only";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL: return "transfer source";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL: return "transfer destination";
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR: return "present";
    default: return "other";
    }
}

namespace {

template <typename Flags, size_t N>
std::string flagNames(Flags flags, const std::array<std::pair<Flags, const char*>, N>& names) {
    if (flags == 0) return "none";
    std::string text;
    for (const auto& [bit, name] : names) {
        if ((flags & bit) != bit) continue;
        if (!text.empty()) text += " | ";
        text += name;
        flags &= ~bit;
    }
    if (flags != 0) text += text.empty() ? "other" : " | other";
    return text;
}

} // namespace

std::string stageNames(VkPipelineStageFlags2 stages) {
    static const std::array<std::pair<VkPipelineStageFlags2, const char*>, 13> names{{
        {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, "transfer"},
        {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, "indirect"},
        {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, "index input"},
        {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, "vertex input"},
        {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, "vertex shader"},
        {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, "depth tests"},
        {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, "early depth test"},
        {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, "late depth test"},
        {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, "fragment shader"},
        {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, "colour output"},
        {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, "compute shader"},
        {VK_PIPELINE_STAGE_2_HOST_BIT, "host"},
        {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, "all commands"},
    }};
    return flagNames(stages, names);
}

std::string accessNames(VkAccessFlags2 access) {
    static const std::array<std::pair<VkAccessFlags2, const char*>, 14> names{{
        {VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, "sampled read"},
        {VK_ACCESS_2_SHADER_STORAGE_READ_BIT, "storage read"},
        {VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, "storage write"},
        {VK_ACCESS_2_UNIFORM_READ_BIT, "uniform read"},
        {VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, "colour read"},
        {VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, "colour write"},
        {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, "depth read"},
        {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, "depth write"},
        {VK_ACCESS_2_TRANSFER_READ_BIT, "transfer read"},
        {VK_ACCESS_2_TRANSFER_WRITE_BIT, "transfer write"},
        {VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, "indirect read"},
        {VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, "vertex read"},
        {VK_ACCESS_2_INDEX_READ_BIT, "index read"},
        {VK_ACCESS_2_HOST_READ_BIT, "host read"},
    }};
    return flagNames(access, names);
}

} // namespace sw::graph
