#pragma once
// How a pass uses a resource, and what each use means to Vulkan: the one table of pipeline
// stages, accesses, image layouts and usage flags (uses.cpp). Barriers, layouts and the
// usage a transient resource is created with are all derived from it.
#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

namespace sw::graph {

enum class Use : uint8_t {
    Sampled,             // read through a sampler by the pass's shaders
    StorageRead,         // a storage image or buffer, read
    StorageWrite,        // written (what was there before is kept)
    StorageReadWrite,
    UniformRead,         // a uniform buffer
    ColorAttachment,     // drawn into; blending reads what is there
    DepthAttachment,     // tested and written
    DepthReadOnly,       // tested, never written (it may be sampled in the same pass)
    TransferSource,      // copied or blitted from
    TransferDestination, // copied, blitted or cleared into
    IndirectArguments,   // vkCmdDrawIndirect / vkCmdDispatchIndirect parameters
    VertexInput,         // vertex or instance attributes
    IndexInput,
    HostRead,            // after the frame's fence, by the CPU (an export's final use)
    Present,             // handed to the presentation engine (an export's final use)
};

struct UseInfo {
    std::string_view name;
    VkPipelineStageFlags2 stages; // fixed stages; 0 where the pass's shader stages decide
    VkAccessFlags2 access;
    VkImageLayout layout;         // for images
    VkImageUsageFlags imageUsage;
    VkBufferUsageFlags bufferUsage;
    bool writes;
    bool attachment;
};

const UseInfo& useInfo(Use use);

// The pipeline stages `use` touches in a pass whose shaders run at `shaderStages`
// (VK_SHADER_STAGE_*; compute passes: VK_SHADER_STAGE_COMPUTE_BIT).
VkPipelineStageFlags2 stagesOf(Use use, VkShaderStageFlags shaderStages);

std::string_view layoutName(VkImageLayout layout);
// "fragment shader | color attachment output", for the frame graph's listing and its errors.
std::string stageNames(VkPipelineStageFlags2 stages);
std::string accessNames(VkAccessFlags2 access);

} // namespace sw::graph
