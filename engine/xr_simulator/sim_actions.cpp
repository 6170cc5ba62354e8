// Actions of the simulator runtime (spec §11): action sets and actions, the application's
// suggested bindings for the interaction profiles below, and the state of each action as of
// the last xrSyncActions, read from the recording's frame of the last xrWaitFrame.
#include <algorithm>
#include <cstring>
#include <string_view>

#include "sim_functions.h"

namespace fa::xrsim {
namespace {

// The top-level user paths an interaction profile is for (spec §6.4).
enum class ProfileUser { Hands, Head, Gamepad, Trackers };

struct ProfileComponent {
    std::string_view path;       // after /input/ (or /output/ for haptics)
    std::string_view onlyOn{};   // a top-level path, where the profile has it on one hand only
};

struct ProfileSpec {
    const char* path;
    ProfileUser user;
    std::vector<ProfileComponent> components;
};

// Every interaction profile of the OpenXR 1.0 core specification (§6.4), with every binding
// path it defines, and XR_HTCX_vive_tracker_interaction's. An application may suggest bindings
// for any of them, present or not (§11.4). The order is the runtime's preference where the
// application suggested several for the hands: the recording is of a VIVE-tracked room, and
// every controller below it can stand in for a VIVE controller (FITTED_AVATARS_SIM_CONTROLLER
// picks one). The VIVE Pro's headset buttons and the Xbox gamepad are accepted but never
// present: the simulated user has neither.
const std::vector<ProfileSpec>& profiles() {
    constexpr std::string_view left = "/user/hand/left", right = "/user/hand/right";
    static const std::vector<ProfileSpec> specs = {
        {"/interaction_profiles/htc/vive_controller", ProfileUser::Hands,
         {{"system/click"}, {"squeeze/click"}, {"menu/click"}, {"trigger/click"}, {"trigger/value"}, {"trackpad"},
          {"trackpad/x"}, {"trackpad/y"}, {"trackpad/click"}, {"trackpad/touch"}, {"grip/pose"}, {"aim/pose"},
          {"haptic"}}},
        {"/interaction_profiles/valve/index_controller", ProfileUser::Hands,
         {{"system/click"}, {"system/touch"}, {"a/click"}, {"a/touch"}, {"b/click"}, {"b/touch"}, {"squeeze/value"},
          {"squeeze/force"}, {"trigger/click"}, {"trigger/value"}, {"trigger/touch"}, {"thumbstick"},
          {"thumbstick/x"}, {"thumbstick/y"}, {"thumbstick/click"}, {"thumbstick/touch"}, {"trackpad"},
          {"trackpad/x"}, {"trackpad/y"}, {"trackpad/force"}, {"trackpad/touch"}, {"grip/pose"}, {"aim/pose"},
          {"haptic"}}},
        {"/interaction_profiles/oculus/touch_controller", ProfileUser::Hands,
         {{"x/click", left}, {"x/touch", left}, {"y/click", left}, {"y/touch", left}, {"menu/click", left},
          {"a/click", right}, {"a/touch", right}, {"b/click", right}, {"b/touch", right}, {"system/click", right},
          {"squeeze/value"}, {"trigger/value"}, {"trigger/touch"}, {"thumbstick"}, {"thumbstick/x"},
          {"thumbstick/y"}, {"thumbstick/click"}, {"thumbstick/touch"}, {"thumbrest/touch"}, {"grip/pose"},
          {"aim/pose"}, {"haptic"}}},
        {"/interaction_profiles/khr/simple_controller", ProfileUser::Hands,
         {{"select/click"}, {"menu/click"}, {"grip/pose"}, {"aim/pose"}, {"haptic"}}},
        {"/interaction_profiles/microsoft/motion_controller", ProfileUser::Hands,
         {{"menu/click"}, {"squeeze/click"}, {"trigger/value"}, {"thumbstick"}, {"thumbstick/x"}, {"thumbstick/y"},
          {"thumbstick/click"}, {"trackpad"}, {"trackpad/x"}, {"trackpad/y"}, {"trackpad/click"},
          {"trackpad/touch"}, {"grip/pose"}, {"aim/pose"}, {"haptic"}}},
        {"/interaction_profiles/oculus/go_controller", ProfileUser::Hands,
         {{"system/click"}, {"trigger/click"}, {"back/click"}, {"trackpad"}, {"trackpad/x"}, {"trackpad/y"},
          {"trackpad/click"}, {"trackpad/touch"}, {"grip/pose"}, {"aim/pose"}}},
        {"/interaction_profiles/google/daydream_controller", ProfileUser::Hands,
         {{"select/click"}, {"trackpad"}, {"trackpad/x"}, {"trackpad/y"}, {"trackpad/click"}, {"trackpad/touch"},
          {"grip/pose"}, {"aim/pose"}}},
        {"/interaction_profiles/htc/vive_pro", ProfileUser::Head,
         {{"system/click"}, {"volume_up/click"}, {"volume_down/click"}, {"mute_mic/click"}}},
        {"/interaction_profiles/microsoft/xbox_controller", ProfileUser::Gamepad,
         {{"menu/click"}, {"view/click"}, {"a/click"}, {"b/click"}, {"x/click"}, {"y/click"}, {"dpad_down/click"},
          {"dpad_right/click"}, {"dpad_up/click"}, {"dpad_left/click"}, {"shoulder_left/click"},
          {"shoulder_right/click"}, {"thumbstick_left/click"}, {"thumbstick_right/click"}, {"trigger_left/value"},
          {"trigger_right/value"}, {"thumbstick_left"}, {"thumbstick_left/x"}, {"thumbstick_left/y"},
          {"thumbstick_right"}, {"thumbstick_right/x"}, {"thumbstick_right/y"}, {"haptic_left"}, {"haptic_right"},
          {"haptic_left_trigger"}, {"haptic_right_trigger"}}},
        {"/interaction_profiles/htc/vive_tracker_htcx", ProfileUser::Trackers,
         {{"system/click"}, {"menu/click"}, {"trigger/click"}, {"squeeze/click"}, {"trigger/value"}, {"trackpad"},
          {"trackpad/x"}, {"trackpad/y"}, {"trackpad/click"}, {"trackpad/touch"}, {"grip/pose"}, {"haptic"}}},
    };
    return specs;
}

constexpr std::string_view kTrackerRolePrefix = "/user/vive_tracker_htcx/role/";

const ProfileSpec* profileNamed(std::string_view path) {
    for (const ProfileSpec& p : profiles())
        if (path == p.path) return &p;
    return nullptr;
}

std::optional<UserPath> roleOfUserPath(std::string_view path) {
    for (int r = 0; r < kUserPathCount; ++r)
        if (path == userPathText(static_cast<UserPath>(r))) return static_cast<UserPath>(r);
    return std::nullopt;
}

InputSource sourceOf(std::string_view component) {
    if (component == "grip/pose") return InputSource::GripPose;
    if (component == "aim/pose") return InputSource::AimPose;
    // The recording's trigger column is the trigger, or the select button of a controller
    // without one (recording-v1.md).
    if (component == "trigger/value" || component == "trigger/click" || component == "select/click")
        return InputSource::Trigger;
    return InputSource::Other;
}

struct ParsedBinding {
    std::string_view topLevel;
    std::string_view component;  // resolved from the spec's shorthand ("trigger" -> "trigger/value")
};

bool profileHasUser(const ProfileSpec& profile, std::string_view top) {
    switch (profile.user) {
        case ProfileUser::Hands: return top == "/user/hand/left" || top == "/user/hand/right";
        case ProfileUser::Head: return top == "/user/head";
        case ProfileUser::Gamepad: return top == "/user/gamepad";
        case ProfileUser::Trackers:
            return top.starts_with(kTrackerRolePrefix) && top.size() > kTrackerRolePrefix.size();
    }
    return false;
}

// "/user/hand/left/input/trigger/value" against a profile; nothing where the profile has no
// such input (XR_ERROR_PATH_UNSUPPORTED for the caller). A component named without its last
// element (".../input/trigger") is its value, else its click, else its pose (spec §6.3.2).
std::optional<ParsedBinding> parseBinding(const ProfileSpec& profile, std::string_view path) {
    const bool output = path.find("/output/") != std::string_view::npos;
    const size_t at = path.find(output ? "/output/" : "/input/");
    if (at == std::string_view::npos) return std::nullopt;
    const std::string_view top = path.substr(0, at), rest = path.substr(at + (output ? 8 : 7));
    if (!profileHasUser(profile, top)) return std::nullopt;
    auto find = [&](std::string_view name) -> std::optional<std::string_view> {
        for (const ProfileComponent& c : profile.components) {
            const bool isOutput = c.path.starts_with("haptic");
            if (c.path == name && isOutput == output && (c.onlyOn.empty() || c.onlyOn == top)) return c.path;
        }
        return std::nullopt;
    };
    if (const auto exact = find(rest)) return ParsedBinding{top, *exact};
    for (std::string_view suffix : {"/value", "/click", "/pose"})
        if (const auto full = find(std::string(rest) + std::string(suffix))) return ParsedBinding{top, *full};
    return std::nullopt;
}

bool validName(const char* name, size_t capacity) {
    const size_t n = strnlen(name, capacity);
    if (n == 0 || n == capacity) return false;
    for (size_t i = 0; i < n; ++i) {
        const char c = name[i];
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
    }
    return true;
}

bool validTopLevelPath(const Instance& instance, std::string_view path) {
    if (path == "/user/hand/left" || path == "/user/hand/right" || path == "/user/head" || path == "/user/gamepad")
        return true;
    return instance.trackersEnabled && path.starts_with(kTrackerRolePrefix) && path.size() > kTrackerRolePrefix.size();
}

bool attachedTo(const Session& s, const Action* a) {
    return std::find(s.attachedSets.begin(), s.attachedSets.end(), a->set) != s.attachedSets.end();
}

// Common checks of xrGetActionState*: the session, the action, its type, the subaction path.
XrResult actionForState(XrSession handle, const XrActionStateGetInfo* info, XrActionType type, Session*& out_session,
                        Action*& out_action) {
    out_session = runtime().sessions.find(handle);
    if (!out_session) return XR_ERROR_HANDLE_INVALID;
    if (!info || info->type != XR_TYPE_ACTION_STATE_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
    out_action = runtime().actions.find(info->action);
    if (!out_action) return XR_ERROR_HANDLE_INVALID;
    if (!attachedTo(*out_session, out_action)) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    if (out_action->type != type) return XR_ERROR_ACTION_TYPE_MISMATCH;
    const auto& subs = out_action->subactionPaths;
    if (info->subactionPath != XR_NULL_PATH && std::find(subs.begin(), subs.end(), info->subactionPath) == subs.end())
        return XR_ERROR_PATH_UNSUPPORTED;
    return XR_SUCCESS;
}

}  // namespace

bool isHandProfile(std::string_view path) {
    const ProfileSpec* p = profileNamed(path);
    return p && p->user == ProfileUser::Hands;
}

const std::vector<Binding>* bindingsOf(const Session& session, const Action* action) {
    auto it = session.bindings.find(action);
    return it == session.bindings.end() ? nullptr : &it->second;
}

XrResult XRAPI_CALL xrCreateActionSet(XrInstance instanceHandle, const XrActionSetCreateInfo* info, XrActionSet* out) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = runtime().instances.find(instanceHandle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    if (!info || !out || info->type != XR_TYPE_ACTION_SET_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (!validName(info->actionSetName, XR_MAX_ACTION_SET_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
    if (strnlen(info->localizedActionSetName, XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE) == 0)
        return XR_ERROR_LOCALIZED_NAME_INVALID;
    for (const ActionSet* s : instance->actionSets)
        if (s->name == info->actionSetName) return XR_ERROR_NAME_DUPLICATED;
    auto set = std::make_unique<ActionSet>();
    set->instance = instance;
    set->name = info->actionSetName;
    ActionSet* s = runtime().actionSets.add(std::move(set));
    instance->actionSets.push_back(s);
    *out = toHandle<XrActionSet>(s);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrDestroyActionSet(XrActionSet handle) {
    std::lock_guard guard(runtime().lock);
    ActionSet* set = runtime().actionSets.find(handle);
    if (!set) return XR_ERROR_HANDLE_INVALID;
    for (Action* a : set->actions) runtime().actions.remove(a);
    auto& sets = set->instance->actionSets;
    sets.erase(std::remove(sets.begin(), sets.end(), set), sets.end());
    runtime().actionSets.remove(set);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrCreateAction(XrActionSet setHandle, const XrActionCreateInfo* info, XrAction* out) {
    std::lock_guard guard(runtime().lock);
    ActionSet* set = runtime().actionSets.find(setHandle);
    if (!set) return XR_ERROR_HANDLE_INVALID;
    if (!info || !out || info->type != XR_TYPE_ACTION_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    if (!validName(info->actionName, XR_MAX_ACTION_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
    if (strnlen(info->localizedActionName, XR_MAX_LOCALIZED_ACTION_NAME_SIZE) == 0)
        return XR_ERROR_LOCALIZED_NAME_INVALID;
    for (const Action* a : set->actions)
        if (a->name == info->actionName) return XR_ERROR_NAME_DUPLICATED;
    auto action = std::make_unique<Action>();
    action->set = set;
    action->name = info->actionName;
    action->type = info->actionType;
    for (uint32_t i = 0; i < info->countSubactionPaths; ++i) {
        const XrPath p = info->subactionPaths[i];
        if (p == XR_NULL_PATH || p >= set->instance->paths.size()) return XR_ERROR_PATH_INVALID;
        if (!validTopLevelPath(*set->instance, set->instance->paths[p])) return XR_ERROR_PATH_UNSUPPORTED;
        if (std::find(action->subactionPaths.begin(), action->subactionPaths.end(), p) != action->subactionPaths.end())
            return XR_ERROR_PATH_UNSUPPORTED;
        action->subactionPaths.push_back(p);
    }
    Action* a = runtime().actions.add(std::move(action));
    set->actions.push_back(a);
    *out = toHandle<XrAction>(a);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrDestroyAction(XrAction handle) {
    std::lock_guard guard(runtime().lock);
    Action* action = runtime().actions.find(handle);
    if (!action) return XR_ERROR_HANDLE_INVALID;
    auto& list = action->set->actions;
    list.erase(std::remove(list.begin(), list.end(), action), list.end());
    runtime().actions.remove(action);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrSuggestInteractionProfileBindings(XrInstance instanceHandle,
                                                        const XrInteractionProfileSuggestedBinding* suggested) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = runtime().instances.find(instanceHandle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    if (!suggested || suggested->type != XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING ||
        suggested->countSuggestedBindings == 0 || !suggested->suggestedBindings)
        return XR_ERROR_VALIDATION_FAILURE;
    if (suggested->interactionProfile == XR_NULL_PATH || suggested->interactionProfile >= instance->paths.size())
        return XR_ERROR_PATH_INVALID;
    const ProfileSpec* profile = profileNamed(instance->paths[suggested->interactionProfile]);
    if (!profile || (profile->user == ProfileUser::Trackers && !instance->trackersEnabled))
        return XR_ERROR_PATH_UNSUPPORTED;
    for (const ActionSet* set : instance->actionSets)
        if (set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    std::vector<XrActionSuggestedBinding> list;
    for (uint32_t i = 0; i < suggested->countSuggestedBindings; ++i) {
        const XrActionSuggestedBinding& b = suggested->suggestedBindings[i];
        const Action* action = runtime().actions.find(b.action);
        if (!action) return XR_ERROR_HANDLE_INVALID;
        if (b.binding == XR_NULL_PATH || b.binding >= instance->paths.size()) return XR_ERROR_PATH_INVALID;
        const auto parsed = parseBinding(*profile, instance->paths[b.binding]);
        if (!parsed) return XR_ERROR_PATH_UNSUPPORTED;
        const bool isPose = sourceOf(parsed->component) == InputSource::GripPose ||
                            sourceOf(parsed->component) == InputSource::AimPose;
        if ((action->type == XR_ACTION_TYPE_POSE_INPUT) != isPose) return XR_ERROR_PATH_UNSUPPORTED;
        list.push_back(b);
    }
    instance->suggested[suggested->interactionProfile] = std::move(list);  // replaces earlier ones
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrAttachSessionActionSets(XrSession handle, const XrSessionActionSetsAttachInfo* info) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || info->type != XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO || info->countActionSets == 0)
        return XR_ERROR_VALIDATION_FAILURE;
    if (!s->attachedSets.empty()) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    std::vector<ActionSet*> sets;
    for (uint32_t i = 0; i < info->countActionSets; ++i) {
        ActionSet* set = runtime().actionSets.find(info->actionSets[i]);
        if (!set) return XR_ERROR_HANDLE_INVALID;
        sets.push_back(set);
    }
    Instance& instance = *s->instance;
    for (ActionSet* set : sets) set->attached = true;
    s->attachedSets = sets;
    // The first profile in the runtime's order that the application suggested bindings for.
    for (const ProfileSpec& p : profiles()) {
        if (p.user == ProfileUser::Head || p.user == ProfileUser::Gamepad) continue;  // not present
        if (p.user == ProfileUser::Hands && !instance.onlyHandProfile.empty() && instance.onlyHandProfile != p.path)
            continue;
        auto it = instance.suggested.find(instance.path(p.path));
        if (it == instance.suggested.end()) continue;
        XrPath& chosen = p.user == ProfileUser::Trackers ? s->trackerProfile : s->handProfile;
        if (chosen != XR_NULL_PATH) continue;
        chosen = it->first;
        for (const XrActionSuggestedBinding& b : it->second) {
            const Action* action = runtime().actions.find(b.action);
            if (!action || !attachedTo(*s, action)) continue;
            const auto parsed = parseBinding(p, instance.paths[b.binding]);
            if (const auto role = roleOfUserPath(parsed->topLevel))
                s->bindings[action].push_back({*role, sourceOf(parsed->component), b.binding, it->first});
        }
    }
    if (s->handProfile != XR_NULL_PATH || s->trackerProfile != XR_NULL_PATH) {
        XrEventDataInteractionProfileChanged event{XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED};
        event.session = handle;
        instance.queue(&event, sizeof event);
    }
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrGetCurrentInteractionProfile(XrSession handle, XrPath topLevelUserPath,
                                                   XrInteractionProfileState* profile) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!profile || profile->type != XR_TYPE_INTERACTION_PROFILE_STATE) return XR_ERROR_VALIDATION_FAILURE;
    if (s->attachedSets.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    const auto& paths = s->instance->paths;
    if (topLevelUserPath == XR_NULL_PATH || topLevelUserPath >= paths.size()) return XR_ERROR_PATH_INVALID;
    const std::string& top = paths[topLevelUserPath];
    if (!validTopLevelPath(*s->instance, top)) return XR_ERROR_PATH_UNSUPPORTED;
    profile->interactionProfile = XR_NULL_PATH;
    if (top == "/user/hand/left" || top == "/user/hand/right") profile->interactionProfile = s->handProfile;
    else if (roleOfUserPath(top)) profile->interactionProfile = s->trackerProfile;
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrSyncActions(XrSession handle, const XrActionsSyncInfo* info) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || info->type != XR_TYPE_ACTIONS_SYNC_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    std::vector<std::pair<const ActionSet*, XrPath>> active;
    for (uint32_t i = 0; i < info->countActiveActionSets; ++i) {
        const ActionSet* set = runtime().actionSets.find(info->activeActionSets[i].actionSet);
        if (!set) return XR_ERROR_HANDLE_INVALID;
        if (std::find(s->attachedSets.begin(), s->attachedSets.end(), set) == s->attachedSets.end())
            return XR_ERROR_ACTIONSET_NOT_ATTACHED;
        active.emplace_back(set, info->activeActionSets[i].subactionPath);
    }
    const bool focused = s->state == XR_SESSION_STATE_FOCUSED;
    Instance& instance = *s->instance;
    for (const ActionSet* set : s->attachedSets) {
        for (const Action* action : set->actions) {
            std::vector<XrPath> keys = action->subactionPaths;
            keys.push_back(XR_NULL_PATH);
            for (XrPath key : keys) {
                ActionValue& v = s->values[{action, key}];
                const ActionValue before = v;
                v.active = false;
                bool value = before.boolean;
                bool sawValue = false;
                const auto* bindings = bindingsOf(*s, action);
                for (const Binding& b : bindings ? *bindings : std::vector<Binding>{}) {
                    const XrPath top = instance.path(userPathText(b.role));
                    if (key != XR_NULL_PATH && key != top) continue;
                    const bool setActive = std::any_of(active.begin(), active.end(), [&](const auto& a) {
                        return a.first == set && (a.second == XR_NULL_PATH || a.second == top);
                    });
                    if (!focused || !setActive) continue;
                    v.active = true;
                    // A device that is not tracked in this frame keeps its last value.
                    const SimSample* sample = sampleAt(*s, s->currentFrame, b.role);
                    if (b.source == InputSource::Trigger && sample) {
                        value = sawValue ? (value || sample->trigger) : sample->trigger;
                        sawValue = true;
                    } else if (b.source == InputSource::Other && !sawValue) {
                        value = false;
                    }
                }
                if (!v.active) value = false;
                v.boolean = value;
                v.number = value ? 1.0f : 0.0f;
                v.changed = before.active && v.active && before.boolean != v.boolean;
                if (v.changed) v.lastChange = s->lastPredicted;
            }
        }
    }
    return focused ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

namespace {

// xrGetActionState*'s common part: the checks, then `fill` with the action's value as of the
// last xrSyncActions, and when it changed (a pose's state has no such fields).
template <class State, class Fill>
XrResult actionState(XrSession handle, const XrActionStateGetInfo* info, XrActionType actionType,
                     XrStructureType stateType, State* state, Fill fill) {
    std::lock_guard guard(runtime().lock);
    Session* s = nullptr;
    Action* a = nullptr;
    if (XrResult r = actionForState(handle, info, actionType, s, a); r != XR_SUCCESS) return r;
    if (!state || state->type != stateType) return XR_ERROR_VALIDATION_FAILURE;
    const ActionValue& v = s->values[{a, info->subactionPath}];
    fill(v, *state);
    if constexpr (requires { state->changedSinceLastSync; }) {
        state->changedSinceLastSync = v.changed;
        state->lastChangeTime = v.lastChange;
    }
    state->isActive = v.active;
    return XR_SUCCESS;
}

}  // namespace

XrResult XRAPI_CALL xrGetActionStateBoolean(XrSession handle, const XrActionStateGetInfo* info,
                                            XrActionStateBoolean* state) {
    return actionState(handle, info, XR_ACTION_TYPE_BOOLEAN_INPUT, XR_TYPE_ACTION_STATE_BOOLEAN, state,
                       [](const ActionValue& v, XrActionStateBoolean& out) { out.currentState = v.boolean; });
}

XrResult XRAPI_CALL xrGetActionStateFloat(XrSession handle, const XrActionStateGetInfo* info,
                                          XrActionStateFloat* state) {
    return actionState(handle, info, XR_ACTION_TYPE_FLOAT_INPUT, XR_TYPE_ACTION_STATE_FLOAT, state,
                       [](const ActionValue& v, XrActionStateFloat& out) { out.currentState = v.number; });
}

// The simulated controllers' thumbsticks and trackpads rest at the centre.
XrResult XRAPI_CALL xrGetActionStateVector2f(XrSession handle, const XrActionStateGetInfo* info,
                                             XrActionStateVector2f* state) {
    return actionState(handle, info, XR_ACTION_TYPE_VECTOR2F_INPUT, XR_TYPE_ACTION_STATE_VECTOR2F, state,
                       [](const ActionValue&, XrActionStateVector2f& out) { out.currentState = {0.0f, 0.0f}; });
}

XrResult XRAPI_CALL xrGetActionStatePose(XrSession handle, const XrActionStateGetInfo* info, XrActionStatePose* state) {
    return actionState(handle, info, XR_ACTION_TYPE_POSE_INPUT, XR_TYPE_ACTION_STATE_POSE, state,
                       [](const ActionValue&, XrActionStatePose&) {});
}

XrResult XRAPI_CALL xrApplyHapticFeedback(XrSession handle, const XrHapticActionInfo* info,
                                          const XrHapticBaseHeader* feedback) {
    std::lock_guard guard(runtime().lock);
    if (!runtime().sessions.find(handle)) return XR_ERROR_HANDLE_INVALID;
    if (!info || !feedback || info->type != XR_TYPE_HAPTIC_ACTION_INFO) return XR_ERROR_VALIDATION_FAILURE;
    const Action* a = runtime().actions.find(info->action);
    if (!a) return XR_ERROR_HANDLE_INVALID;
    if (a->type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    return XR_SUCCESS;  // nobody to feel it
}

XrResult XRAPI_CALL xrStopHapticFeedback(XrSession handle, const XrHapticActionInfo* info) {
    return xrApplyHapticFeedback(handle, info, reinterpret_cast<const XrHapticBaseHeader*>(info));
}

}  // namespace fa::xrsim
