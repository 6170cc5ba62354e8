#include "vk_builders.h"

#include <string>

#include "vk_check.h"

namespace fa::render {
namespace {

void check(VkResult r, const char* call, const char* what) {
    const std::string origin = std::string(call) + " (" + what + ")";
    vkCheck(r, origin.c_str());
}

}  // namespace

VkShaderModule makeShaderModule(VkDevice device, const uint32_t* code, size_t bytes, const char* what) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes;
    info.pCode = code;
    VkShaderModule m = VK_NULL_HANDLE;
    check(vkCreateShaderModule(device, &info, nullptr, &m), "vkCreateShaderModule", what);
    return m;
}

VkPipelineShaderStageCreateInfo shaderStage(VkShaderStageFlagBits stage, VkShaderModule module,
                                            const VkSpecializationInfo* specialization) {
    return {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, stage, module, "main", specialization};
}

VkPipeline makeGraphicsPipeline(VkDevice device, VkPipelineLayout layout, VkRenderPass renderPass,
                                const PipelineState& s, const char* what) {
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = s.cullMode;
    raster.frontFace = s.frontFace;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = s.samples;
    VkPipelineColorBlendStateCreateInfo blending{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blending.attachmentCount = 1;
    blending.pAttachments = &s.blend;
    const VkDynamicState dynamics[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamics;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 2;
    info.pStages = s.stages;
    info.pVertexInputState = &s.vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &s.depthStencil;
    info.pColorBlendState = &blending;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    info.renderPass = renderPass;
    info.subpass = 0;
    VkPipeline p = VK_NULL_HANDLE;
    check(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &p), "vkCreateGraphicsPipelines", what);
    return p;
}

VkPipelineColorBlendAttachmentState alphaOverBlend(VkColorComponentFlags writeMask) {
    // Fields in order: enable; colour's source and destination factors and operation; alpha's; mask.
    return {VK_TRUE,
            VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, VK_BLEND_OP_ADD,
            VK_BLEND_FACTOR_ZERO, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD,
            writeMask};
}

VkAttachmentDescription clearedColourAttachment(VkFormat format, VkImageLayout finalLayout) {
    // Fields in order: flags, format, samples; colour's load and store; stencil's; the layouts.
    return {0, format, VK_SAMPLE_COUNT_1_BIT,
            VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE,
            VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
            VK_IMAGE_LAYOUT_UNDEFINED, finalLayout};
}

VkDescriptorPool makeSamplerPool(VkDevice device, uint32_t sets, const char* what) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    info.maxSets = sets;
    info.poolSizeCount = 1;
    info.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    check(vkCreateDescriptorPool(device, &info, nullptr, &pool), "vkCreateDescriptorPool", what);
    return pool;
}

namespace {

void writeDescriptor(VkDevice device, VkDescriptorSet set, VkDescriptorType type, const VkDescriptorImageInfo* image,
                     const VkDescriptorBufferInfo* buffer) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = type;
    write.pImageInfo = image;
    write.pBufferInfo = buffer;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace

void writeSamplerDescriptor(VkDevice device, VkDescriptorSet set, const VkDescriptorImageInfo& image) {
    writeDescriptor(device, set, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &image, nullptr);
}

void writeStorageDescriptor(VkDevice device, VkDescriptorSet set, const VkDescriptorBufferInfo& buffer) {
    writeDescriptor(device, set, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &buffer);
}

}  // namespace fa::render
