#include "pipelines.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "avatar.h"
#include "gpu_context.h"
#include "scene_geometry.h"
#include "vk_builders.h"

// SPIR-V made from shaders/*.{vert,frag} by glslangValidator at build time
// (engine/render/CMakeLists.txt): embedded, so the executable needs no files beside it.
#include "shaders/avatar_frag.h"
#include "shaders/lit_frag.h"
#include "shaders/mirror_frag.h"
#include "shaders/scene_vert.h"
#include "shaders/skinned_vert.h"

namespace fa::render {
namespace {

enum class Stencil { Off, WriteOne, EqualOne };

struct PipelineDesc {
    bool skinned = false;  // skinned.vert and avatar.frag
    bool glass = false;  // mirror.frag, else lit.frag
    bool translucent = false;  // lit.frag's kTranslucent: blended by the vertex alpha
    bool untextured = false;  // avatar.frag without kTextured: the material's colour alone
    bool doubleSided = false;  // no culling; skinned.vert and avatar.frag's kTwoSided
    AlphaMode alpha = AlphaMode::Opaque;  // avatar.frag's kAlpha
    bool mirrored = false;
    bool depthTest = true, depthWrite = true;
    bool colourWrite = true, blend = false;
    Stencil stencil = Stencil::Off;
};

VkPipeline makePipeline(VkDevice device, VkPipelineLayout layout, VkRenderPass renderPass, VkSampleCountFlagBits samples,
                        VkShaderModule vert, VkShaderModule frag, const PipelineDesc& d) {
    PipelineState state;
    // scene.vert's constant_id 1, kUnlit (the glass), or skinned.vert's 2, kTwoSided; lit.frag's
    // constant_id 0, kTranslucent, or avatar.frag's 0, 1 and 2: kTextured, kAlpha, kTwoSided.
    const VkBool32 vertexFlag = (d.skinned ? d.doubleSided : d.glass) ? VK_TRUE : VK_FALSE;
    const std::uint32_t fragmentFlags[3] = {(d.skinned ? !d.untextured : d.translucent) ? 1u : 0u,
                                            static_cast<std::uint32_t>(d.alpha), d.doubleSided ? 1u : 0u};
    const VkSpecializationMapEntry vertexEntry{d.skinned ? 2u : 1u, 0, sizeof(VkBool32)};
    const VkSpecializationMapEntry fragmentEntries[3] = {{0, 0, 4}, {1, 4, 4}, {2, 8, 4}};
    const VkSpecializationInfo vertexSpecialization{1, &vertexEntry, sizeof vertexFlag, &vertexFlag};
    const VkSpecializationInfo fragmentSpecialization{d.skinned ? 3u : 1u, fragmentEntries, sizeof fragmentFlags,
                                                      fragmentFlags};
    state.stages[0] = shaderStage(VK_SHADER_STAGE_VERTEX_BIT, vert, &vertexSpecialization);
    state.stages[1] = shaderStage(VK_SHADER_STAGE_FRAGMENT_BIT, frag, d.glass ? nullptr : &fragmentSpecialization);

    VkVertexInputBindingDescription binding{};
    VkVertexInputAttributeDescription attributes[5]{};
    uint32_t attributeCount = 0;
    if (d.skinned) {
        binding = {0, sizeof(AvatarVertex), VK_VERTEX_INPUT_RATE_VERTEX};
        attributes[0] = {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(AvatarVertex, position)};
        attributes[1] = {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(AvatarVertex, normal)};
        attributes[2] = {2, 0, VK_FORMAT_R16G16B16A16_UINT, offsetof(AvatarVertex, joints)};
        attributes[3] = {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(AvatarVertex, weights)};
        attributes[4] = {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(AvatarVertex, uv)};
        attributeCount = 5;
    } else {
        binding = {0, sizeof(SceneVertex), VK_VERTEX_INPUT_RATE_VERTEX};
        attributes[0] = {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SceneVertex, position)};
        attributes[1] = {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SceneVertex, normal)};
        attributes[2] = {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(SceneVertex, colour)};
        attributeCount = 3;
    }
    state.vertexInput.vertexBindingDescriptionCount = 1;
    state.vertexInput.pVertexBindingDescriptions = &binding;
    state.vertexInput.vertexAttributeDescriptionCount = attributeCount;
    state.vertexInput.pVertexAttributeDescriptions = attributes;

