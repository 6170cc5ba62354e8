#include "gpu_memory.h"

#include <string>

#include "gpu_context.h"

namespace fa::render {
namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return alignment ? (value + alignment - 1) / alignment * alignment : value;
}

VkMemoryPropertyFlags requiredFlags(MemoryUse use) {
    return use == MemoryUse::HostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                         : VkMemoryPropertyFlags(0);
}

// Memory for a buffer or an image from the arena, bound to it (vkGet*MemoryRequirements, then
// vkBind*Memory). On a throw the caller destroys the resource; the arena keeps its block.
template <typename Resource, typename Requirements, typename Bind>
GpuAllocation bindMemory(VkDevice device, GpuArena& arena, Resource resource, MemoryUse use, ResourceKind kind,
                         Requirements requirementsOf, Bind bind, const char* bindName) {
    VkMemoryRequirements req;
    requirementsOf(device, resource, &req);
    const GpuAllocation memory = arena.allocate(req, use, kind);
    vkCheck(bind(device, resource, memory.memory, memory.offset), bindName);
    return memory;
}

// Runs `finish` on a resource just created, destroying it again if `finish` throws: no
// half-made resource is left behind.
template <typename Resource, typename Finish>
void finishOrDestroy(const GpuContext& context, Resource& resource, void (*destroy)(const GpuContext&, Resource&),
                     Finish finish) {
    try {
        finish();
    } catch (...) {
        destroy(context, resource);
        throw;
    }
}

}  // namespace

GpuArena::GpuArena(const GpuContext& context, VkDeviceSize blockSize) : context_(context), blockSize_(blockSize) {
    vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &properties_);
}

GpuArena::~GpuArena() {
    for (Block& b : blocks_) {
        if (b.mapped) vkUnmapMemory(context_.device(), b.memory);
        vkFreeMemory(context_.device(), b.memory, nullptr);
    }
}

uint32_t GpuArena::chooseMemoryType(uint32_t allowedTypes, MemoryUse use) const {
    const VkMemoryPropertyFlags required = requiredFlags(use);
    // Device-local is preferred for the GPU's own data; for host-visible data too where a
    // type is both (resizable BAR, integrated GPUs, lavapipe), else plain host memory.
    int fallback = -1;
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
        if (!(allowedTypes & (1u << i))) continue;
        const VkMemoryPropertyFlags flags = properties_.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if (flags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) return i;
        if (fallback < 0) fallback = static_cast<int>(i);
    }
    if (fallback < 0)
        throw GpuError(std::string("no memory type for a ") +
                       (use == MemoryUse::HostVisible ? "host-visible" : "device") + " allocation");
    return static_cast<uint32_t>(fallback);
}

GpuAllocation GpuArena::allocate(const VkMemoryRequirements& req, MemoryUse use, ResourceKind kind) {
    const uint32_t type = chooseMemoryType(req.memoryTypeBits, use);
    for (Block& b : blocks_) {
        if (b.memoryType != type || b.kind != kind) continue;
        const VkDeviceSize offset = alignUp(b.used, req.alignment);
        if (offset + req.size > b.size) continue;
        b.used = offset + req.size;
        return {b.memory, offset, req.size, b.mapped ? static_cast<char*>(b.mapped) + offset : nullptr, type};
    }
    Block b;
    b.memoryType = type;
    b.kind = kind;
    b.size = req.size > blockSize_ ? req.size : blockSize_;  // a large resource gets a block of its own
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = b.size;
    info.memoryTypeIndex = type;
    vkCheck(vkAllocateMemory(context_.device(), &info, nullptr, &b.memory), "vkAllocateMemory");
    if (use == MemoryUse::HostVisible) {
        const VkResult mapped = vkMapMemory(context_.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
        if (mapped != VK_SUCCESS) {
            vkFreeMemory(context_.device(), b.memory, nullptr);
            vkCheck(mapped, "vkMapMemory");
        }
    }
    b.used = req.size;
    blocks_.push_back(b);
    return {b.memory, 0, req.size, b.mapped, type};
}

GpuBuffer createBuffer(const GpuContext& context, GpuArena& arena, VkDeviceSize size, VkBufferUsageFlags usage,
                       MemoryUse use) {
    GpuBuffer out;
    out.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    vkCheck(vkCreateBuffer(context.device(), &info, nullptr, &out.buffer), "vkCreateBuffer");
    finishOrDestroy(context, out, destroyBuffer, [&] {
        out.memory = bindMemory(context.device(), arena, out.buffer, use, ResourceKind::Buffer,
                                vkGetBufferMemoryRequirements, vkBindBufferMemory, "vkBindBufferMemory");
    });
    return out;
}

void destroyBuffer(const GpuContext& context, GpuBuffer& buffer) {
    if (buffer.buffer) vkDestroyBuffer(context.device(), buffer.buffer, nullptr);
    buffer = {};
}

GpuImage createImage(const GpuContext& context, GpuArena& arena, uint32_t width, uint32_t height, VkFormat format,
                     VkImageUsageFlags usage, VkImageAspectFlags aspect, VkSampleCountFlagBits samples,
                     uint32_t mipLevels) {
    GpuImage out;
    out.format = format;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = mipLevels;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    vkCheck(vkCreateImage(context.device(), &info, nullptr, &out.image), "vkCreateImage");
    finishOrDestroy(context, out, destroyImage, [&] {
        out.memory = bindMemory(context.device(), arena, out.image, MemoryUse::DeviceLocal, ResourceKind::Image,
                                vkGetImageMemoryRequirements, vkBindImageMemory, "vkBindImageMemory");
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = out.image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format;
        view.subresourceRange = {aspect, 0, mipLevels, 0, 1};
        vkCheck(vkCreateImageView(context.device(), &view, nullptr, &out.view), "vkCreateImageView");
    });
    return out;
}

void destroyImage(const GpuContext& context, GpuImage& image) {
    if (image.view) vkDestroyImageView(context.device(), image.view, nullptr);
    if (image.image) vkDestroyImage(context.device(), image.image, nullptr);
    image = {};
}

}  // namespace fa::render
