// Spaces of the simulator runtime (spec §7): STAGE is the recording's stage space, LOCAL the
// HMD's first pose turned upright, VIEW the HMD; action spaces follow the device their action
// is bound to. A device without a row at the frame shown at the asked time is not located.
#include <algorithm>

#include "sim_functions.h"
#include "sim_pointing.h"

namespace fa::xrsim {
namespace {

// The aim pose of a controller: sim_pointing.h's kSimAimInGrip, which the pointing user aims by.
const Pose& kAimInGrip = kSimAimInGrip;

constexpr XrSpaceLocationFlags kLocated = XR_SPACE_LOCATION_POSITION_VALID_BIT |
                                          XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
constexpr XrSpaceLocationFlags kTracked = XR_SPACE_LOCATION_POSITION_TRACKED_BIT |
                                          XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT;

bool validPose(const XrPosef& p) {
    const XrQuaternionf& q = p.orientation;
    const float n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    return std::abs(n - 1.0f) < 1e-2f;  // the spec's "unit" with the slack of float input
}

}  // namespace

std::optional<Pose> spaceInStage(const Space& space, XrTime time, bool& out_tracked) {
    const Session& s = *space.session;
    out_tracked = false;
    if (space.kind == SpaceKind::Reference) {
        switch (space.referenceType) {
            case XR_REFERENCE_SPACE_TYPE_STAGE: return space.offset;
            case XR_REFERENCE_SPACE_TYPE_LOCAL: return compose(s.localInStage, space.offset);
            case XR_REFERENCE_SPACE_TYPE_VIEW: {
                const SimSample* head = sampleAt(s, s.frameAt(time), UserPath::Head);
                if (!head) return std::nullopt;
                out_tracked = true;
                return compose(head->pose, space.offset);
            }
            default: return std::nullopt;
        }
    }
    const std::vector<Binding>* bindings = bindingsOf(s, space.action);
    if (!bindings) return std::nullopt;
    const XrPath sub = space.subactionPath;
    for (const Binding& b : *bindings) {
        if (b.source != InputSource::GripPose && b.source != InputSource::AimPose) continue;
        if (sub != XR_NULL_PATH && s.instance->paths[sub] != userPathText(b.role)) continue;
        // The first binding that matches is the one the action space follows (spec §11.5:
        // without a subaction path the runtime picks one).
        const SimSample* sample = sampleAt(s, s.frameAt(time), b.role);
        if (!sample) return std::nullopt;
        out_tracked = true;
        const Pose device = b.source == InputSource::AimPose ? compose(sample->pose, kAimInGrip) : sample->pose;
        return compose(device, space.offset);
    }
    return std::nullopt;
}

XrResult XRAPI_CALL xrEnumerateReferenceSpaces(XrSession handle, uint32_t capacity, uint32_t* count,
                                               XrReferenceSpaceType* spaces) {
    std::lock_guard guard(runtime().lock);
    if (!runtime().sessions.find(handle)) return XR_ERROR_HANDLE_INVALID;
    static constexpr XrReferenceSpaceType kTypes[] = {XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL,
                                                      XR_REFERENCE_SPACE_TYPE_STAGE};
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    const uint32_t n = runtime().sessions.find(handle)->instance->noStage ? 2 : 3;
    *count = n;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < n) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!spaces) return XR_ERROR_VALIDATION_FAILURE;
    std::copy(std::begin(kTypes), std::begin(kTypes) + n, spaces);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrCreateReferenceSpace(XrSession handle, const XrReferenceSpaceCreateInfo* info, XrSpace* out) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || !out || info->type != XR_TYPE_REFERENCE_SPACE_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (info->referenceSpaceType != XR_REFERENCE_SPACE_TYPE_VIEW &&
        info->referenceSpaceType != XR_REFERENCE_SPACE_TYPE_LOCAL &&
        info->referenceSpaceType != XR_REFERENCE_SPACE_TYPE_STAGE)
        return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
    if (info->referenceSpaceType == XR_REFERENCE_SPACE_TYPE_STAGE && s->instance->noStage)
        return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
    if (!validPose(info->poseInReferenceSpace)) return XR_ERROR_POSE_INVALID;
    auto space = std::make_unique<Space>();
    space->session = s;
    space->kind = SpaceKind::Reference;
    space->referenceType = info->referenceSpaceType;
    space->offset = poseFromXr(info->poseInReferenceSpace);
    *out = toHandle<XrSpace>(runtime().spaces.add(std::move(space)));
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrGetReferenceSpaceBoundsRect(XrSession handle, XrReferenceSpaceType type, XrExtent2Df* bounds) {
    std::lock_guard guard(runtime().lock);
    if (!runtime().sessions.find(handle)) return XR_ERROR_HANDLE_INVALID;
    if (!bounds) return XR_ERROR_VALIDATION_FAILURE;
    if (type != XR_REFERENCE_SPACE_TYPE_STAGE || runtime().sessions.find(handle)->instance->noStage) {
        *bounds = {0, 0};
        return XR_SPACE_BOUNDS_UNAVAILABLE;
    }
    *bounds = {4.0f, 4.0f};  // a 4 m by 4 m play area, room enough for the walk-in
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrCreateActionSpace(XrSession handle, const XrActionSpaceCreateInfo* info, XrSpace* out) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || !out || info->type != XR_TYPE_ACTION_SPACE_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    const Action* action = runtime().actions.find(info->action);
    if (!action) return XR_ERROR_HANDLE_INVALID;
    if (action->type != XR_ACTION_TYPE_POSE_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    const auto& subs = action->subactionPaths;
    if (info->subactionPath != XR_NULL_PATH &&
        std::find(subs.begin(), subs.end(), info->subactionPath) == subs.end())
        return XR_ERROR_PATH_UNSUPPORTED;
    if (!validPose(info->poseInActionSpace)) return XR_ERROR_POSE_INVALID;
    auto space = std::make_unique<Space>();
    space->session = s;
    space->kind = SpaceKind::Action;
    space->action = action;
    space->subactionPath = info->subactionPath;
    space->offset = poseFromXr(info->poseInActionSpace);
    *out = toHandle<XrSpace>(runtime().spaces.add(std::move(space)));
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrDestroySpace(XrSpace handle) {
    std::lock_guard guard(runtime().lock);
    if (!runtime().spaces.find(handle)) return XR_ERROR_HANDLE_INVALID;
    runtime().spaces.remove(handle);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrLocateSpace(XrSpace spaceHandle, XrSpace baseHandle, XrTime time, XrSpaceLocation* location) {
    std::lock_guard guard(runtime().lock);
    const Space* space = runtime().spaces.find(spaceHandle);
    const Space* base = runtime().spaces.find(baseHandle);
    if (!space || !base) return XR_ERROR_HANDLE_INVALID;
    if (!location || location->type != XR_TYPE_SPACE_LOCATION) return XR_ERROR_VALIDATION_FAILURE;
    if (time <= 0) return XR_ERROR_TIME_INVALID;
    // A velocity in the chain is answered with "no velocity known".
    for (auto* next = static_cast<XrBaseOutStructure*>(location->next); next; next = next->next)
        if (next->type == XR_TYPE_SPACE_VELOCITY) reinterpret_cast<XrSpaceVelocity*>(next)->velocityFlags = 0;
    bool spaceTracked = false, baseTracked = false;
    const std::optional<Pose> a = spaceInStage(*space, time, spaceTracked);
    const std::optional<Pose> b = spaceInStage(*base, time, baseTracked);
    location->locationFlags = 0;
    location->pose = poseToXr(Pose{});
    if (!a || !b) return XR_SUCCESS;
    location->pose = poseToXr(compose(inverse(*b), *a));
    location->locationFlags = kLocated | ((spaceTracked || baseTracked) ? kTracked : 0);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrLocateViews(XrSession handle, const XrViewLocateInfo* info, XrViewState* state,
                                  uint32_t capacity, uint32_t* count, XrView* views) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || !state || !count || info->type != XR_TYPE_VIEW_LOCATE_INFO || state->type != XR_TYPE_VIEW_STATE)
        return XR_ERROR_VALIDATION_FAILURE;
    if (info->viewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
        return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    const Space* base = runtime().spaces.find(info->space);
    if (!base) return XR_ERROR_HANDLE_INVALID;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    *count = 2;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!views) return XR_ERROR_VALIDATION_FAILURE;
    Space head;
    head.session = s;
    head.referenceType = XR_REFERENCE_SPACE_TYPE_VIEW;
    bool headTracked = false, baseTracked = false;
    const std::optional<Pose> h = spaceInStage(head, info->displayTime, headTracked);
    const std::optional<Pose> b = spaceInStage(*base, info->displayTime, baseTracked);
    state->viewStateFlags = (h && b) ? kLocated | kTracked : 0;
    constexpr double kHalfIpd = 0.032;  // metres, an average adult's
    for (uint32_t eye = 0; eye < 2; ++eye) {
        if (views[eye].type != XR_TYPE_VIEW) return XR_ERROR_VALIDATION_FAILURE;
        const Pose eyeInHead{Vec3(eye == 0 ? -kHalfIpd : kHalfIpd, 0, 0), Quat(1, 0, 0, 0)};
        views[eye].pose = poseToXr((h && b) ? compose(inverse(*b), compose(*h, eyeInHead)) : Pose{});
        // About a VIVE's field of view: 50 degrees each way to the side, 55 up and down.
        views[eye].fov = {-0.87f, 0.87f, 0.96f, -0.96f};
    }
    return XR_SUCCESS;
}

}  // namespace fa::xrsim