    state.cullMode = d.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
    // Counter-clockwise triangles (glTF's front faces) stay counter-clockwise on screen: the
    // projection's Y flip (camera.h) and Vulkan's downward framebuffer Y cancel. The reflection
    // mirrors the picture, so there the front faces are the clockwise ones.
    state.frontFace = d.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    state.samples = samples;

    VkPipelineDepthStencilStateCreateInfo& depth = state.depthStencil;
    depth.depthTestEnable = d.depthTest;
    depth.depthWriteEnable = d.depthWrite;
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    depth.stencilTestEnable = d.stencil != Stencil::Off;
    VkStencilOpState s{};
    s.reference = 1;
    s.compareMask = 0xff;
    s.writeMask = d.stencil == Stencil::WriteOne ? 0xff : 0;
    s.compareOp = d.stencil == Stencil::EqualOne ? VK_COMPARE_OP_EQUAL : VK_COMPARE_OP_ALWAYS;
    s.passOp = d.stencil == Stencil::WriteOne ? VK_STENCIL_OP_REPLACE : VK_STENCIL_OP_KEEP;
    s.failOp = VK_STENCIL_OP_KEEP;
    s.depthFailOp = VK_STENCIL_OP_KEEP;
    depth.front = s;
    depth.back = s;

    const VkColorComponentFlags writeMask = d.colourWrite ? kAllColourComponents : 0;
    if (d.blend) state.blend = alphaOverBlend(writeMask);
    else state.blend.colorWriteMask = writeMask;
    return makeGraphicsPipeline(device, layout, renderPass, state, "scene");
}

int lookIndex(const AvatarLook& l) {
    return (l.mirrored ? 1 : 0) + (l.textured ? 2 : 0) + (l.doubleSided ? 4 : 0) + 8 * static_cast<int>(l.alpha);
}

}  // namespace

Pipelines::Pipelines(const GpuContext& context, VkRenderPass renderPass, VkSampleCountFlagBits samples, Make make)
    : context_(context), renderPass_(renderPass), samples_(samples) {
    const VkDevice device = context.device();
    try {
        VkDescriptorSetLayoutBinding palette{};
        palette.binding = 0;
        palette.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        palette.descriptorCount = 1;
        palette.stageFlags = VK_SHADER_STAGE_VERTEX_BIT;
        VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        setInfo.bindingCount = 1;
        setInfo.pBindings = &palette;
        vkCheck(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout_), "vkCreateDescriptorSetLayout");
        VkDescriptorSetLayoutBinding texture{};
        texture.binding = 0;
        texture.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        texture.descriptorCount = 1;
        texture.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
        setInfo.pBindings = &texture;
        vkCheck(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &textureSetLayout_), "vkCreateDescriptorSetLayout");
        VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PushConstants)};
        const VkDescriptorSetLayout sets[2] = {setLayout_, textureSetLayout_};
        VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layoutInfo.setLayoutCount = 2;
        layoutInfo.pSetLayouts = sets;
        layoutInfo.pushConstantRangeCount = 1;
        layoutInfo.pPushConstantRanges = &push;
        vkCheck(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");

        modules_[0] = makeShaderModule(device, fa_spv_scene_vert, sizeof(fa_spv_scene_vert), "scene.vert");
        modules_[1] = makeShaderModule(device, fa_spv_skinned_vert, sizeof(fa_spv_skinned_vert), "skinned.vert");
        modules_[2] = makeShaderModule(device, fa_spv_lit_frag, sizeof(fa_spv_lit_frag), "lit.frag");
        modules_[3] = makeShaderModule(device, fa_spv_mirror_frag, sizeof(fa_spv_mirror_frag), "mirror.frag");
        modules_[4] = makeShaderModule(device, fa_spv_avatar_frag, sizeof(fa_spv_avatar_frag), "avatar.frag");
        if (make == Make::Now) {
            for (int pass = 0; pass < kPassCount; ++pass) get(static_cast<Pass>(pass));
            for (const bool mirrored : {false, true})
                for (const bool textured : {false, true}) avatar(AvatarLook{mirrored, textured});
        }
    } catch (...) {
        destroy();
        throw;
    }
}

