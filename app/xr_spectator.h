#pragma once
// The desktop window as a spectator view while `session --xr` runs in the headset (issue 6):
// the mirror as the user sees it and, in a corner, the top-view screen with the avatar and the
// devices (as the desktop session shows them), drawn on the runtime's own Vulkan device; with
// what the eyes' scene adds to the stage (issue 7): the exercises' props in both views, the
// headset's panel (its picture, and its reflection in the glass) and the pointers' rays in the
// mirror view (the top view sees the upright panel edge on, so it is left out there). The
// plugin asks the runtime for the window's surface and swapchain extensions when it has it
// create that device (xrCreateVulkanInstanceKHR, xrCreateVulkanDeviceKHR), which is why the
// window system is set up before the session. Only where a display exists; `--no-spectator`
// turns it off; closing the window leaves the headset session running.
#include <memory>
#include <string>
#include <vector>

#include "avatar.h"
#include "gpu_context.h"
#include "scene.h"
#include "scene_panel.h"
#include "vk_check.h"
#include "xr_session_scene.h"

namespace fa {

// GLFW for the spectator: initialised where there is a display and a Vulkan-capable GLFW,
// terminated on destruction (after every window). Not available: reason() says why.
class SpectatorWindowSystem {
public:
    explicit SpectatorWindowSystem(bool wanted);
    ~SpectatorWindowSystem();
    SpectatorWindowSystem(const SpectatorWindowSystem&) = delete;
    SpectatorWindowSystem& operator=(const SpectatorWindowSystem&) = delete;

    bool available() const { return available_; }
    const std::string& reason() const { return reason_; }
    // For GpuContextBuilder::presentTo (through the plugin); only when available().
    std::vector<std::string> instanceExtensions() const;
    render::GpuContextBuilder::PresentSupport presentSupport() const;

private:
    bool initialised_ = false, available_ = false;
    std::string reason_;
};

class XrSpectator {
public:
    // The window and its two views' renderers on `context`, which must have been built with
    // the window system's presentTo; `panel`: the headset's (the graphics plugin's, on the same
    // context), drawn in the mirror view; null for none. Fails with the reason (no window, no
    // swapchain).
    static render::Built<std::unique_ptr<XrSpectator>> open(const render::GpuContext& context, const Avatar& avatar,
                                                            const render::ScenePanel* panel);
    ~XrSpectator();
    XrSpectator(const XrSpectator&) = delete;
    XrSpectator& operator=(const XrSpectator&) = delete;

    // One frame of both views of the stage's moment, with the eyes' scene's props and panel
    // (stage_scene.h's addEyesExtras; the panel's picture as the eyes' frame last drew it). False once the
    // user closed the window (nothing is drawn then). Throws GpuError.
    bool draw(const LiveStage::Moment& moment, const render::RenderScene& eyes);
    int framesDrawn() const { return framesDrawn_; }
    // Both views skin `avatar` from the next frame on (the headset chooser's); it must outlive
    // the window. Throws as Renderer::setAvatar does.
    void setAvatar(const Avatar& avatar);

private:
    struct Parts;
    explicit XrSpectator(std::unique_ptr<Parts> parts);
    std::unique_ptr<Parts> parts_;
    int framesDrawn_ = 0;
};

}  // namespace fa
