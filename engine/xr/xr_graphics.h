#pragma once
// What the OpenXR program asks of a graphics plugin, and nothing more (hello_xr's split: the
// program knows nothing of the graphics API, the plugin nothing of the session logic). The
// Vulkan renderer implements it with XR_KHR_vulkan_enable2 (engine/render/xr_vulkan_plugin.h);
// with no plugin the program runs a headless session (XR_MND_headless) that renders nothing.
#include <openxr/openxr.h>

#include <set>
#include <string>
#include <vector>

namespace fa::xr {

class GraphicsPlugin {
public:
    virtual ~GraphicsPlugin() = default;
    // Instance extensions the plugin needs, e.g. XR_KHR_vulkan_enable2.
    virtual std::vector<std::string> instanceExtensions() const = 0;
    // Extensions the plugin uses where the runtime offers them (XR_KHR_composition_layer_depth);
    // the program enables those offered and tells the plugin which were in instanceCreated.
    virtual std::vector<std::string> optionalInstanceExtensions() const { return {}; }
    virtual void instanceCreated(const std::set<std::string>& enabled) { (void)enabled; }
    // The XrGraphicsBinding* structure for xrCreateSession's next chain; it stays valid
    // until the session is destroyed.
    virtual const void* sessionBinding(XrInstance instance, XrSystemId system) = 0;
    // Renders the frame's views; returns the composition layers for xrEndFrame.
    // The layers point into the plugin and stay valid until the next call.
    virtual std::vector<const XrCompositionLayerBaseHeader*> renderFrame(XrSession session, const XrFrameState& frame,
                                                                         XrSpace stage) = 0;
    // Called before the session is destroyed: the plugin lets go of its swapchains (they
    // belong to the session) and of anything made on their images.
    virtual void releaseSession() = 0;
};

}  // namespace fa::xr
