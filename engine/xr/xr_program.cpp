#include "xr_program.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "xr_check.h"

namespace fa::xr {

// Where the debug messenger's callback writes; it outlives every messenger, being freed with
// the program after xrDestroyInstance.
struct DebugMessengerSink {
    std::vector<std::string>* messages = nullptr;
    const XrLog* log = nullptr;
};

namespace {

std::set<std::string> offeredExtensions() {
    uint32_t count = 0;
    check(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), "xrEnumerateInstanceExtensionProperties");
    std::vector<XrExtensionProperties> props(count, {XR_TYPE_EXTENSION_PROPERTIES});
    check(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, props.data()),
          "xrEnumerateInstanceExtensionProperties");
    std::set<std::string> names;
    for (uint32_t i = 0; i < count; ++i) names.insert(props[i].extensionName);
    return names;
}

const char* severityName(XrDebugUtilsMessageSeverityFlagsEXT severity) {
    if (severity & XR_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) return "ERROR";
    if (severity & XR_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return "WARNING";
    if (severity & XR_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT) return "INFO";
    return "VERBOSE";
}


// Warnings and errors only: the loader says at INFO which runtime and layers it loaded, which
// is normal; anything the validation layer or the runtime complains of is WARNING or ERROR.
XrBool32 XRAPI_CALL onDebugMessage(XrDebugUtilsMessageSeverityFlagsEXT severity, XrDebugUtilsMessageTypeFlagsEXT,
                                   const XrDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    const auto* sink = static_cast<const DebugMessengerSink*>(user);
    std::string line = std::string(severityName(severity)) + " " + (data->messageId ? data->messageId : "") + ": " +
                       (data->message ? data->message : "");
    if (data->functionName) line += std::string(" (") + data->functionName + ")";
    sink->messages->push_back(line);
    if (*sink->log) (*sink->log)("OpenXR " + line);
    return XR_FALSE;
}

XrDebugUtilsMessengerCreateInfoEXT messengerInfo(DebugMessengerSink* sink) {
    XrDebugUtilsMessengerCreateInfoEXT info{XR_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverities = XR_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | XR_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageTypes = XR_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | XR_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                        XR_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT |
                        XR_DEBUG_UTILS_MESSAGE_TYPE_CONFORMANCE_BIT_EXT;
    info.userCallback = &onDebugMessage;
    info.userData = sink;
    return info;
}

}  // namespace

Program::Program(ProgramOptions options) : options_(std::move(options)) {
    const std::set<std::string> offered = offeredExtensions();
    std::vector<std::string> wanted;
    if (options_.graphics) {
        for (const std::string& e : options_.graphics->instanceExtensions()) {
            if (!offered.count(e)) throw std::runtime_error("the OpenXR runtime does not offer " + e);
            wanted.push_back(e);
        }
        for (const std::string& e : options_.graphics->optionalInstanceExtensions())
            if (offered.count(e)) wanted.push_back(e);
    } else {
        if (!offered.count(XR_MND_HEADLESS_EXTENSION_NAME))
            throw std::runtime_error("the OpenXR runtime does not offer XR_MND_headless, so it cannot run a session "
                                     "without graphics");
        wanted.push_back(XR_MND_HEADLESS_EXTENSION_NAME);
    }
    if (offered.count(XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME))
        wanted.push_back(XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME);
    const bool messenger = options_.debugMessenger && offered.count(XR_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (messenger) wanted.push_back(XR_EXT_DEBUG_UTILS_EXTENSION_NAME);
    std::vector<const char*> names;
    for (const std::string& e : wanted) names.push_back(e.c_str());

    sink_ = std::make_unique<DebugMessengerSink>();
    sink_->messages = debugMessages_.get();
    sink_->log = options_.debugLog ? &options_.debugLog : &options_.log;
    XrDebugUtilsMessengerCreateInfoEXT createMessenger = messengerInfo(sink_.get());

    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    // Messages during xrCreateInstance and xrDestroyInstance reach the chained messenger.
    info.next = messenger ? &createMessenger : nullptr;
    std::snprintf(info.applicationInfo.applicationName, sizeof info.applicationInfo.applicationName, "%s",
                  options_.applicationName.c_str());
    info.applicationInfo.applicationVersion = 1;
    std::snprintf(info.applicationInfo.engineName, sizeof info.applicationInfo.engineName, "fitted-avatars");
    info.applicationInfo.engineVersion = 1;
    info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
    info.enabledExtensionCount = static_cast<uint32_t>(names.size());
    info.enabledExtensionNames = names.data();
    check(xrCreateInstance(&info, &instance_), "xrCreateInstance");
    enabled_.insert(wanted.begin(), wanted.end());
    if (options_.graphics) options_.graphics->instanceCreated(enabled_);

    if (messenger) {
        PFN_xrCreateDebugUtilsMessengerEXT create = nullptr;
        check(xrGetInstanceProcAddr(instance_, "xrCreateDebugUtilsMessengerEXT",
                                    reinterpret_cast<PFN_xrVoidFunction*>(&create)),
              "xrGetInstanceProcAddr(xrCreateDebugUtilsMessengerEXT)");
        check(create(instance_, &createMessenger, &messenger_), "xrCreateDebugUtilsMessengerEXT");
    }

    XrInstanceProperties props{XR_TYPE_INSTANCE_PROPERTIES};
    check(xrGetInstanceProperties(instance_, &props), "xrGetInstanceProperties");
    runtimeName_ = props.runtimeName;
    say("OpenXR runtime: " + runtimeName_ + " " + std::to_string(XR_VERSION_MAJOR(props.runtimeVersion)) + "." +
        std::to_string(XR_VERSION_MINOR(props.runtimeVersion)) + "." +
        std::to_string(XR_VERSION_PATCH(props.runtimeVersion)));

    XrSystemGetInfo systemInfo{XR_TYPE_SYSTEM_GET_INFO};
    systemInfo.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    check(xrGetSystem(instance_, &systemInfo, &system_), "xrGetSystem");
    XrSystemProperties systemProps{XR_TYPE_SYSTEM_PROPERTIES};
    check(xrGetSystemProperties(instance_, system_, &systemProps), "xrGetSystemProperties");
    say(std::string("OpenXR system: ") + systemProps.systemName);

    uint32_t count = 0;
    check(xrEnumerateViewConfigurations(instance_, system_, 0, &count, nullptr), "xrEnumerateViewConfigurations");
    std::vector<XrViewConfigurationType> types(count);
    check(xrEnumerateViewConfigurations(instance_, system_, count, &count, types.data()),
          "xrEnumerateViewConfigurations");
    bool stereo = false;
    for (XrViewConfigurationType t : types) stereo = stereo || t == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    if (!stereo) throw std::runtime_error("the OpenXR system has no stereo view configuration");
    check(xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &count,
                                            nullptr),
          "xrEnumerateViewConfigurationViews");
    views_.assign(count, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
    check(xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, count,
                                            &count, views_.data()),
          "xrEnumerateViewConfigurationViews");
}

Program::~Program() {
    // Destruction cannot throw; a failure is said and the teardown goes on.
    auto quiet = [this](XrResult r, const char* origin) {
        if (XR_FAILED(r)) say("XrResult failure [" + resultName(r) + "] Origin: " + origin);
    };
    if (session_ != XR_NULL_HANDLE && options_.graphics) {
        try {
            options_.graphics->releaseSession();
        } catch (const std::exception& e) {
            say(std::string("releasing the graphics plugin's swapchains: ") + e.what());
        }
    }
    if (stage_ != XR_NULL_HANDLE) quiet(xrDestroySpace(stage_), "xrDestroySpace");
    if (session_ != XR_NULL_HANDLE) quiet(xrDestroySession(session_), "xrDestroySession");
    if (messenger_ != XR_NULL_HANDLE) {
        PFN_xrDestroyDebugUtilsMessengerEXT destroy = nullptr;
        quiet(xrGetInstanceProcAddr(instance_, "xrDestroyDebugUtilsMessengerEXT",
                                    reinterpret_cast<PFN_xrVoidFunction*>(&destroy)),
              "xrGetInstanceProcAddr(xrDestroyDebugUtilsMessengerEXT)");
        if (destroy) quiet(destroy(messenger_), "xrDestroyDebugUtilsMessengerEXT");
    }
    if (instance_ != XR_NULL_HANDLE) quiet(xrDestroyInstance(instance_), "xrDestroyInstance");
}

void Program::say(const std::string& line) const {
    if (options_.log) options_.log(line);
}

void Program::createSession() {
    XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
    info.systemId = system_;
    if (options_.graphics) {
        // xrGetVulkanGraphicsRequirements2KHR and the like are the plugin's to call here.
        info.next = options_.graphics->sessionBinding(instance_, system_);
    }
    check(xrCreateSession(instance_, &info, &session_), "xrCreateSession");

    uint32_t count = 0;
    check(xrEnumerateReferenceSpaces(session_, 0, &count, nullptr), "xrEnumerateReferenceSpaces");
    std::vector<XrReferenceSpaceType> spaces(count);
    check(xrEnumerateReferenceSpaces(session_, count, &count, spaces.data()), "xrEnumerateReferenceSpaces");
    bool haveStage = false;
    for (XrReferenceSpaceType t : spaces) haveStage = haveStage || t == XR_REFERENCE_SPACE_TYPE_STAGE;
    // Calibration measures heights above the floor (recording-v1.md: the floor at y = 0).
    if (!haveStage)
        throw std::runtime_error("the OpenXR runtime offers no STAGE space: set up the play area (room setup) "
                                 "so that the floor is known");
    XrReferenceSpaceCreateInfo stage{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    stage.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
    stage.poseInReferenceSpace.orientation.w = 1;
    check(xrCreateReferenceSpace(session_, &stage, &stage_), "xrCreateReferenceSpace(STAGE)");
}

bool Program::pollEvents() {
    bool goOn = true;
    for (;;) {
        XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
        if (check(xrPollEvent(instance_, &event), "xrPollEvent") == XR_EVENT_UNAVAILABLE) break;
        switch (event.type) {
            case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
                const auto& changed = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
                handleStateChange(changed);
                if (changed.state == XR_SESSION_STATE_EXITING || changed.state == XR_SESSION_STATE_LOSS_PENDING)
                    goOn = false;
                break;
            }
            case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING:
                say("the OpenXR runtime is going away (instance loss pending)");
                goOn = false;
                break;
            case XR_TYPE_EVENT_DATA_EVENTS_LOST:
                say("the OpenXR runtime dropped events (its queue overflowed)");
                break;
            default:
                if (onEvent) onEvent(event);
        }
    }
    return goOn;
}

void Program::handleStateChange(const XrEventDataSessionStateChanged& event) {
    state_ = event.state;
    switch (event.state) {
        case XR_SESSION_STATE_READY: {
            XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
            begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
            check(xrBeginSession(session_, &begin), "xrBeginSession");
            running_ = true;
            break;
        }
        case XR_SESSION_STATE_STOPPING:
            // The runtime ends the session (the user took the headset off, the recording is over,
            // or we asked): end it here, and EXITING follows.
            check(xrEndSession(session_), "xrEndSession");
            running_ = false;
            break;
        default: break;
    }
}

XrFrameState Program::beginFrame() {
    XrFrameWaitInfo wait{XR_TYPE_FRAME_WAIT_INFO};
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    check(xrWaitFrame(session_, &wait, &frame), "xrWaitFrame");
    XrFrameBeginInfo begin{XR_TYPE_FRAME_BEGIN_INFO};
    check(xrBeginFrame(session_, &begin), "xrBeginFrame");  // XR_FRAME_DISCARDED is a success
    return frame;
}

void Program::endFrame(const XrFrameState& frame) {
    std::vector<const XrCompositionLayerBaseHeader*> layers;
    if (options_.graphics && frame.shouldRender) layers = options_.graphics->renderFrame(session_, frame, stage_);
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = frame.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    end.layerCount = static_cast<uint32_t>(layers.size());
    end.layers = layers.empty() ? nullptr : layers.data();
    check(xrEndFrame(session_, &end), "xrEndFrame");
}

void Program::requestExit() {
    if (exitRequested_ || !running_) return;
    exitRequested_ = true;
    check(xrRequestExitSession(session_), "xrRequestExitSession");
}

}  // namespace fa::xr
