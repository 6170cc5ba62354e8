#pragma once
// What the two headset verbs (`session --xr`, xr_session.h; `study --xr`, xr_study.h) open and
// run the same way: the OpenXR program and its session, drawn through the renderer's graphics
// plugin or headless; the input with the body trackers both need, and the device source; the
// frame loop; and the exit status of an OpenXR or renderer failure.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "xr_device_source.h"
#include "xr_input.h"
#include "xr_program.h"
#include "xr_vulkan_plugin.h"

namespace fa {

class XrHeadset {
public:
    // The program (its messages on stderr as they come) and its session; drawn (`rendered`),
    // the Vulkan device the runtime chose is said. XrFailure where the runtime fails.
    XrHeadset(render::XrVulkanPlugin& plugin, bool rendered);
    // The input and the device source, the session's events handed to the input. Returns the
    // refusal line where the runtime has no body trackers (naming what `needsThem`), else "".
    std::string openInput(const std::string& needsThem);

    xr::Program& program() { return program_; }
    xr::Input& input() { return *input_; }
    xr::DeviceSource& source() { return *source_; }

private:
    xr::Program program_;
    std::optional<xr::Input> input_;
    std::optional<xr::DeviceSource> source_;
};

// The headset panel's clock (the chooser's dwell, the questionnaire's pointing): seconds
// since the frame before. A frame the runtime did not ask to be drawn (shouldRender false while
// focused: a runtime that throttles) has no panel frame, so it counts in the next one's, and a
// dwell takes as long as on a runtime that draws every frame.
class PanelClock {
public:
    double secondsAt(const XrFrameState& frame) const {
        return last_ ? (frame.predictedDisplayTime - *last_) * 1e-9 : 0.0;
    }
    void frameEnded(const XrFrameState& frame, bool rendered, bool focused) {
        if (!(rendered && !frame.shouldRender && focused)) last_ = frame.predictedDisplayTime;
    }

private:
    std::optional<XrTime> last_;
};

// A headset verb's live part (XrSessionRun, XrStudyRun), as runXrLive runs it.
class XrLive {
public:
    virtual ~XrLive() = default;
    virtual XrHeadset& headset() = 0;
    // What the frame loop needs, once the runtime has given the input.
    virtual void prepare() = 0;
    // One frame begun (runXrFrames): it ends it.
    virtual void frame(const XrFrameState& frame) = 0;
    // After the loop: closes what it wrote; "" or a drawn session's failure line.
    virtual std::string finish() = 0;
};

// Makes the live part, opens its input and runs it to the session's end. 0 where it ran to its
// end; 1 with the line on stderr for `verb` where the runtime lacks the trackers (which
// `needsTrackers` names: XrHeadset::openInput), the live part finished with a failure, or an
// OpenXR or renderer failure ended it (xrFailureStatus; an InputError is thrown on).
int runXrLive(const char* verb, const std::string& needsTrackers, const std::function<std::unique_ptr<XrLive>()>& make);

// Polls the session's events and, for each frame begun while it runs, calls `frame` (which
// ends it); while it does not run (IDLE, waiting for READY) there is nothing to show, so it
// sleeps rather than spin. Returns once the session has ended for good.
void runXrFrames(xr::Program& program, const std::function<void(const XrFrameState&)>& frame);

// Inside a catch: the exit status for the exception in flight, said on stderr for `verb`: an
// XrFailure by its XrResult (xrFailureLine), another runtime_error by its text; an InputError
// (bad input, exit status 2) is thrown on.
int xrFailureStatus(const char* verb);

}  // namespace fa
