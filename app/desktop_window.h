#pragma once
// The desktop window that `session --desktop` and `study --desktop` draw in, set up one way:
// GLFW's window, the GPU context that presents to it, one renderer per view of the scene (a
// renderer holds one scene at a time) and the window's target. Where any of these cannot be
// had, failure() says why and the caller runs headless instead.
//
// Environment (README):
//   FITTED_AVATARS_WINDOW=WxH   the window's size (default 1280x720)
//   FA_VULKAN_VALIDATION=1      the Khronos validation layer on (close() reports what it found)
#include <chrono>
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

// What the session's and the study's window loops share each frame (desktop_session.cpp,
// desktop_study.cpp).
//
// The simulated user's clock: the wall clock since the first frame, or at the tests' fast pace
// (FITTED_AVATARS_SIM_PACE=fast) kFastPaceSecondsPerFrame a frame, however long it took.
constexpr double kFastPaceSecondsPerFrame = 0.2;
class WindowClock {
public:
    explicit WindowClock(bool fast) : fast_(fast), start_(std::chrono::steady_clock::now()) {}
    // This frame's time, seconds; call once a frame.
    double next() {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        return fast_ ? kFastPaceSecondsPerFrame * double(frames_++) : wall;
    }

private:
    bool fast_;
    std::chrono::steady_clock::time_point start_;
    long frames_ = 0;
};

// One frame's layout: the framebuffer now (zero when minimised), the side panel along the left
// (a third of the width, at most 460 pixels) and the main view right of it.
struct WindowLayout {
    VkExtent2D framebuffer{};
    float panel = 0;
    VkRect2D main{};
};
WindowLayout windowLayout(GLFWwindow* window);

}  // namespace fa
