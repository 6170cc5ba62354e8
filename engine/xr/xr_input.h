#pragma once
// The six tracked devices through OpenXR actions: the HMD as the VIEW space, both controllers'
// grip and aim poses and triggers from one action set with suggested bindings for every hand
// controller of the core specification (and an operator's Xbox gamepad), and three VIVE trackers by role
// (XR_HTCX_vive_tracker_interaction) where the runtime offers them. Roles come from the
// runtime, but calibration does not trust them: step 1 identifies every device by geometry.
#include <openxr/openxr.h>

#include <array>
#include <string>
#include <vector>

#include "pose.h"
#include "user_path.h"
#include "xr_program.h"

namespace fa::xr {

// Input::read reports the devices in UserPath's order (user_path.h).

struct DeviceState {
    bool tracked = false;  // position and orientation both valid and tracked at that time
    Pose pose;             // stage space; controllers: grip pose
    Pose aim;              // controllers only, when tracked
    bool trigger = false;  // controllers only
};

class Input {
public:
    // Creates the action set, suggests the bindings, attaches it to the program's session and
    // makes the spaces. The program's session must exist.
    Input(Program& program, XrLog log);
    ~Input();
    Input(const Input&) = delete;
    Input& operator=(const Input&) = delete;

    // Tracker connections and interaction profile changes; hand it Program::onEvent's events.
    void onEvent(const XrEventDataBuffer& event);

    // xrSyncActions, then every device's pose in the stage space at `time` and the triggers.
    // Out of focus, every device is reported untracked. A pose the runtime calls tracked that
    // is not usable (a coordinate not a finite number, a quaternion far from unit length, a
    // place more than a kilometre away) is reported untracked too, and said once per device
    // and run of such poses: the session pauses for it as for any device lost.
    std::array<DeviceState, kUserPathCount> read(XrTime time);
    // How many tracked poses were refused so, all devices together.
    int unusablePoses() const { return unusable_; }

    // Whether the runtime offers trackers at all (XR_HTCX_vive_tracker_interaction).
    bool hasTrackers() const { return trackers_; }
    // The interaction profile the runtime chose for the hands ("" before it chose).
    std::string handProfile() const;

private:
    XrPath path(const char* text) const;
    std::string pathText(XrPath path) const;
    // The constructor's steps, in order.
    void createActions();
    void suggestBindings();
    void createSpaces();
    void suggest(const char* profile, const std::vector<std::pair<XrAction, std::string>>& bindings);
    XrSpace actionSpace(XrAction action, XrPath subaction);
    void reportTrackerRoles();

    Program& program_;
    XrLog log_;
    bool trackers_ = false;
    XrActionSet set_ = XR_NULL_HANDLE;
    XrAction gripPose_ = XR_NULL_HANDLE, aimPose_ = XR_NULL_HANDLE, trigger_ = XR_NULL_HANDLE;
    XrAction trackerPose_ = XR_NULL_HANDLE;
    XrAction operatorPress_ = XR_NULL_HANDLE;  // the Xbox gamepad's A, for the right controller's trigger
    XrPath gamepad_ = XR_NULL_PATH;
    std::array<XrPath, kUserPathCount> userPaths_{};
    XrSpace view_ = XR_NULL_HANDLE;
    std::array<XrSpace, kUserPathCount> spaces_{};  // [Head] unused: the view space
    std::array<XrSpace, 2> aimSpaces_{};
    int unusable_ = 0;
    std::array<bool, kUserPathCount> refusing_{};  // the last pose of that slot was refused
};

}  // namespace fa::xr
