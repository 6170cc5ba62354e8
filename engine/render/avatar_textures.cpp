#include "avatar_textures.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "gpu_context.h"
#include "vk_barrier.h"
#include "vk_builders.h"

namespace fa::render {
namespace {

// glTF's base-colour images are sRGB: an _SRGB format makes the sampler return linear light.
constexpr VkFormat kTextureFormat = VK_FORMAT_R8G8B8A8_SRGB;

VkDescriptorPool makePool(VkDevice device, uint32_t sets) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = sets;
    info.poolSizeCount = 1;
    info.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vkCheck(vkCreateDescriptorPool(device, &info, nullptr, &pool), "vkCreateDescriptorPool");
    return pool;
}

// Levels [level, level + count) of the image.
void transition(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags srcAccess,
                VkAccessFlags dstAccess, VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage,
                uint32_t level = 0, uint32_t count = 1) {
    VkImageMemoryBarrier b = imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, from, to, srcAccess, dstAccess);
    b.subresourceRange.baseMipLevel = level;
    b.subresourceRange.levelCount = count;
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

// glTF's sampler values (AvatarSampler, checked by the loader) as Vulkan's.
VkSamplerCreateInfo samplerInfo(const AvatarSampler& s) {
    auto wrap = [](int gltf) {
        return gltf == 33071   ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
               : gltf == 33648 ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                               : VK_SAMPLER_ADDRESS_MODE_REPEAT;
    };
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = s.magFilter == 9728 ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    // 9728 NEAREST and 9729 LINEAR: no mipmaps (Vulkan's way of saying so is a maxLod of a
    // quarter); 9984 to 9987: {NEAREST, LINEAR}_MIPMAP_{NEAREST, LINEAR}; unset: trilinear.
    const int min = s.minFilter;
    info.minFilter = min == 9728 || min == 9984 || min == 9986 ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    info.mipmapMode = min == 9984 || min == 9985 || min == 9728 || min == 9729 ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                                             : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.maxLod = min == 9728 || min == 9729 ? 0.25f : VK_LOD_CLAMP_NONE;
    info.addressModeU = wrap(s.wrapS);
    info.addressModeV = wrap(s.wrapT);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    return info;
}

}  // namespace

AvatarTextures::AvatarTextures(const GpuContext& context, GpuArena& arena, VkDescriptorSetLayout setLayout)
    : context_(context), arena_(arena), setLayout_(setLayout) {
    try {
        VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        info.magFilter = VK_FILTER_LINEAR;
        info.minFilter = VK_FILTER_LINEAR;
        info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        info.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;  // glTF's default wrap
        info.addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
        info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
        info.maxLod = 0.0f;
        vkCheck(vkCreateSampler(context.device(), &info, nullptr, &sampler_), "vkCreateSampler");
        mipmaps_ = mipLevelsOn(context, 2, 2) > 1;
        const std::uint8_t white[4] = {255, 255, 255, 255};
        white_ = upload(arena_, 1, 1, white);
        whitePool_ = makePool(context.device(), 1);
        whiteSet_ = allocateSet(whitePool_, white_, sampler_);
    } catch (...) {
        destroyAll();  // what was made so far
        throw;
    }
}

AvatarTextures::~AvatarTextures() { destroyAll(); }

void AvatarTextures::destroyAll() {
    const VkDevice d = context_.device();
    destroyAvatarTextures();
    if (whitePool_) vkDestroyDescriptorPool(d, whitePool_, nullptr);
    whitePool_ = VK_NULL_HANDLE;
    destroyImage(context_, white_);
    if (sampler_) vkDestroySampler(d, sampler_, nullptr);
    sampler_ = VK_NULL_HANDLE;
}

void AvatarTextures::destroyAvatarTextures() {
    if (avatarPool_) vkDestroyDescriptorPool(context_.device(), avatarPool_, nullptr);  // frees its sets
    avatarPool_ = VK_NULL_HANDLE;
    sets_.clear();
    for (GpuImage& i : images_) destroyImage(context_, i);
    images_.clear();
    for (auto& [key, sampler] : samplers_) vkDestroySampler(context_.device(), sampler, nullptr);
    samplers_.clear();
}

void AvatarTextures::check(const std::vector<AvatarTexture>& textures, const std::vector<TextureBinding>& bindings,
                           const std::string& avatarName) const {
    for (const TextureBinding& b : bindings)
        if (b.image < 0 || size_t(b.image) >= textures.size())
            throw std::invalid_argument("avatar '" + avatarName + "': a material's texture " + std::to_string(b.image) +
                                        " is not one of its " + std::to_string(textures.size()));
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(context_.physicalDevice(), &properties);
    const uint32_t maxSide = properties.limits.maxImageDimension2D;
    for (size_t i = 0; i < textures.size(); ++i) {
        const AvatarTexture& t = textures[i];
        const std::string what = "avatar '" + avatarName + "': texture " + std::to_string(i) + " (" +
                                 std::to_string(t.width) + "x" + std::to_string(t.height) + ")";
        if (t.width <= 0 || t.height <= 0 || t.rgba.size() != size_t(t.width) * size_t(t.height) * 4)
            throw std::invalid_argument(what + " does not hold width x height RGBA pixels");
        if (uint32_t(t.width) > maxSide || uint32_t(t.height) > maxSide)
            throw std::invalid_argument(what + " is larger than this device's textures (" + std::to_string(maxSide) +
                                        " pixels a side)");
    }
}

