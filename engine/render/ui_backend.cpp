#include "ui_backend.h"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include "vk_builders.h"
#include "vk_check.h"

namespace fa::render {
namespace {

// The first failure since the last check: ImGui's callback has no way to stop its caller.
VkResult gUiFailure = VK_SUCCESS;
void onUiResult(VkResult r) {
    if (r != VK_SUCCESS && gUiFailure == VK_SUCCESS) gUiFailure = r;
}

}  // namespace

void checkUiResult(const char* origin) {
    const VkResult r = gUiFailure;
    gUiFailure = VK_SUCCESS;
    vkCheck(r, origin);
}

std::unique_ptr<UiBackend> UiBackend::start(const GpuContext& context, const Setup& setup) {
    std::unique_ptr<UiBackend> b(new UiBackend(context));
    // Combined image samplers: the font texture's, and room for a few more.
    b->pool_ = makeSamplerPool(context.device(), 16, "the window's ImGui");
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physicalDevice();
    info.Device = context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = b->pool_;
    info.Subpass = 0;
    info.MinImageCount = setup.minImageCount;
    info.ImageCount = setup.imageCount;
    info.MSAASamples = setup.samples;
    info.CheckVkResultFn = onUiResult;
    ImGui_ImplVulkan_Init(&info, setup.renderPass);
    b->started_ = true;  // from here the destructor shuts the backend down
    checkUiResult("ImGui_ImplVulkan_Init");
    context.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    checkUiResult("ImGui_ImplVulkan_CreateFontsTexture");
    return b;
}

UiBackend::~UiBackend() {
    if (started_) ImGui_ImplVulkan_Shutdown();
    if (pool_) vkDestroyDescriptorPool(context_.device(), pool_, nullptr);
}

}  // namespace fa::render
