#pragma once
// Graphics pipelines for the scene passes, built with dynamic rendering against the
// target formats, through the on-disk pipeline cache.
#include "layouts.hpp"
#include "shader_library.hpp"

namespace sw::render {

struct TargetFormats {
    VkFormat color = VK_FORMAT_R8G8B8A8_SRGB;
    VkFormat depth = VK_FORMAT_D32_SFLOAT;
    VkFormat shadow = VK_FORMAT_D32_SFLOAT;
};

struct ScenePipelines {
    vk::Pipeline litCulled;     // back faces culled
    vk::Pipeline litDoubleSided;
    vk::Pipeline shadow;        // depth only, slope-scaled bias
};

ScenePipelines createScenePipelines(vk::Context& context, ShaderLibrary& shaders, const SceneLayouts& layouts,
                                    const TargetFormats& formats, const std::vector<shader::Define>& defines,
                                    tiers::Tier tier);

} // namespace sw::render
