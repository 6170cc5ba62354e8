#include "xr_spectator.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>

#include "app_environment.h"
#include "renderer.h"
#include "stage_scene.h"
#include "window_target.h"

namespace fa {
namespace {

// The spectator's window as it opens (it can be resized): a landscape picture of the mirror,
// small enough that lavapipe draws it beside the eyes without slowing the headset much.
constexpr int kWidth = 640, kHeight = 360;

}  // namespace

SpectatorWindowSystem::SpectatorWindowSystem(bool wanted) {
    if (!wanted) {
        reason_ = "turned off (--no-spectator)";
        return;
    }
    if (!displayAvailable()) {
        reason_ = "no display (DISPLAY and WAYLAND_DISPLAY unset)";
        return;
    }
    initialised_ = glfwInit() == GLFW_TRUE;
    if (!initialised_) {
        reason_ = "GLFW could not be initialised on this display";
        return;
    }
    if (glfwVulkanSupported() != GLFW_TRUE) {
        reason_ = "GLFW finds no Vulkan loader for windows";
        return;
    }
    available_ = true;
}

SpectatorWindowSystem::~SpectatorWindowSystem() {
    if (initialised_) glfwTerminate();
}

std::vector<std::string> SpectatorWindowSystem::instanceExtensions() const { return render::windowInstanceExtensions(); }

render::GpuContextBuilder::PresentSupport SpectatorWindowSystem::presentSupport() const {
    return render::glfwPresentSupport();
}

struct XrSpectator::Parts {
    GLFWwindow* window = nullptr;
    // One renderer per view (a renderer's buffers hold one scene at a time); their own
    // pictures are never drawn, so they are tiny.
    std::unique_ptr<render::Renderer> mirror, top;
    std::unique_ptr<render::WindowTarget> target;
    const render::ScenePanel* panel = nullptr;
    std::unique_ptr<render::PanelPipelines> panelPipelines;  // for the window's render pass
    ~Parts() {
        panelPipelines.reset();
        target.reset();  // the swapchain and the surface before the window
        top.reset();
        mirror.reset();
        if (window) glfwDestroyWindow(window);
    }
};

XrSpectator::XrSpectator(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}

XrSpectator::~XrSpectator() = default;

render::Built<std::unique_ptr<XrSpectator>> XrSpectator::open(const render::GpuContext& context, const Avatar& avatar,
                                                              const render::ScenePanel* panel) {
    using Result = render::Built<std::unique_ptr<XrSpectator>>;
    auto p = std::make_unique<Parts>();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    p->window = glfwCreateWindow(kWidth, kHeight, "fitted-avatars: the headset session (spectator)", nullptr, nullptr);
    if (!p->window) return Result::fail("GLFW could not open a window");
    auto mirror = render::Renderer::buildView(context);
    if (!mirror) return Result::fail(mirror.error());
    auto top = render::Renderer::buildView(context);
    if (!top) return Result::fail(top.error());
    auto target = render::WindowTarget::build(context, p->window, false);
    if (!target) return Result::fail(target.error());
    p->mirror = std::move(mirror.value());
    p->top = std::move(top.value());
    p->target = std::move(target.value());
    p->mirror->setAvatar(avatar);
    p->top->shareAvatar(*p->mirror);  // one upload for both views
    if (panel) {
        try {
            p->panelPipelines = panel->pipelinesFor(p->target->renderPass(), p->target->samples());
        } catch (const render::GpuError& e) {
            return Result::fail(e.what());
        }
        p->panel = panel;
    }
    return Result::ok(std::unique_ptr<XrSpectator>(new XrSpectator(std::move(p))));
}

bool XrSpectator::draw(const LiveStage::Moment& moment, const render::RenderScene& eyes) {
    Parts& p = *parts_;
    glfwPollEvents();
    if (glfwWindowShouldClose(p.window)) return false;
    int w = 0, h = 0;
    glfwGetFramebufferSize(p.window, &w, &h);
    const VkExtent2D fb{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
    if (fb.width == 0 || fb.height == 0) return true;  // minimised: nothing to draw
    const VkRect2D whole{{0, 0}, fb};
    render::Shot mirror = LiveStage::shotOf(moment, render::View::Mirror, double(fb.width) / fb.height);
    render::Shot top = LiveStage::shotOf(moment, render::View::Top, 1.0);
    render::addEyesExtras(eyes, render::View::Mirror, mirror.scene);
    render::addEyesExtras(eyes, render::View::Top, top.scene);
    render::SceneExtras panel;
    if (p.panel) panel = p.panel->extras(*p.panelPipelines, mirror.scene, mirror.camera);
    std::vector<render::WindowTarget::View> views = {{p.mirror.get(), &mirror.scene, mirror.camera, whole, &panel}};
    // The top-view screen in the upper right corner, as in the desktop session.
    const uint32_t side = uint32_t(0.36 * std::min(fb.width, fb.height));
    if (fb.width > side + 24 && fb.height > side + 24)
        views.push_back({p.top.get(), &top.scene, top.camera, {{int32_t(fb.width - side - 12), 12}, {side, side}}});
    if (p.target->drawFrame(views, fb)) ++framesDrawn_;
    return true;
}

void XrSpectator::setAvatar(const Avatar& avatar) {
    parts_->mirror->setAvatar(avatar);
    parts_->top->shareAvatar(*parts_->mirror);
}

}  // namespace fa
