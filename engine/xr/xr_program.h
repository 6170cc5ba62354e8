#pragma once
// The OpenXR program, hello_xr-style: instance, system, session, the stage space, the frame
// loop and the session's life, with every XrResult checked at its call (xr_check.h). It knows
// nothing of graphics (xr_graphics.h) and nothing of the devices' meaning (xr_input.h reads
// them). Errors are XrFailure, or std::runtime_error where the runtime lacks what is needed.
#include <openxr/openxr.h>

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "xr_graphics.h"

namespace fa::xr {

using XrLog = std::function<void(const std::string&)>;

struct DebugMessengerSink;  // xr_program.cpp

struct ProgramOptions {
    std::string applicationName = "fitted-avatars";
    GraphicsPlugin* graphics = nullptr;  // none: a headless session, which needs XR_MND_headless
    // Install an XR_EXT_debug_utils messenger when the loader offers it, so that what the
    // runtime and the API layers (core validation) report reaches `log` and
    // Program::debugMessages().
    bool debugMessenger = true;
    XrLog log;  // progress and warnings, one line each
    XrLog debugLog;  // the messenger's lines, "OpenXR WARNING id: message"; none: to `log`
};

class Program {
public:
    // Creates the instance and finds the head-mounted system. No runtime: XrFailure naming
    // xrCreateInstance (XR_ERROR_RUNTIME_UNAVAILABLE, XR_ERROR_RUNTIME_FAILURE).
    explicit Program(ProgramOptions options);
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    // The session and its STAGE space. Call once, before the loop.
    void createSession();

    // Handles every queued event. Returns false once the session has ended for good (EXITING,
    // LOSS_PENDING, or the instance is being lost): the loop should stop.
    bool pollEvents();
    bool sessionRunning() const { return running_; }
    XrSessionState sessionState() const { return state_; }
    bool focused() const { return state_ == XR_SESSION_STATE_FOCUSED; }

    // xrWaitFrame then xrBeginFrame; call only while sessionRunning().
    XrFrameState beginFrame();
    // xrEndFrame for the frame beginFrame returned, with the graphics plugin's layers.
    void endFrame(const XrFrameState& frame);
    // Asks the runtime to end the session (xrRequestExitSession); the loop goes on until the
    // runtime has taken it down to EXITING.
    void requestExit();

    XrInstance instance() const { return instance_; }
    XrSystemId system() const { return system_; }
    XrSession session() const { return session_; }
    XrSpace stageSpace() const { return stage_; }
    bool extensionEnabled(const std::string& name) const { return enabled_.count(name) > 0; }
    const std::string& runtimeName() const { return runtimeName_; }

    // Callbacks for events the program does not handle itself (tracker connections, profile
    // changes): set before pollEvents.
    std::function<void(const XrEventDataBuffer&)> onEvent;

    // Every message the debug messenger received, "SEVERITY messageId: message".
    const std::vector<std::string>& debugMessages() const { return *debugMessages_; }
    // The runtime's recommended view sizes, one per eye, for the renderer to come.
    const std::vector<XrViewConfigurationView>& views() const { return views_; }

private:
    void say(const std::string& line) const;
    void handleStateChange(const XrEventDataSessionStateChanged& event);

    ProgramOptions options_;
    XrInstance instance_ = XR_NULL_HANDLE;
    XrSystemId system_ = XR_NULL_SYSTEM_ID;
    XrSession session_ = XR_NULL_HANDLE;
    XrSpace stage_ = XR_NULL_HANDLE;
    XrDebugUtilsMessengerEXT messenger_ = XR_NULL_HANDLE;
    std::set<std::string> enabled_;
    std::string runtimeName_;
    XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
    bool running_ = false;
    bool exitRequested_ = false;
    std::unique_ptr<std::vector<std::string>> debugMessages_ = std::make_unique<std::vector<std::string>>();
    std::unique_ptr<DebugMessengerSink> sink_;  // the messenger's user data
    std::vector<XrViewConfigurationView> views_;
};

}  // namespace fa::xr
