#include "xr_input.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "xr_check.h"

namespace fa::xr {
namespace {

constexpr XrSpaceLocationFlags kTrackedFlags =
    XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT |
    XR_SPACE_LOCATION_POSITION_TRACKED_BIT | XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT;

bool isHand(int slot) { return fa::isHand(static_cast<UserPath>(slot)); }
bool isTracker(int slot) { return fa::isTracker(static_cast<UserPath>(slot)); }

// Quaternions arrive as floats; normalised in double here, so that the recording written from
// them reads back bit for bit (recording_io.h keeps a quaternion that is unit to 1e-12).
Pose poseFromXr(const XrPosef& p) {
    return {Vec3(p.position.x, p.position.y, p.position.z),
            glm::normalize(Quat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z))};
}

void setName(char* out, size_t size, const char* text) { std::snprintf(out, size, "%s", text); }

// What a pose the runtime calls tracked must be before it is taken: finite, its quaternion of
// about unit length (the spec asks for unit; a float's rounding is far within 1 %), within a
// kilometre of the stage's origin. Empty when usable, else why not.
std::string unusable(const XrPosef& p) {
    const float v[7] = {p.position.x, p.position.y, p.position.z, p.orientation.x,
                        p.orientation.y, p.orientation.z, p.orientation.w};
    for (float x : v)
        if (!std::isfinite(x)) return "not a finite number";
    const double q = std::sqrt(double(v[3]) * v[3] + double(v[4]) * v[4] + double(v[5]) * v[5] + double(v[6]) * v[6]);
    if (std::abs(q - 1.0) > 0.01) return "a quaternion of length " + std::to_string(q);
    if (std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]) > 1000.0)
        return "more than a kilometre from the stage's origin";
    return "";
}

void createAction(XrActionSet set, XrAction& out, const char* name, const char* localized, XrActionType type,
                  const XrPath* subactions, uint32_t count) {
    XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
    setName(info.actionName, sizeof info.actionName, name);
    setName(info.localizedActionName, sizeof info.localizedActionName, localized);
    info.actionType = type;
    info.countSubactionPaths = count;
    info.subactionPaths = subactions;
    check(xrCreateAction(set, &info, &out), "xrCreateAction");
}

}  // namespace

Input::Input(Program& program, XrLog log)
    : program_(program), log_(std::move(log)),
      trackers_(program.extensionEnabled(XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME)) {
    for (int s = 0; s < kUserPathCount; ++s)
        if (!isTracker(s) || trackers_) userPaths_[s] = path(userPathText(static_cast<UserPath>(s)));
    if (!trackers_ && log_)
        log_("the OpenXR runtime offers no XR_HTCX_vive_tracker_interaction: the three body trackers cannot be "
             "read (engine/xr/README.md, \"Real runtimes\")");

    createActions();
    suggestBindings();
    createSpaces();
}

// The action set and its actions: the hands' grip and aim poses and trigger, the operator's
// press, and (with the extension) the trackers' poses.
void Input::createActions() {
    XrActionSetCreateInfo setInfo{XR_TYPE_ACTION_SET_CREATE_INFO};
    setName(setInfo.actionSetName, sizeof setInfo.actionSetName, "calibration");
    setName(setInfo.localizedActionSetName, sizeof setInfo.localizedActionSetName, "Calibration");
    check(xrCreateActionSet(program_.instance(), &setInfo, &set_), "xrCreateActionSet");

    const XrPath hands[2] = {userPaths_[1], userPaths_[2]};
    auto makeAction = [&](XrAction& out, const char* name, const char* localized, XrActionType type,
                          const XrPath* subactions, uint32_t count) {
        createAction(set_, out, name, localized, type, subactions, count);
    };
    makeAction(gripPose_, "grip_pose", "Hand pose", XR_ACTION_TYPE_POSE_INPUT, hands, 2);
    makeAction(aimPose_, "aim_pose", "Pointing pose", XR_ACTION_TYPE_POSE_INPUT, hands, 2);
    makeAction(trigger_, "trigger", "Trigger", XR_ACTION_TYPE_BOOLEAN_INPUT, hands, 2);
    gamepad_ = path("/user/gamepad");
    makeAction(operatorPress_, "operator_press", "Operator's press", XR_ACTION_TYPE_BOOLEAN_INPUT, &gamepad_, 1);
    if (trackers_) makeAction(trackerPose_, "tracker_pose", "Tracker pose", XR_ACTION_TYPE_POSE_INPUT,
                              &userPaths_[3], 3);
}

