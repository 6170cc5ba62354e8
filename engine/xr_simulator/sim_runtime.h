#pragma once
// The simulator runtime's objects behind the OpenXR handles, and the one lock every entry
// point takes. A handle is the address of its object; the registries turn a handle the
// runtime never gave out (or already destroyed) into XR_ERROR_HANDLE_INVALID.
#include <openxr/openxr.h>
// XR_KHR_vulkan_enable2's structures (openxr_platform.h) need Vulkan's types first.
#include <vulkan/vulkan.h>
#define XR_USE_GRAPHICS_API_VULKAN
#include <openxr/openxr_platform.h>

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "pose.h"
#include "sim_playback.h"

namespace fa::xrsim {

constexpr std::int64_t kFramePeriodNs = 11'111'111;  // 90 Hz, the display the simulator pretends to have
constexpr XrSystemId kSystemId = 1;

enum class Pacing { RealTime, Fast, Irregular };

// What a binding path's component feeds an action with.
enum class InputSource { GripPose, AimPose, Trigger, Other };

struct Binding {
    UserPath role;
    InputSource source;
    XrPath path = XR_NULL_PATH;     // the suggested binding, ".../input/trigger/value"
    XrPath profile = XR_NULL_PATH;  // the interaction profile it was suggested for
};

struct ActionSet;
struct Session;

struct Action {
    ActionSet* set = nullptr;
    std::string name;
    XrActionType type = XR_ACTION_TYPE_BOOLEAN_INPUT;
    std::vector<XrPath> subactionPaths;
};

struct ActionSet {
    struct Instance* instance = nullptr;
    std::string name;
    std::vector<Action*> actions;
    bool attached = false;
};

struct Instance {
    bool headlessEnabled = false;
    bool trackersEnabled = false;
    bool vulkanEnabled = false;   // XR_KHR_vulkan_enable2
    bool vulkan1Enabled = false;  // XR_KHR_vulkan_enable: the application makes its own objects
    bool depthEnabled = false;  // XR_KHR_composition_layer_depth
    // XR_KHR_vulkan_enable2 (sim_vulkan.cpp): a session may only be made with Vulkan objects
    // the runtime created for the application, after the requirements were asked for.
    bool vulkanRequirementsQueried = false;
    std::vector<VkInstance> vulkanInstances;
    std::vector<std::pair<VkInstance, VkPhysicalDevice>> vulkanPhysicalDevices;  // as handed out (either extension)
    std::vector<std::pair<VkPhysicalDevice, VkDevice>> vulkanDevices;
    // FITTED_AVATARS_SIM_FRAMES=DIR: every framesEvery-th playback frame's eye images as PNG.
    std::string framesDir;
    int framesEvery = 90;
    // FITTED_AVATARS_SIM_RENDER_EVERY=N: xrWaitFrame's shouldRender only on every N-th frame, as
    // a runtime that throttles an application's rendering says; the frames between end with no
    // layer.
    int renderEvery = 1;
    Pacing pacing = Pacing::RealTime;
    uint32_t viewWidth = 320, viewHeight = 360;  // FITTED_AVATARS_SIM_VIEW=WxH, read at xrCreateInstance
    std::string onlyHandProfile;  // FITTED_AVATARS_SIM_CONTROLLER: the one the hands can have; "" any
    bool noStage = false;         // FITTED_AVATARS_SIM_SPACES=local: VIEW and LOCAL only
    bool formatsReversed = false; // FITTED_AVATARS_SIM_FORMATS=reversed: the swapchain formats' order turned round
    std::vector<std::string> paths{""};        // XrPath n is paths[n]; 0 is XR_NULL_PATH
    std::map<std::string, XrPath> pathIds;
    std::deque<XrEventDataBuffer> events;
    // The application's suggestions, interaction profile -> (action, binding path).
    std::map<XrPath, std::vector<XrActionSuggestedBinding>> suggested;
    std::vector<ActionSet*> actionSets;
    Session* session = nullptr;  // at most one at a time
    std::shared_ptr<const Playback> playback;
    // Stable storage for XrEventDataViveTrackerConnectedHTCX::paths.
    std::array<XrViveTrackerPathsHTCX, 3> trackerPaths{};

