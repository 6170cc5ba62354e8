#pragma once
// The desktop window that `session --desktop` and `study --desktop` draw in, set up one way:
// GLFW's window, the GPU context that presents to it, one renderer per view of the scene (a
// renderer holds one scene at a time) and the window's target. Where any of these cannot be
// had, failure() says why and the caller runs headless instead.
//
// Environment (README):
//   FITTED_AVATARS_WINDOW=WxH   the window's size (default 1280x720)
//   FA_VULKAN_VALIDATION=1      the Khronos validation layer on (close() reports what it found)
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu_context.h"
#include "renderer.h"
#include "window_target.h"

struct GLFWwindow;

namespace fa {

// Whether the environment variable `name` is set to exactly `value`.

// FITTED_AVATARS_WINDOW's size, 1280x720 when unset. Throws InputError for anything but WxH
// within 160x120 to 8192x8192.
VkExtent2D desktopWindowSize();

class DesktopWindow {
public:
    // Opens the window `title`, `size` pixels, with `views` renderers. Their own pictures are
    // never drawn (they draw into the window's target), so they are tiny.
    DesktopWindow(VkExtent2D size, const char* title, int views);
    ~DesktopWindow();
    DesktopWindow(const DesktopWindow&) = delete;
    DesktopWindow& operator=(const DesktopWindow&) = delete;

    // Empty when the window is open; otherwise "no display to open a window on" or "no Vulkan
    // device for the window (REASON)".
    const std::string& failure() const { return failure_; }
    // Whether the window is open; when it is not, says why on stdout, then `instead` (what the
    // program does without it): "fitted-avatars: no display to open a window on; INSTEAD".
    bool openElseSay(const char* instead) const;

    // Only while failure() is empty.
    GLFWwindow* window() const { return window_; }
    render::GpuContext& context() { return *context_; }
    render::Renderer& renderer(int view) { return *renderers_.at(view); }
    render::WindowTarget& target() { return *target_; }

    // Releases the target and the renderers, so that whatever they leave undestroyed is
    // reported now; then prints each validation message to stderr and, when there are any,
    // "WHO: N Vulkan validation warnings or errors". Returns N (0 without a context).
    int close(const char* who);

private:
    bool glfwStarted_ = false;
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<render::GpuContext> context_;
    std::vector<std::unique_ptr<render::Renderer>> renderers_;
    std::unique_ptr<render::WindowTarget> target_;
    std::string failure_;
};

}  // namespace fa
