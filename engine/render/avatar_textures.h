#pragma once
// The avatar's base-colour textures on the GPU (glTF's baseColorTexture, decoded to RGBA8 by
// avatar_gltf.h), each an sRGB image with a descriptor set for the avatar's fragment shader,
// and a 1x1 white texture for every material that has none: white times the material's
// factor is the factor, so a texture-less avatar draws in its material colours and needs no
// second shader or pipeline. That fallback is the documented behaviour, not an error.
//
// Sampling: bilinear, repeating (glTF's default wrap), no mipmaps (a texture seen much smaller
// than its size shimmers a little; the samplers of the file are not read).
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "avatar.h"
#include "gpu_memory.h"

namespace fa::render {

class GpuContext;

class AvatarTextures {
public:
    // setLayout: Pipelines::textureSetLayout(). Throws GpuError.
    AvatarTextures(const GpuContext& context, GpuArena& arena, VkDescriptorSetLayout setLayout);
    ~AvatarTextures();
    AvatarTextures(const AvatarTextures&) = delete;
    AvatarTextures& operator=(const AvatarTextures&) = delete;

    // Uploads an avatar's textures in place of the last one's, whose images and sets are
    // destroyed: the caller must have waited for every picture that used them. The images'
    // memory comes from `arena`, the avatar's own (the caller frees the last avatar's arena
    // once this returns). Throws std::invalid_argument naming the avatar and the texture when
    // one is larger than the device's maxImageDimension2D or its pixels are not width x height
    // x 4 bytes; GpuError.
    void replace(const std::vector<AvatarTexture>& textures, const std::string& avatarName, GpuArena& arena);
    // replace()'s checks alone, so a caller can refuse an avatar before changing anything.
    void check(const std::vector<AvatarTexture>& textures, const std::string& avatarName) const;

    // The set of Avatar::textures[index]; the white texture's for -1 (no texture) or an index
    // the avatar does not have.
    VkDescriptorSet set(int index) const;
    size_t count() const { return images_.size(); }

private:
    GpuImage upload(GpuArena& arena, uint32_t width, uint32_t height, const std::uint8_t* rgba);
    VkDescriptorSet allocateSet(VkDescriptorPool pool, const GpuImage& image);
    void destroyAvatarTextures();
    void destroyAll();

    const GpuContext& context_;
    GpuArena& arena_;  // the white texture's (the renderer's own)
    VkDescriptorSetLayout setLayout_;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorPool whitePool_ = VK_NULL_HANDLE;
    GpuImage white_;
    VkDescriptorSet whiteSet_ = VK_NULL_HANDLE;
    VkDescriptorPool avatarPool_ = VK_NULL_HANDLE;  // the current avatar's sets, one per image
    std::vector<GpuImage> images_;
    std::vector<VkDescriptorSet> sets_;
};

}  // namespace fa::render
