#pragma once
// The Vulkan objects every drawing part of the renderer makes the same way: shader modules,
// graphics pipelines over the fixed state they all share, and descriptor pools of image
// samplers; and the pieces of state more than one of them fills alike (the blend, a colour
// attachment). One place for the boilerplate; what differs between the scene's pipelines
// (pipelines.cpp) and the headset panel's (scene_panel.cpp) is PipelineState. Each throws
// GpuError naming the call and `what` it was for.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

namespace fa::render {

// SPIR-V embedded at build time (engine/render/CMakeLists.txt), `bytes` long.
VkShaderModule makeShaderModule(VkDevice device, const uint32_t* code, size_t bytes, const char* what);

// The state that differs from one pipeline to the next. The rest is shared: triangle lists, one
// viewport and one scissor (both dynamic), filled polygons, one colour attachment at subpass 0.
struct PipelineState {
    VkPipelineShaderStageCreateInfo stages[2]{};  // vertex, fragment
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the render pass's attachments'
    VkPipelineDepthStencilStateCreateInfo depthStencil{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    VkPipelineColorBlendAttachmentState blend{};
};

// A shader stage running `module`'s main, with its specialisation (may be null).
VkPipelineShaderStageCreateInfo shaderStage(VkShaderStageFlagBits stage, VkShaderModule module,
                                            const VkSpecializationInfo* specialization = nullptr);

VkPipeline makeGraphicsPipeline(VkDevice device, VkPipelineLayout layout, VkRenderPass renderPass,
                                const PipelineState& state, const char* what);

// Red, green, blue and alpha: every channel of a colour attachment written.
constexpr VkColorComponentFlags kAllColourComponents =
    VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;

// Blending "over" by the fragment's alpha, writing `writeMask`: colour = a * src + (1 - a) * dst,
// while the target's alpha stays as it was (0 * src + 1 * dst).
VkPipelineColorBlendAttachmentState alphaOverBlend(VkColorComponentFlags writeMask);

// A single-sampled colour attachment cleared at the start of the pass and kept at its end,
// its old contents undefined, left in `finalLayout`; it has no stencil.
VkAttachmentDescription clearedColourAttachment(VkFormat format, VkImageLayout finalLayout);

// A pool of `sets` sets of one combined image sampler each, sets freeable one by one (as Dear
// ImGui's Vulkan backend frees its font's).
VkDescriptorPool makeSamplerPool(VkDevice device, uint32_t sets, const char* what);

// Points binding 0 of `set` at a combined image sampler, or at a storage buffer.
void writeSamplerDescriptor(VkDevice device, VkDescriptorSet set, const VkDescriptorImageInfo& image);
void writeStorageDescriptor(VkDevice device, VkDescriptorSet set, const VkDescriptorBufferInfo& buffer);

}  // namespace fa::render
