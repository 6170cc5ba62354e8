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

// What differs between making a buffer and making an image: which member holds the handle, the
// calls that create one, ask what memory it needs, bind that memory and destroy it, and the
// calls' names for the error message.
template <typename Resource, typename Handle, typename CreateInfo>
struct ResourceCalls {
    ResourceKind kind;
    Handle Resource::*handle;
    VkResult(VKAPI_PTR* create)(VkDevice, const CreateInfo*, const VkAllocationCallbacks*, Handle*);
    void(VKAPI_PTR* requirements)(VkDevice, Handle, VkMemoryRequirements*);
    VkResult(VKAPI_PTR* bind)(VkDevice, Handle, VkDeviceMemory, VkDeviceSize);
    void (*destroy)(const GpuContext&, Resource&);
    const char* createName;
    const char* bindName;
};

const ResourceCalls<GpuBuffer, VkBuffer, VkBufferCreateInfo> kBufferCalls{
    ResourceKind::Buffer, &GpuBuffer::buffer, vkCreateBuffer, vkGetBufferMemoryRequirements, vkBindBufferMemory,
    destroyBuffer, "vkCreateBuffer", "vkBindBufferMemory"};
const ResourceCalls<GpuImage, VkImage, VkImageCreateInfo> kImageCalls{
    ResourceKind::Image, &GpuImage::image, vkCreateImage, vkGetImageMemoryRequirements, vkBindImageMemory,
    destroyImage, "vkCreateImage", "vkBindImageMemory"};

// `out` with its buffer or image created from `info`, memory from the arena bound to it, and
// `finish(out)` run (an image's view). If binding or `finish` throws, what was made is destroyed
// again: no half-made resource is left behind (the arena keeps its block for the next one).
template <typename Resource, typename Handle, typename CreateInfo, typename Finish>
Resource createBound(const GpuContext& context, GpuArena& arena,
                     const ResourceCalls<Resource, Handle, CreateInfo>& calls, const CreateInfo& info,
                     MemoryUse use, Resource out, Finish finish) {
    Handle& handle = out.*calls.handle;
    vkCheck(calls.create(context.device(), &info, nullptr, &handle), calls.createName);
    try {
        VkMemoryRequirements req;
        calls.requirements(context.device(), handle, &req);
        out.memory = arena.allocate(req, use, calls.kind);
        vkCheck(calls.bind(context.device(), handle, out.memory.memory, out.memory.offset), calls.bindName);
        finish(out);
    } catch (...) {
        calls.destroy(context, out);
        throw;
    }
    return out;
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
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    return createBound(context, arena, kBufferCalls, info, use, GpuBuffer{.size = size}, [](GpuBuffer&) {});
}

void destroyBuffer(const GpuContext& context, GpuBuffer& buffer) {
    if (buffer.buffer) vkDestroyBuffer(context.device(), buffer.buffer, nullptr);
    buffer = {};
}

GpuImage createImage(const GpuContext& context, GpuArena& arena, uint32_t width, uint32_t height, VkFormat format,
                     VkImageUsageFlags usage, VkImageAspectFlags aspect, VkSampleCountFlagBits samples,
                     uint32_t mipLevels) {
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
    const auto createView = [&](GpuImage& image) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image.image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format;
        view.subresourceRange = {aspect, 0, mipLevels, 0, 1};
        vkCheck(vkCreateImageView(context.device(), &view, nullptr, &image.view), "vkCreateImageView");
    };
    return createBound(context, arena, kImageCalls, info, MemoryUse::DeviceLocal, GpuImage{.format = format},
                       createView);
}

void destroyImage(const GpuContext& context, GpuImage& image) {
    if (image.view) vkDestroyImageView(context.device(), image.view, nullptr);
    if (image.image) vkDestroyImage(context.device(), image.image, nullptr);
    image = {};
}

}  // namespace fa::render
