#pragma once
// The renderer's own small allocator (Debian 12 has no Vulkan Memory Allocator): an arena that
// sub-allocates buffers and images from large blocks of device memory, one block list per
// memory type, freed all at once when the arena goes. The renderer allocates its resources
// once, when it is built and when an avatar is set, so nothing is ever freed one by one; an
// arena keeps the number of vkAllocateMemory calls (which drivers cap, often at 4096) small.
//
// Buffers and optimal-tiling images never share a block, so bufferImageGranularity never
// needs to be honoured between neighbours. Host-visible blocks stay mapped.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace fa::render {

class GpuContext;

struct GpuAllocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // host-visible allocations only: already offset
    uint32_t memoryType = 0;
};

enum class MemoryUse {
    DeviceLocal,  // the GPU's own memory (attachments, meshes)
    HostVisible,  // written or read by the CPU: coherent, mapped
};

enum class ResourceKind { Buffer, Image };

class GpuArena {
public:
    explicit GpuArena(const GpuContext& context, VkDeviceSize blockSize = VkDeviceSize(16) << 20);
    ~GpuArena();
    GpuArena(const GpuArena&) = delete;
    GpuArena& operator=(const GpuArena&) = delete;

    // Throws GpuError when no memory type fits or the driver refuses the block.
    GpuAllocation allocate(const VkMemoryRequirements& requirements, MemoryUse use, ResourceKind kind);

    size_t blockCount() const { return blocks_.size(); }

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t memoryType = 0;
        ResourceKind kind = ResourceKind::Buffer;
        VkDeviceSize size = 0, used = 0;
        void* mapped = nullptr;
    };
    uint32_t chooseMemoryType(uint32_t allowedTypes, MemoryUse use) const;

    const GpuContext& context_;
    VkDeviceSize blockSize_;
    VkPhysicalDeviceMemoryProperties properties_{};
    std::vector<Block> blocks_;
};

struct GpuBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    GpuAllocation memory;
};

struct GpuImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    GpuAllocation memory;
};

GpuBuffer createBuffer(const GpuContext& context, GpuArena& arena, VkDeviceSize size, VkBufferUsageFlags usage,
                       MemoryUse use);
void destroyBuffer(const GpuContext& context, GpuBuffer& buffer);

// A 2D single-mip image and its view; aspect from the format.
GpuImage createImage(const GpuContext& context, GpuArena& arena, uint32_t width, uint32_t height, VkFormat format,
                     VkImageUsageFlags usage, VkImageAspectFlags aspect,
                     VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, uint32_t mipLevels = 1);
void destroyImage(const GpuContext& context, GpuImage& image);

}  // namespace fa::render