void Input::suggestBindings() {
    // The trigger (or, without one, select) is the one button the flow uses (session-flow.md).
    // Bindings are suggested for every hand controller of the core specification, so that any
    // runtime has one to give (a Windows Mixed Reality headset binds only its own). Touch and
    // the Mixed Reality controller have no trigger click: a boolean bound to the value is
    // pressed past the runtime's threshold.
    struct HandProfile {
        const char* path;
        const char* trigger;
    };
    constexpr HandProfile kHandProfiles[] = {
        {"/interaction_profiles/htc/vive_controller", "trigger/click"},
        {"/interaction_profiles/valve/index_controller", "trigger/click"},
        {"/interaction_profiles/oculus/touch_controller", "trigger/value"},
        {"/interaction_profiles/khr/simple_controller", "select/click"},
        {"/interaction_profiles/microsoft/motion_controller", "trigger/value"},
        {"/interaction_profiles/oculus/go_controller", "trigger/click"},
        {"/interaction_profiles/google/daydream_controller", "select/click"},
    };
    for (const HandProfile& p : kHandProfiles) {
        std::vector<std::pair<XrAction, std::string>> list;
        for (const char* hand : {"/user/hand/left", "/user/hand/right"}) {
            list.emplace_back(gripPose_, std::string(hand) + "/input/grip/pose");
            list.emplace_back(aimPose_, std::string(hand) + "/input/aim/pose");
            list.emplace_back(trigger_, std::string(hand) + "/input/" + p.trigger);
        }
        suggest(p.path, list);
    }
    // An operator's Xbox gamepad: its A presses for the user, taken as the right controller's
    // trigger so that the recording replays the same (engine/xr/README.md, "Real runtimes").
    suggest("/interaction_profiles/microsoft/xbox_controller", {{operatorPress_, "/user/gamepad/input/a/click"}});
    if (trackers_) {
        std::vector<std::pair<XrAction, std::string>> list;
        for (int s = 3; s < kUserPathCount; ++s)
            list.emplace_back(trackerPose_, std::string(userPathText(static_cast<UserPath>(s))) + "/input/grip/pose");
        suggest("/interaction_profiles/htc/vive_tracker_htcx", list);
    }
}