void AvatarTextures::replace(const std::vector<AvatarTexture>& textures, const std::vector<TextureBinding>& bindings,
                             const std::string& avatarName, GpuArena& arena) {
    check(textures, bindings, avatarName);
    destroyAvatarTextures();
    if (textures.empty() || bindings.empty()) return;
    avatarPool_ = makePool(context_.device(), uint32_t(bindings.size()));
    for (const AvatarTexture& t : textures)
        images_.push_back(upload(arena, uint32_t(t.width), uint32_t(t.height), t.rgba.data()));
    for (const TextureBinding& b : bindings)
        sets_.push_back(allocateSet(avatarPool_, images_[size_t(b.image)], samplerFor(b.sampler)));
}

VkSampler AvatarTextures::samplerFor(const AvatarSampler& s) {
    for (const auto& [key, sampler] : samplers_)
        if (key == s) return sampler;
    const VkSamplerCreateInfo info = samplerInfo(s);
    VkSampler sampler = VK_NULL_HANDLE;
    vkCheck(vkCreateSampler(context_.device(), &info, nullptr, &sampler), "vkCreateSampler");
    samplers_.emplace_back(s, sampler);
    return sampler;
}

namespace {

// Every level down to 1x1 where the format can be blitted with linear filtering, else 1.
uint32_t mipLevels(bool mipmaps, uint32_t width, uint32_t height) {
    uint32_t levels = 1;
    if (mipmaps)
        for (uint32_t side = std::max(width, height); side > 1; side /= 2) ++levels;
    return levels;
}

}  // namespace

uint32_t AvatarTextures::mipLevelsOn(const GpuContext& context, uint32_t width, uint32_t height) {
    VkFormatProperties format;
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kTextureFormat, &format);
    const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    return mipLevels((format.optimalTilingFeatures & blit) == blit, width, height);
}

uint32_t AvatarTextures::mipLevelsFor(uint32_t width, uint32_t height) const {
    return mipLevels(mipmaps_, width, height);
}

VkDescriptorSet AvatarTextures::set(int index) const {
    return index >= 0 && size_t(index) < sets_.size() ? sets_[size_t(index)] : whiteSet_;
}

GpuImage AvatarTextures::upload(GpuArena& arena, uint32_t width, uint32_t height, const std::uint8_t* rgba) {
    const uint32_t levels = mipLevelsFor(width, height);
    GpuImage image = createImage(
        context_, arena, width, height, kTextureFormat,
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | (levels > 1 ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0),
        VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT, levels);
    // The pixels pass through a staging buffer of an arena of its own, freed when this returns
    // (the avatar's arena lives as long as the avatar, and a 4096-pixel texture is 64 MiB).
    GpuArena staging(context_);
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 4;
    GpuBuffer buffer;
    try {
        buffer = createBuffer(context_, staging, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    } catch (...) {
        destroyImage(context_, image);
        throw;
    }
    std::memcpy(buffer.memory.mapped, rgba, bytes);
    try {
        context_.submitAndWait([&](VkCommandBuffer cmd) {
            transition(cmd, image.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                       VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                       levels);
            VkBufferImageCopy copy{};
            copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            copy.imageExtent = {width, height, 1};
            vkCmdCopyBufferToImage(cmd, buffer.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
            // Each level halved from the one before (the sRGB format's blit filters in linear
            // light); each level ready for the shaders once the next is made from it.
            int32_t w = int32_t(width), h = int32_t(height);
            for (uint32_t level = 1; level < levels; ++level) {
                transition(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_PIPELINE_STAGE_TRANSFER_BIT, level - 1);
                VkImageBlit blit{};
                blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
                blit.srcOffsets[1] = {w, h, 1};
                w = std::max(1, w / 2), h = std::max(1, h / 2);
                blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
                blit.dstOffsets[1] = {w, h, 1};
                vkCmdBlitImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
                transition(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_READ_BIT,
                           VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, level - 1);
            }
            transition(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, levels - 1);
        });
    } catch (...) {
        destroyBuffer(context_, buffer);
        destroyImage(context_, image);
        throw;
    }
    destroyBuffer(context_, buffer);
    return image;
}

VkDescriptorSet AvatarTextures::allocateSet(VkDescriptorPool pool, const GpuImage& image, VkSampler sampler) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &setLayout_;
    VkDescriptorSet set = VK_NULL_HANDLE;
    vkCheck(vkAllocateDescriptorSets(context_.device(), &info, &set), "vkAllocateDescriptorSets");
    writeSamplerDescriptor(context_.device(), set, {sampler, image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    return set;
}

}  // namespace fa::render
