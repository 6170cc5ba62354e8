#pragma once
// Dear ImGui's Vulkan backend (1.86's API) set up to draw in a render pass of ours: the window
// target and the full-frame benchmark draw their panels with the same set-up. The backend
// reports Vulkan failures through a callback it cannot throw through: they are kept here and
// thrown by checkUiResult after the ImGui call returns.
#include <memory>

#include "gpu_context.h"

namespace fa::render {

class UiBackend {
public:
    struct Setup {
        VkRenderPass renderPass = VK_NULL_HANDLE;  // ImGui draws in its subpass 0
        VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // that subpass's
        uint32_t minImageCount = 2, imageCount = 2;  // its vertex buffers cycle over these
    };
    // ImGui's context must exist (and outlive this). Makes the descriptor pool the backend
    // draws from, initialises the backend and uploads the font texture. Throws GpuError naming
    // the call that failed, with nothing of its own left behind.
    static std::unique_ptr<UiBackend> start(const GpuContext& context, const Setup& setup);
    // Shuts the backend down and frees its pool; the device must be idle.
    ~UiBackend();
    UiBackend(const UiBackend&) = delete;
    UiBackend& operator=(const UiBackend&) = delete;

private:
    explicit UiBackend(const GpuContext& context) : context_(context) {}
    const GpuContext& context_;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    bool started_ = false;
};

// Throws GpuError, with `origin` (the ImGui call just made), when the backend reported a Vulkan
// failure since the last check; clears it.
void checkUiResult(const char* origin);

}  // namespace fa::render
