#include "pipelines.hpp"

#include "check.hpp"
#include "scene.hpp"

#include <cstddef>
#include <vector>

namespace sw::render {
namespace {

struct PipelineDesc {
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE; // none: depth only
    uint32_t attributeMask = 0xF;             // bit i: vertex attribute location i is read
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    bool depthBias = false;
    bool additive = false; // a later pass over drawn surfaces: no depth write, colour added
    VkFormat color = VK_FORMAT_UNDEFINED;
    VkFormat depth = VK_FORMAT_UNDEFINED;
    const char* name = "";
};

vk::Pipeline build(vk::Context& context, const SceneLayouts& layouts, const PipelineDesc& desc) {
    VkPipelineShaderStageCreateInfo stages[2]{};
    uint32_t stageCount = 0;
    stages[stageCount++] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT,
                            desc.vertex, "main", nullptr};
    if (desc.fragment)
        stages[stageCount++] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                                VK_SHADER_STAGE_FRAGMENT_BIT, desc.fragment, "main", nullptr};

    const VkVertexInputBindingDescription binding{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv)},
    };
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = 1;
    vertexInput.pVertexBindingDescriptions = &binding;
    // Only the attributes the shader reads: the validation layer warns of unused ones.
    std::vector<VkVertexInputAttributeDescription> used;
    for (uint32_t i = 0; i < 4; ++i)
        if (desc.attributeMask & (1u << i)) used.push_back(attributes[i]);
    vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(used.size());
    vertexInput.pVertexAttributeDescriptions = used.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cull;
    // The projection flips Y for Vulkan, which keeps glTF's counter-clockwise front faces.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    // Shadow casters are pushed back against acne. An additive pass is pulled forward
    // instead, so the same surface passes LESS_OR_EQUAL whatever rounding its second
    // transform takes (invariant gl_Position would say it, but Mesa rejects the decoration
    // on the gl_PerVertex member glslang puts it on).
    raster.depthBiasEnable = desc.depthBias || desc.additive;
    raster.depthBiasConstantFactor = desc.additive ? -2.0f : 1.25f;
    raster.depthBiasSlopeFactor = desc.additive ? -1.0f : 1.75f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = desc.additive ? VK_FALSE : VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    if (desc.additive) {
        blendAttachment.blendEnable = VK_TRUE;
        blendAttachment.srcColorBlendFactor = blendAttachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
        blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        blendAttachment.colorBlendOp = blendAttachment.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                                     VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = desc.color != VK_FORMAT_UNDEFINED ? 1 : 0;
    blend.pAttachments = &blendAttachment;
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = desc.color != VK_FORMAT_UNDEFINED ? 1 : 0;
    rendering.pColorAttachmentFormats = &desc.color;
    rendering.depthAttachmentFormat = desc.depth;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = stageCount;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layouts.pipeline.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    vk::check(vkCreateGraphicsPipelines(context.device().get(), context.pipelineCache().get(), 1, &info, nullptr, &pipeline),
              "vkCreateGraphicsPipelines");
    context.device().setName(pipeline, desc.name);
    return vk::Pipeline(context.device().get(), pipeline);
}

} // namespace

ScenePipelines::ScenePipelines(vk::Context& context, ShaderLibrary& shaders, const SceneLayouts& layouts,
                               const TargetFormats& formats, tiers::Tier tier, const std::set<LitVariant>& used) {
    for (const LitVariant& variant : used) {
        const VariantKey key{tier, variant.features};
        const VkShaderModule vertex =
            shaders.get({"lit.vert", shader::Stage::Vertex, key.defines(shader::Stage::Vertex), tier}).module.get();
        const VkShaderModule fragment =
            shaders.get({"lit.frag", shader::Stage::Fragment, key.defines(shader::Stage::Fragment), tier}).module.get();
        const std::string name = "lit " + featureNames(key.featuresFor(shader::Stage::Fragment)) +
                                 (variant.doubleSided ? " double-sided" : "");
        lit_.emplace(variant, build(context, layouts,
                                    {vertex, fragment, key.litVertexAttributes(),
                                     VkCullModeFlags(variant.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT),
                                     false, false, formats.color, formats.depth, name.c_str()}));
        if (tier == tiers::Tier::PS11) {
            const VkShaderModule lightVertex =
                shaders.get({"light_pass.vert", shader::Stage::Vertex, key.defines(shader::Stage::Vertex), tier}).module.get();
            const VkShaderModule lightFragment =
                shaders.get({"light_pass.frag", shader::Stage::Fragment, key.defines(shader::Stage::Fragment), tier}).module.get();
            lightPass_.emplace(variant, build(context, layouts,
                                              {lightVertex, lightFragment, key.litVertexAttributes(),
                                               VkCullModeFlags(variant.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT),
                                               false, true, formats.color, formats.depth, ("ps1.1 light pass " + name).c_str()}));
        }
        // ps1.1 spends its 8 slots on diffuse light: the normal map's highlight is a second pass.
        if (tier == tiers::Tier::PS11 && (key.featuresFor(shader::Stage::Fragment) & kNormalMap) &&
            !specular_.contains(variant.doubleSided)) {
            const VkShaderModule specularVertex =
                shaders.get({"specular_pass.vert", shader::Stage::Vertex, {}, tier}).module.get();
            const VkShaderModule specularFragment =
                shaders.get({"specular_pass.frag", shader::Stage::Fragment, {}, tier}).module.get();
            specular_.emplace(variant.doubleSided,
                              build(context, layouts,
                                    {specularVertex, specularFragment, 0xFu,
                                     VkCullModeFlags(variant.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT),
                                     false, true, formats.color, formats.depth, "ps1.1 specular pass"}));
        }
    }
    const VkShaderModule shadowVertex = shaders.get({"shadow.vert", shader::Stage::Vertex, {}, tier}).module.get();
    shadow_ = build(context, layouts,
                    {shadowVertex, VK_NULL_HANDLE, 0x1u, VK_CULL_MODE_NONE, true, false, VK_FORMAT_UNDEFINED, formats.shadow,
                     "shadow"});
}

} // namespace sw::render