// The action set attached to the session, and the spaces the poses are read in.
void Input::createSpaces() {
    XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
    attach.countActionSets = 1;
    attach.actionSets = &set_;
    check(xrAttachSessionActionSets(program_.session(), &attach), "xrAttachSessionActionSets");

    XrReferenceSpaceCreateInfo view{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    view.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
    view.poseInReferenceSpace.orientation.w = 1;
    check(xrCreateReferenceSpace(program_.session(), &view, &view_), "xrCreateReferenceSpace(VIEW)");
    const XrPath hands[2] = {userPaths_[1], userPaths_[2]};
    for (int h = 0; h < 2; ++h) {
        spaces_[1 + h] = actionSpace(gripPose_, hands[h]);
        aimSpaces_[h] = actionSpace(aimPose_, hands[h]);
    }
    if (trackers_) {
        for (int s = 3; s < kUserPathCount; ++s) spaces_[s] = actionSpace(trackerPose_, userPaths_[s]);
        reportTrackerRoles();
    }
}

// Spaces and actions go with the session and the action set with the instance (spec §2.19:
// destroying a parent destroys its children), which the Program owns.
Input::~Input() = default;

XrPath Input::path(const char* text) const {
    XrPath p = XR_NULL_PATH;
    check(xrStringToPath(program_.instance(), text, &p), "xrStringToPath");
    return p;
}

std::string Input::pathText(XrPath p) const {
    if (p == XR_NULL_PATH) return "";
    uint32_t count = 0;
    check(xrPathToString(program_.instance(), p, 0, &count, nullptr), "xrPathToString");
    std::string text(count, '\0');
    check(xrPathToString(program_.instance(), p, count, &count, text.data()), "xrPathToString");
    if (!text.empty() && text.back() == '\0') text.pop_back();
    return text;
}

void Input::suggest(const char* profile, const std::vector<std::pair<XrAction, std::string>>& bindings) {
    std::vector<XrActionSuggestedBinding> list;
    for (const auto& [action, binding] : bindings) list.push_back({action, path(binding.c_str())});
    XrInteractionProfileSuggestedBinding suggested{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    suggested.interactionProfile = path(profile);
    suggested.countSuggestedBindings = static_cast<uint32_t>(list.size());
    suggested.suggestedBindings = list.data();
    const std::string origin = std::string("xrSuggestInteractionProfileBindings(") + profile + ")";
    check(xrSuggestInteractionProfileBindings(program_.instance(), &suggested), origin.c_str());
}

XrSpace Input::actionSpace(XrAction action, XrPath subaction) {
    XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    info.action = action;
    info.subactionPath = subaction;
    info.poseInActionSpace.orientation.w = 1;
    XrSpace space = XR_NULL_HANDLE;
    check(xrCreateActionSpace(program_.session(), &info, &space), "xrCreateActionSpace");
    return space;
}

void Input::reportTrackerRoles() {
    PFN_xrEnumerateViveTrackerPathsHTCX enumerate = nullptr;
    check(xrGetInstanceProcAddr(program_.instance(), "xrEnumerateViveTrackerPathsHTCX",
                                reinterpret_cast<PFN_xrVoidFunction*>(&enumerate)),
          "xrGetInstanceProcAddr(xrEnumerateViveTrackerPathsHTCX)");
    uint32_t count = 0;
    check(enumerate(program_.instance(), 0, &count, nullptr), "xrEnumerateViveTrackerPathsHTCX");
    std::vector<XrViveTrackerPathsHTCX> paths(count, {XR_TYPE_VIVE_TRACKER_PATHS_HTCX});
    check(enumerate(program_.instance(), count, &count, paths.data()), "xrEnumerateViveTrackerPathsHTCX");
    for (int s = 3; s < kUserPathCount; ++s) {
        bool found = false;
        for (uint32_t i = 0; i < count; ++i) found = found || paths[i].rolePath == userPaths_[s];
        if (!found && log_)
            log_(std::string("no VIVE tracker has the role ") + userPathText(static_cast<UserPath>(s)) +
                 " yet: give each tracker a role (SteamVR: Manage Trackers; waist, left foot, right foot)");
    }
}

void Input::onEvent(const XrEventDataBuffer& event) {
    if (event.type == XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX) {
        const auto& connected = reinterpret_cast<const XrEventDataViveTrackerConnectedHTCX&>(event);
        const std::string role = pathText(connected.paths->rolePath);
        if (log_) log_("VIVE tracker " + pathText(connected.paths->persistentPath) + " connected, role " +
                       (role.empty() ? "none" : role));
    } else if (event.type == XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED) {
        if (log_) log_("controllers: " + handProfile());
    }
}

std::string Input::handProfile() const {
    XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
    check(xrGetCurrentInteractionProfile(program_.session(), userPaths_[1], &state), "xrGetCurrentInteractionProfile");
    return pathText(state.interactionProfile);
}

std::array<DeviceState, kUserPathCount> Input::read(XrTime time) {
    std::array<DeviceState, kUserPathCount> out{};
    XrActiveActionSet active{set_, XR_NULL_PATH};
    XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
    sync.countActiveActionSets = 1;
    sync.activeActionSets = &active;
    if (check(xrSyncActions(program_.session(), &sync), "xrSyncActions") == XR_SESSION_NOT_FOCUSED) return out;

    auto locate = [&](XrSpace space, DeviceState& state, Pose& into) -> std::string {
        XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
        check(xrLocateSpace(space, program_.stageSpace(), time, &location), "xrLocateSpace");
        state.tracked = (location.locationFlags & kTrackedFlags) == kTrackedFlags;
        if (!state.tracked) return "";
        if (std::string why = unusable(location.pose); !why.empty()) {
            state.tracked = false;
            return why;
        }
        into = poseFromXr(location.pose);
        return "";
    };
    for (int s = 0; s < kUserPathCount; ++s) {
        if (isTracker(s) && !trackers_) continue;
        std::string why = locate(s == 0 ? view_ : spaces_[s], out[s], out[s].pose);
        if (isHand(s) && out[s].tracked) {
            DeviceState aim;
            why = locate(aimSpaces_[s - 1], aim, out[s].aim);
            if (!why.empty()) out[s].tracked = false;  // a grip without its aim is not a device to trust
        }
        if (!why.empty()) {
            ++unusable_;
            if (!refusing_[s] && log_)
                log_(std::string("OpenXR: the runtime reported a tracked pose of ") + userPathText(UserPath(s)) +
                     " that is " + why + ": taken as not tracked");
        }
        // Said again only after a usable pose came between (a frame lost meanwhile does not count).
        if (!why.empty()) refusing_[s] = true;
        else if (out[s].tracked) refusing_[s] = false;
        if (isHand(s) && out[s].tracked) {
            XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
            get.action = trigger_;
            get.subactionPath = userPaths_[s];
            XrActionStateBoolean pressed{XR_TYPE_ACTION_STATE_BOOLEAN};
            check(xrGetActionStateBoolean(program_.session(), &get, &pressed), "xrGetActionStateBoolean");
            out[s].trigger = pressed.isActive && pressed.currentState;
        }
    }
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = operatorPress_;
    XrActionStateBoolean pressed{XR_TYPE_ACTION_STATE_BOOLEAN};
    check(xrGetActionStateBoolean(program_.session(), &get, &pressed), "xrGetActionStateBoolean");
    if (pressed.isActive && pressed.currentState && out[2].tracked) out[2].trigger = true;
    return out;
}

}  // namespace fa::xr
