#pragma once
// The avatar's base-colour textures on the GPU (glTF's baseColorTexture, decoded to RGBA8 by
// avatar_gltf.h), each an sRGB image with a descriptor set for the avatar's fragment shader,
// and a 1x1 white texture for every material that has none: white times the material's
// factor is the factor, so a texture-less avatar draws in its material colours and needs no
// second shader or pipeline. That fallback is the documented behaviour, not an error.
//
// Sampling: each texture through its file's sampler (glTF's filters and wraps; where the file
// sets none, trilinear and repeating), with mipmaps made by the GPU at upload (halving with
// linear filtering; a device that cannot blit the format gets the full size alone), so that a
// texture seen much smaller than its size does not shimmer in the mirror.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "avatar.h"
#include "gpu_memory.h"

namespace fa::render {

class GpuContext;

// One of the avatar's images seen through one sampler: each has its own descriptor set.
struct TextureBinding {
    int image = -1;  // Avatar::textures
    AvatarSampler sampler;
    bool operator==(const TextureBinding&) const = default;
};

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
    // `bindings` name the images and samplers the materials use; also an std::invalid_argument
    // for a binding whose image is not one of `textures`.
    void replace(const std::vector<AvatarTexture>& textures, const std::vector<TextureBinding>& bindings,
                 const std::string& avatarName, GpuArena& arena);
    // replace()'s checks alone, so a caller can refuse an avatar before changing anything.
    void check(const std::vector<AvatarTexture>& textures, const std::vector<TextureBinding>& bindings,
               const std::string& avatarName) const;

    // The set of bindings[index]; the white texture's for -1 (no texture) or an index beyond
    // them.
    VkDescriptorSet set(int index) const;
    size_t count() const { return images_.size(); }
    // The mip levels textures are made with on this device: all of them, or 1 where the
    // format cannot be blitted with linear filtering.
    uint32_t mipLevelsFor(uint32_t width, uint32_t height) const;
    // The same for a device, before any textures are made there.
    static uint32_t mipLevelsOn(const GpuContext& context, uint32_t width, uint32_t height);

private:
    GpuImage upload(GpuArena& arena, uint32_t width, uint32_t height, const std::uint8_t* rgba);
    VkDescriptorSet allocateSet(VkDescriptorPool pool, const GpuImage& image, VkSampler sampler);
    VkSampler samplerFor(const AvatarSampler& sampler);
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
    std::vector<VkDescriptorSet> sets_;  // one a binding
    std::vector<std::pair<AvatarSampler, VkSampler>> samplers_;  // the current avatar's
    bool mipmaps_ = false;  // the format can be blitted with linear filtering
};

}  // namespace fa::render
