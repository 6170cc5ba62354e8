#include "xr_headset.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "error.h"
#include "xr_failure.h"

namespace fa {

XrHeadset::XrHeadset(render::XrVulkanPlugin& plugin, bool rendered)
    : program_({.applicationName = "fitted-avatars", .graphics = rendered ? &plugin : nullptr, .debugMessenger = true,
                .log = sayLine,
                .debugLog = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }}) {
    program_.createSession();
    if (!rendered) return;
    const render::GpuContext& gpu = *plugin.context();
    sayLine("Vulkan device (the runtime's choice): " + gpu.deviceName() +
            (gpu.validationEnabled() ? ", with VK_LAYER_KHRONOS_validation" : ""));
}

std::string XrHeadset::openInput(const std::string& needsThem) {
    input_.emplace(program_, sayLine);
    if (!input_->hasTrackers())
        return "the OpenXR runtime '" + program_.runtimeName() + "' offers no XR_HTCX_vive_tracker_interaction, and " +
               needsThem + " the three body trackers (engine/xr/README.md, \"Real runtimes\")";
    program_.onEvent = [this](const XrEventDataBuffer& event) { input_->onEvent(event); };
    source_.emplace(*input_, sayLine);
    return "";
}

void runXrFrames(xr::Program& program, const std::function<void(const XrFrameState&)>& frame) {
    while (program.pollEvents()) {
        if (!program.sessionRunning()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            continue;
        }
        frame(program.beginFrame());
    }
}

int runXrLive(const char* verb, const std::string& needsTrackers, const std::function<std::unique_ptr<XrLive>()>& make) {
    try {
        const std::unique_ptr<XrLive> live = make();
        if (const std::string refused = live->headset().openInput(needsTrackers); !refused.empty())
            return failLine(verb, refused);
        live->prepare();
        runXrFrames(live->headset().program(), [&](const XrFrameState& frame) { live->frame(frame); });
        if (const std::string failed = live->finish(); !failed.empty()) return failLine(verb, failed);
    } catch (const std::runtime_error&) {
        return xrFailureStatus(verb);
    }
    return 0;
}

int xrFailureStatus(const char* verb) {
    try {
        throw;
    } catch (const xr::XrFailure& e) {
        return failLine(verb, xrFailureLine(e));
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        return failLine(verb, e.what());
    }
}

}  // namespace fa
