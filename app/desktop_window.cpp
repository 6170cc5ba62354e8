#include "desktop_window.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "app_environment.h"
#include "error.h"

namespace fa {

WindowLayout windowLayout(GLFWwindow* window) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    WindowLayout l;
    l.framebuffer = {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
    l.panel = std::min(0.34f * float(l.framebuffer.width), 460.0f);
    l.main = {{int32_t(l.panel), 0},
              {uint32_t(std::max(1.0f, float(l.framebuffer.width) - l.panel)), std::max(l.framebuffer.height, 1u)}};
    return l;
}

VkExtent2D desktopWindowSize() {
    const std::string text = appHook(AppHook::Window);
    if (text.empty()) return {1280, 720};
    const char* v = text.c_str();
    unsigned w = 0, h = 0;
    char extra = 0;
    if (std::sscanf(v, "%ux%u%c", &w, &h, &extra) != 2 || w < 160 || h < 120 || w > 8192 || h > 8192)
        throw InputError(std::string("FITTED_AVATARS_WINDOW: '") + v + "' is not WxH (160x120 to 8192x8192)");
    return {w, h};
}

DesktopWindow::DesktopWindow(VkExtent2D size, const char* title, int views) {
    if (displayAvailable()) glfwStarted_ = glfwInit();
    if (glfwStarted_ && glfwVulkanSupported()) {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window_ = glfwCreateWindow(int(size.width), int(size.height), title, nullptr, nullptr);
    }
    if (!window_) {
        failure_ = "no display to open a window on";
        return;
    }
    auto context = render::GpuContextBuilder()
                       .requestValidation(vulkanValidationRequested())
                       .presentTo(render::windowInstanceExtensions(), render::glfwPresentSupport())
                       .build();
    if (!context) {
        failure_ = "no Vulkan device for the window (" + context.error() + ")";
        return;
    }
    context_ = std::move(context.value());
    for (int i = 0; i < views; ++i) {
        auto renderer = render::Renderer::buildView(*context_);
        if (!renderer) {
            failure_ = "no Vulkan device for the window (" + renderer.error() + ")";
            return;
        }
        renderers_.push_back(std::move(renderer.value()));
    }
    auto target = render::WindowTarget::build(*context_, window_, true);
    if (!target) {
        failure_ = "no Vulkan device for the window (" + target.error() + ")";
        return;
    }
    target_ = std::move(target.value());
}

DesktopWindow::~DesktopWindow() {
    // The target's surface before the window it is on; the window before GLFW ends.
    target_.reset();
    renderers_.clear();
    context_.reset();
    if (window_) glfwDestroyWindow(window_);
    if (glfwStarted_) glfwTerminate();
}

bool DesktopWindow::openElseSay(const char* instead) const {
    if (failure_.empty()) return true;
    std::printf("fitted-avatars: %s; %s\n", failure_.c_str(), instead);
    return false;
}

int DesktopWindow::close(const char* who) {
    target_.reset();
    renderers_.clear();
    if (!context_) return 0;
    const int problems = int(context_->validation().warningsAndErrors());
    if (problems > 0) {
        for (const std::string& m : context_->validation().messages()) std::fprintf(stderr, "%s\n", m.c_str());
        std::fprintf(stderr, "%s: %d Vulkan validation warnings or errors\n", who, problems);
    }
    return problems;
}

}  // namespace fa
