#pragma once
// What `session --xr` and `study --xr` share in what they say: each progress line flushed as it
// comes, a failure as one line on stderr, what the OpenXR runtime failing them says (the
// XrResult named and, where no runtime could be loaded, how to give the loader one), and
// whether the Vulkan validation layer is asked for.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app_environment.h"
#include "xr_check.h"
#include "xr_vulkan_plugin.h"

namespace fa {

// One line on stdout, flushed: a test or a person watching sees each step as it passes.
inline void sayLine(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

// "fitted-avatars VERB: LINE" on stderr; the exit status 1.
inline int failLine(const char* verb, const std::string& line) {
    std::fprintf(stderr, "fitted-avatars %s: %s\n", verb, line.c_str());
    return 1;
}

inline std::string xrFailureLine(const xr::XrFailure& e) {
    if (e.result() == XR_ERROR_RUNTIME_UNAVAILABLE || e.result() == XR_ERROR_RUNTIME_FAILURE)
        return std::string(e.what()) +
               " (no OpenXR runtime could be loaded: start one, or set XR_RUNTIME_JSON to a runtime's "
               "manifest, such as the simulator's fitted-avatars-simulator.json beside this program)";
    return e.what();
}

// A drawn session's last lines: the frames drawn for both eyes (and not drawn, from views
// that were not usable), the panel's pictures where it had one; then, where the Vulkan
// validation layer reported anything, the failure line that lists it (empty: none).
inline std::string finishDrawnSession(render::XrVulkanPlugin& plugin, bool panel) {
    std::printf("%d frames rendered for both eyes\n", plugin.framesRendered());
    if (plugin.unusableViews() > 0)
        std::printf("%d frames not drawn: the runtime located the eyes at views that are not usable (not finite "
                    "numbers)\n",
                    plugin.unusableViews());
    if (panel) std::printf("the headset panel's picture drawn %d times\n", plugin.panel()->picturesDrawn());
    const render::GpuContext* context = plugin.context();
    if (!context || context->validation().warningsAndErrors() == 0) return "";
    std::string all;
    for (const std::string& m : context->validation().messages()) all += "\n" + m;
    return std::to_string(context->validation().warningsAndErrors()) + " Vulkan validation warnings or errors:" + all;
}

}  // namespace fa