    XrPath path(const std::string& text);  // interns without checking the format
    void queue(const void* event, size_t size);
};

struct ActionValue {
    bool boolean = false;
    float number = 0;
    bool active = false;
    bool changed = false;
    XrTime lastChange = 0;
};

struct Session {
    Instance* instance = nullptr;
    XrSessionState state = XR_SESSION_STATE_UNKNOWN;
    bool running = false;
    bool exitRequested = false;
    std::vector<ActionSet*> attachedSets;
    XrPath handProfile = XR_NULL_PATH;
    XrPath trackerProfile = XR_NULL_PATH;
    // Per action, its bindings in the chosen profiles.
    std::map<const Action*, std::vector<Binding>> bindings;
    // Per action and subaction path (XR_NULL_PATH: all of them), the state of the last sync.
    std::map<std::pair<const Action*, XrPath>, ActionValue> values;
    std::int64_t epochNs = 0;   // XrTime of the recording's first frame
    int nextFrame = 0;          // fast pacing: the frame the next xrWaitFrame hands out
    int waits = 0;              // irregular pacing: xrWaitFrame calls so far
    std::int64_t framesWaited = 0;  // every pacing: xrWaitFrame calls so far (renderEvery)
    size_t reconnectsAnnounced = 0;  // of playback->reconnects (sim_reserial.cpp)
    int currentFrame = -1;      // the frame of the last xrWaitFrame's predicted time
    bool waited = false, begun = false;
    bool endQueued = false;
    XrTime lastPredicted = 0;
    Pose localInStage;          // LOCAL space: the HMD's first pose, upright
    // Vulkan sessions only (graphics.device set): the application's objects from its binding,
    // and a command pool of the runtime's own on its queue family for reading images back.
    XrGraphicsBindingVulkan2KHR graphics{};
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    int lastCapturedFrame = -1;
    // Projection views submitted, and how many of them carried a depth image
    // (XrCompositionLayerDepthInfoKHR), said in the log when the session is destroyed.
    long projectionViews = 0, depthViews = 0;
    bool headless() const { return graphics.device == VK_NULL_HANDLE; }

    void setState(XrSessionState next, XrTime time);
    // The playback frame shown at `time`; -1 outside the recording.
    int frameAt(XrTime time) const;
};

enum class SpaceKind { Reference, Action };

struct Space {
    Session* session = nullptr;
    SpaceKind kind = SpaceKind::Reference;
    XrReferenceSpaceType referenceType = XR_REFERENCE_SPACE_TYPE_STAGE;
    const Action* action = nullptr;
    XrPath subactionPath = XR_NULL_PATH;
    Pose offset;  // poseInReferenceSpace / poseInActionSpace
};

// A swapchain of images made on the application's VkDevice (sim_swapchain.cpp). Images cycle
// in order: acquired (FIFO), waited on (the oldest acquired), released.
struct Swapchain {
    Session* session = nullptr;
    XrSwapchainCreateInfo info{};  // as created, next cleared
    std::vector<VkImage> images;
    std::vector<VkDeviceMemory> memory;
    std::deque<uint32_t> acquired;  // acquired and not yet released, oldest first
    bool oldestWaited = false;
    uint32_t nextImage = 0;
    int lastReleased = -1;  // what a layer naming this swapchain shows; -1: nothing released yet
    bool colour() const { return info.usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT; }
};

template <class T>
struct Registry {
    std::unordered_map<const void*, std::unique_ptr<T>> objects;
    T* add(std::unique_ptr<T> object) {
        T* raw = object.get();
        objects.emplace(raw, std::move(object));
        return raw;
    }
    T* find(const void* handle) const {
        auto it = objects.find(handle);
        return it == objects.end() ? nullptr : it->second.get();
    }
    void remove(const void* handle) { objects.erase(handle); }
};

struct Runtime {
    std::mutex lock;
    Registry<Instance> instances;
    Registry<Session> sessions;
    Registry<ActionSet> actionSets;
    Registry<Action> actions;
    Registry<Space> spaces;
    Registry<Swapchain> swapchains;
};

Runtime& runtime();

// Handles to objects and back.
template <class H, class T>
H toHandle(T* object) { return reinterpret_cast<H>(object); }

// The pose of a space in stage space at `time`; nothing where it is not located then (a
// device not tracked at that frame, an unbound action). `out_tracked`: a device is involved.
std::optional<Pose> spaceInStage(const Space& space, XrTime time, bool& out_tracked);

// The sample of `role` at `frame`, if that device was tracked then.
const SimSample* sampleAt(const Session& session, int frame, UserPath role);

// A one-line diagnostic on stderr, for what a runtime would log.
void logLine(const std::string& text);
// A failed Vulkan call inside the runtime: logged with the call's name ("VkResult failure
// [VK_ERROR_...] Origin: vkCreateImage"), answered with XR_ERROR_RUNTIME_FAILURE.
XrResult vulkanFailure(VkResult result, const char* origin);

Pose poseFromXr(const XrPosef& p);
XrPosef poseToXr(const Pose& p);

}  // namespace fa::xrsim
