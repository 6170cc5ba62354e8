#pragma once
// The graphics pipelines of one picture and the layout they share (the palette's storage
// buffer at set 0, binding 0; the avatar's base-colour texture at set 1, binding 0; and 112
// bytes of push constants: PushConstants). Each way of drawing is one pipeline with fixed
// state; the mirror's three steps are explained in renderer.h.
#include <array>
#include <mutex>

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "avatar.h"

namespace fa::render {

class GpuContext;

struct PushConstants {
    glm::mat4 viewProjection;  // stage space to clip space
    glm::vec4 clipPlane;       // keep dot(plane, p) >= 0
    glm::vec4 colour;          // the avatar's material: its base colour, linear RGBA
    glm::vec4 material{0.5f, 0.0f, 0.0f, 0.0f};  // the avatar's: alpha cutoff (Mask), 1 unlit
};
static_assert(sizeof(PushConstants) == 112, "the shaders' push block");

// How one of the avatar's materials is drawn: seen directly or in the mirror, with its texture
// or its colour alone, and its glTF alphaMode and doubleSided.
struct AvatarLook {
    bool mirrored = false, textured = true, doubleSided = false;
    AlphaMode alpha = AlphaMode::Opaque;
};
constexpr int kAvatarLookCount = 2 * 2 * 2 * 3;

enum class Pass {
    Scene,          // the room and devices, lit, depth tested
    SceneMirrored,  // the same through the reflection: inside the stencil, winding flipped
    SceneOnTop,     // devices over everything (the top view's markers)
    MirrorMask,     // the glass into the stencil only
    MirrorGlass,    // the glass's tint over the reflection, writing its depth
    Translucent,    // the fitted spheres' shells: blended, depth tested, not written, outer faces
    TranslucentMirrored,
};
constexpr int kPassCount = 7;

class Pipelines {
public:
    // How the pipelines are made: all but the rarer avatar looks at once (a picture's first
    // frame then compiles nothing on lavapipe), or each on first use (pipelines that may never
    // draw: a renderer's own target when it only draws into other targets, Renderer::buildView).
    enum class Make { Now, OnFirstUse };
    // Throws GpuError.
    // samples: the render pass's attachments'.
    Pipelines(const GpuContext& context, VkRenderPass renderPass, VkSampleCountFlagBits samples, Make make = Make::Now);
    ~Pipelines();
    Pipelines(const Pipelines&) = delete;
    Pipelines& operator=(const Pipelines&) = delete;

    // Throws GpuError where it is made now (Make::OnFirstUse).
    VkPipeline get(Pass pass) const;
    // The skinned avatar's: the opaque, one-sided looks made with the others, the rest (masked,
    // blended, double-sided) on first use, since most avatars need none of them and each is a
    // shader compiled on lavapipe. Throws GpuError.
    VkPipeline avatar(const AvatarLook& look) const;
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }  // set 0: the palette
    VkDescriptorSetLayout textureSetLayout() const { return textureSetLayout_; }  // set 1

private:
    void destroy();
    VkPipeline makeAvatar(const AvatarLook& look) const;
    VkPipeline makePass(Pass pass) const;

    const GpuContext& context_;
    VkRenderPass renderPass_;
    VkSampleCountFlagBits samples_;
    // scene.vert, skinned.vert, lit.frag, mirror.frag, avatar.frag: kept for what is made later.
    VkShaderModule modules_[5] = {};
    mutable std::mutex avatarMutex_, passMutex_;
    mutable std::array<VkPipeline, kAvatarLookCount> avatarPipelines_{};
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout textureSetLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    mutable VkPipeline pipelines_[kPassCount] = {};
};

}  // namespace fa::render