VkPipeline Pipelines::makePass(Pass pass) const {
    auto build = [&](PipelineDesc d) {
        const VkShaderModule frag = d.skinned ? modules_[4] : d.glass ? modules_[3] : modules_[2];
        return makePipeline(context_.device(), layout_, renderPass_, samples_, d.skinned ? modules_[1] : modules_[0],
                            frag, d);
    };
    switch (pass) {
        case Pass::Scene: return build({});
        case Pass::SceneMirrored: return build({.mirrored = true, .stencil = Stencil::EqualOne});
        case Pass::SceneOnTop: return build({.depthTest = false, .depthWrite = false});
        case Pass::MirrorMask:
            return build({.glass = true, .depthWrite = false, .colourWrite = false, .stencil = Stencil::WriteOne});
        case Pass::MirrorGlass: return build({.glass = true, .blend = true, .stencil = Stencil::EqualOne});
        // Only the shell's outer faces (back faces culled), so each pixel is tinted once; a
        // camera inside a sphere sees none of it, but its reflection.
        case Pass::Translucent: return build({.translucent = true, .depthWrite = false, .blend = true});
        case Pass::TranslucentMirrored:
            return build({.translucent = true, .mirrored = true, .depthWrite = false, .blend = true,
                          .stencil = Stencil::EqualOne});
    }
    throw std::invalid_argument("Pipelines: no pass " + std::to_string(static_cast<int>(pass)));
}

VkPipeline Pipelines::get(Pass pass) const {
    const std::lock_guard<std::mutex> lock(passMutex_);
    VkPipeline& p = pipelines_[static_cast<int>(pass)];
    if (!p) p = makePass(pass);
    return p;
}

VkPipeline Pipelines::makeAvatar(const AvatarLook& look) const {
    PipelineDesc d{.skinned = true, .untextured = !look.textured, .doubleSided = look.doubleSided, .alpha = look.alpha,
                   .mirrored = look.mirrored};
    if (look.mirrored) d.stencil = Stencil::EqualOne;
    // Blended surfaces are drawn after the opaque ones (Renderer::setAvatar orders them) and
    // write no depth, so that one does not hide another drawn after it behind it.
    if (look.alpha == AlphaMode::Blend) d.blend = true, d.depthWrite = false;
    return makePipeline(context_.device(), layout_, renderPass_, samples_, modules_[1], modules_[4], d);
}

VkPipeline Pipelines::avatar(const AvatarLook& look) const {
    const std::lock_guard<std::mutex> lock(avatarMutex_);
    VkPipeline& p = avatarPipelines_[size_t(lookIndex(look))];
    if (!p) p = makeAvatar(look);
    return p;
}

Pipelines::~Pipelines() { destroy(); }

void Pipelines::destroy() {
    const VkDevice device = context_.device();
    for (VkPipeline& p : pipelines_) {
        if (p) vkDestroyPipeline(device, p, nullptr);
        p = VK_NULL_HANDLE;
    }
    for (VkPipeline& p : avatarPipelines_) {
        if (p) vkDestroyPipeline(device, p, nullptr);
        p = VK_NULL_HANDLE;
    }
    for (VkShaderModule& m : modules_) {
        if (m) vkDestroyShaderModule(device, m, nullptr);
        m = VK_NULL_HANDLE;
    }
    if (layout_) vkDestroyPipelineLayout(device, layout_, nullptr);
    if (setLayout_) vkDestroyDescriptorSetLayout(device, setLayout_, nullptr);
    if (textureSetLayout_) vkDestroyDescriptorSetLayout(device, textureSetLayout_, nullptr);
    layout_ = VK_NULL_HANDLE;
    setLayout_ = VK_NULL_HANDLE;
    textureSetLayout_ = VK_NULL_HANDLE;
}

}  // namespace fa::render
