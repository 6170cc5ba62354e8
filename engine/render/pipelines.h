#pragma once
// The graphics pipelines of one picture and the layout they share (the palette's storage
// buffer at set 0, binding 0; the avatar's base-colour texture at set 1, binding 0; and 96
// bytes of push constants: PushConstants). Each way of
// drawing is one pipeline with fixed state; the mirror's three steps are explained in
// renderer.cpp.
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

namespace fa::render {

class GpuContext;

struct PushConstants {
    glm::mat4 viewProjection;  // stage space to clip space
    glm::vec4 clipPlane;       // keep dot(plane, p) >= 0
    glm::vec4 colour;          // material colour (the avatar)
};
static_assert(sizeof(PushConstants) == 96, "the shaders' push block");

enum class Pass {
    Scene,          // the room and devices, lit, depth tested
    SceneMirrored,  // the same through the reflection: inside the stencil, winding flipped
    SceneOnTop,     // devices over everything (the top view's markers)
    Avatar,         // the skinned avatar
    AvatarMirrored,
    MirrorMask,     // the glass into the stencil only
    MirrorGlass,    // the glass's tint over the reflection, writing its depth
    Translucent,    // the fitted spheres' shells: blended, depth tested, not written, outer faces
    TranslucentMirrored,
    AvatarUntextured,  // Avatar and AvatarMirrored for a material without a texture: no sampling
    AvatarUntexturedMirrored,
};
constexpr int kPassCount = 11;

class Pipelines {
public:
    // Throws GpuError.
    // samples: the render pass's attachments'.
    Pipelines(const GpuContext& context, VkRenderPass renderPass, VkSampleCountFlagBits samples);
    ~Pipelines();
    Pipelines(const Pipelines&) = delete;
    Pipelines& operator=(const Pipelines&) = delete;

    VkPipeline get(Pass pass) const { return pipelines_[static_cast<int>(pass)]; }
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }  // set 0: the palette
    VkDescriptorSetLayout textureSetLayout() const { return textureSetLayout_; }  // set 1

private:
    void destroy();

    const GpuContext& context_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout textureSetLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipelines_[kPassCount] = {};
};

}  // namespace fa::render
