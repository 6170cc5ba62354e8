// The session of the simulator runtime: its state machine (spec §9.3), the frame loop and the
// pacing of the playback.
//
// Pacing (FITTED_AVATARS_SIM_PACE):
//   realtime (default)  xrWaitFrame blocks until the next 90 Hz display period; the recording
//                       plays against the clock and the application sees whatever frame of it
//                       is current at each predicted display time.
//   fast                xrWaitFrame does not block; each predicted display time is the next
//                       frame of the recording, so the application sees every recorded sample
//                       once, in order, as fast as it goes.
//   irregular           as fast, but some frames come late by one or two display periods:
//                       the recorded frames between are skipped, as a loaded compositor does.
// When the recording has been played to its end the runtime ends the session: FOCUSED ->
// VISIBLE -> SYNCHRONIZED -> STOPPING, and after xrEndSession IDLE -> EXITING.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "sim_functions.h"

namespace fa::xrsim {
namespace {

std::int64_t monotonicNs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The first pose of the HMD, turned upright: the LOCAL space's origin.
Pose firstUprightHead(const Playback& playback) {
    for (const auto& frame : playback.frames) {
        if (const auto& head = frame[static_cast<int>(UserPath::Head)]) {
            Vec3 forward = forwardOf(head->pose);
            forward.y = 0;
            if (glm::length(forward) < 1e-6) forward = Vec3(0, 0, -1);
            return {head->pose.position, shortestArc(Vec3(0, 0, -1), forward)};
        }
    }
    return {};
}

// The way down from a running state to STOPPING (spec §9.3).
void stop(Session& s, XrTime time) {
    if (s.state == XR_SESSION_STATE_FOCUSED) s.setState(XR_SESSION_STATE_VISIBLE, time);
    if (s.state == XR_SESSION_STATE_VISIBLE) s.setState(XR_SESSION_STATE_SYNCHRONIZED, time);
    if (s.state == XR_SESSION_STATE_SYNCHRONIZED) s.setState(XR_SESSION_STATE_STOPPING, time);
}

// Irregular pacing: of every twenty frames, thirteen come on time, four late by one display
// period and two by two (the recording's frames in the skipped periods are never shown), and
// one early, half a period after the last, still showing the last recorded frame; in an
// order that looks random and is the same every run.
int irregularStep(Session& s) {
    static constexpr int kSteps[20] = {0, 0, 1, 0, -1, 0, 2, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1};
    return kSteps[s.waits++ % 20];
}

bool playedToTheEnd(const Session& s) {
    const Playback& p = *s.instance->playback;
    if (s.instance->pacing != Pacing::RealTime) return s.nextFrame >= static_cast<int>(p.frames.size());
    return p.frames.empty() || s.lastPredicted - s.epochNs >= p.frameOffsetNs.back();
}

Session* findSession(XrSession handle) { return runtime().sessions.find(handle); }

// What ending or asking to end a session needs first: a live handle (else HANDLE_INVALID)
// whose session was begun and not yet ended (else SESSION_NOT_RUNNING); `act` then runs on it
// under the runtime's lock.
template <typename Act>
XrResult onRunningSession(XrSession handle, Act act) {
    std::lock_guard guard(runtime().lock);
    Session* s = findSession(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    return act(*s);
}

}  // namespace

void Session::setState(XrSessionState next, XrTime time) {
    state = next;
    XrEventDataSessionStateChanged event{XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED};
    event.session = toHandle<XrSession>(this);
    event.state = next;
    event.time = time;
    instance->queue(&event, sizeof event);
}

int Session::frameAt(XrTime time) const {
    const Playback& p = *instance->playback;
    if (p.frames.empty()) return -1;
    const std::int64_t offset = time - epochNs;
    // Past the last frame by more than a display period, the room is empty.
    if (offset > p.frameOffsetNs.back() + kFramePeriodNs) return -1;
    return p.frameAt(offset);
}

const SimSample* sampleAt(const Session& session, int frame, UserPath role) {
    const Playback& p = *session.instance->playback;
    if (frame < 0 || frame >= static_cast<int>(p.frames.size())) return nullptr;
    const auto& slot = p.frames[frame][static_cast<int>(role)];
    return slot ? &*slot : nullptr;
}

XrResult XRAPI_CALL xrCreateSession(XrInstance instanceHandle, const XrSessionCreateInfo* info, XrSession* out) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = runtime().instances.find(instanceHandle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    if (!info || !out || info->type != XR_TYPE_SESSION_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (instance->session) return XR_ERROR_LIMIT_REACHED;
    auto session = std::make_unique<Session>();
    session->instance = instance;
    // A Vulkan session (XR_KHR_vulkan_enable2), or with no binding a headless one, which
    // needs XR_MND_headless.
    const XrResult bound = bindVulkan(*instance, info->next, *session);
    if (XR_FAILED(bound)) return bound;
    if (bound == XR_EVENT_UNAVAILABLE && !instance->headlessEnabled) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    session->localInStage = firstUprightHead(*instance->playback);
    Session* s = runtime().sessions.add(std::move(session));
    instance->session = s;
    const XrTime now = monotonicNs();
    s->setState(XR_SESSION_STATE_IDLE, now);
    s->setState(XR_SESSION_STATE_READY, now);
    if (instance->trackersEnabled) {
        for (XrViveTrackerPathsHTCX& paths : instance->trackerPaths) {
            XrEventDataViveTrackerConnectedHTCX event{XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX};
            event.paths = &paths;
            instance->queue(&event, sizeof event);
        }
    }
    *out = toHandle<XrSession>(s);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrDestroySession(XrSession handle) {
    std::lock_guard guard(runtime().lock);
    Session* s = findSession(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    for (auto it = runtime().spaces.objects.begin(); it != runtime().spaces.objects.end();)
        it = it->second->session == s ? runtime().spaces.objects.erase(it) : std::next(it);
    if (!s->headless())
        logLine(std::to_string(s->depthViews) + " of " + std::to_string(s->projectionViews) +
                " projection views came with a depth image (XR_KHR_composition_layer_depth)");
    destroySwapchains(*s);
    unbindVulkan(*s);
    s->instance->session = nullptr;
    // Events about a session must not outlive it (spec §9.1: the handle would dangle).
    auto& events = s->instance->events;
    for (auto it = events.begin(); it != events.end();) {
        const auto* changed = reinterpret_cast<const XrEventDataSessionStateChanged*>(&*it);
        it = (it->type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED && changed->session == handle) ? events.erase(it)
                                                                                                  : std::next(it);
    }
    runtime().sessions.remove(s);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrBeginSession(XrSession handle, const XrSessionBeginInfo* info) {
    std::lock_guard guard(runtime().lock);
    Session* s = findSession(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || info->type != XR_TYPE_SESSION_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
        return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (s->running) return XR_ERROR_SESSION_RUNNING;
    if (s->state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
    s->running = true;
    // Fast pacing keeps times small and exact: the first frame is shown at 1 s.
    s->epochNs = s->instance->pacing == Pacing::Fast ? 1'000'000'000 : monotonicNs() + 2 * kFramePeriodNs;
    s->lastPredicted = s->epochNs - kFramePeriodNs;
    // A simulated user is always wearing the headset: the session goes straight on to FOCUSED.
    s->setState(XR_SESSION_STATE_SYNCHRONIZED, s->lastPredicted);
    s->setState(XR_SESSION_STATE_VISIBLE, s->lastPredicted);
    s->setState(XR_SESSION_STATE_FOCUSED, s->lastPredicted);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrEndSession(XrSession handle) {
    return onRunningSession(handle, [](Session& s) {
        if (s.state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
        s.running = false;
        s.waited = s.begun = false;
        s.setState(XR_SESSION_STATE_IDLE, s.lastPredicted);
        // Stopping is only ever the end here: the recording is over or the application asked.
        s.setState(XR_SESSION_STATE_EXITING, s.lastPredicted);
        return XR_SUCCESS;
    });
}

XrResult XRAPI_CALL xrRequestExitSession(XrSession handle) {
    return onRunningSession(handle, [](Session& s) {
        s.exitRequested = true;
        s.endQueued = true;
        stop(s, s.lastPredicted);
        return XR_SUCCESS;
    });
}

XrResult XRAPI_CALL xrWaitFrame(XrSession handle, const XrFrameWaitInfo* info, XrFrameState* state) {
    std::int64_t sleepUntil = 0;
    {
        std::lock_guard guard(runtime().lock);
        Session* s = findSession(handle);
        if (!s) return XR_ERROR_HANDLE_INVALID;
        if ((info && info->type != XR_TYPE_FRAME_WAIT_INFO) || !state || state->type != XR_TYPE_FRAME_STATE)
            return XR_ERROR_VALIDATION_FAILURE;
        if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
        const Playback& p = *s->instance->playback;
        XrTime predicted = 0;
        const int step = s->instance->pacing == Pacing::Irregular ? irregularStep(*s) : 0;
        const bool more = s->nextFrame < static_cast<int>(p.frames.size());
        // Early: halfway to the next recorded frame (at most half a period), the last one shown again.
        const XrTime halfway =
            more ? std::min(s->lastPredicted + kFramePeriodNs / 2,
                            s->lastPredicted + (s->epochNs + p.frameOffsetNs[s->nextFrame] - s->lastPredicted) / 2)
                 : 0;
        if (step < 0 && s->currentFrame >= 0 && more && halfway > s->lastPredicted) {
            predicted = halfway;
        } else if (s->instance->pacing != Pacing::RealTime) {
            s->nextFrame += std::max(step, 0);
            if (s->nextFrame < static_cast<int>(p.frames.size())) {
                s->currentFrame = s->nextFrame++;
                predicted = s->epochNs + p.frameOffsetNs[s->currentFrame];
            } else {
                s->currentFrame = -1;
                predicted = s->lastPredicted + kFramePeriodNs;
            }
        } else {
            const std::int64_t now = monotonicNs();
            const std::int64_t periods = now > s->epochNs ? (now - s->epochNs) / kFramePeriodNs + 1 : 0;
            predicted = std::max<std::int64_t>(s->epochNs + periods * kFramePeriodNs, s->lastPredicted + kFramePeriodNs);
            sleepUntil = predicted - kFramePeriodNs;
            s->currentFrame = s->frameAt(predicted);
        }
        s->lastPredicted = predicted;
        s->waited = true;
        announceReconnects(*s);
        state->predictedDisplayTime = predicted;
        state->predictedDisplayPeriod = kFramePeriodNs;
        // Throttled (renderEvery): paced, the playback frame decides, so that the frames kept as
        // pictures (framesEvery, a multiple) are drawn ones, and past the playback the period;
        // in real time, where a slow application skips frames, the count of frames waited.
        ++s->framesWaited;
        const std::int64_t frame = s->instance->pacing == Pacing::RealTime ? s->framesWaited - 1
                                   : s->currentFrame >= 0                 ? s->currentFrame
                                                                          : (predicted - s->epochNs) / kFramePeriodNs;
        state->shouldRender = (s->state == XR_SESSION_STATE_VISIBLE || s->state == XR_SESSION_STATE_FOCUSED) &&
                              frame % s->instance->renderEvery == 0;
    }
    // Real time: block, outside the lock, until the frame before the predicted one is shown.
    if (sleepUntil > 0) {
        const std::int64_t wait = sleepUntil - monotonicNs();
        if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
    }
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrBeginFrame(XrSession handle, const XrFrameBeginInfo* info) {
    std::lock_guard guard(runtime().lock);
    Session* s = findSession(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (info && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (!s->waited) return XR_ERROR_CALL_ORDER_INVALID;
    s->waited = false;
    if (s->begun) return XR_FRAME_DISCARDED;  // the previous frame was never ended
    s->begun = true;
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrEndFrame(XrSession handle, const XrFrameEndInfo* info) {
    std::lock_guard guard(runtime().lock);
    Session* s = findSession(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || info->type != XR_TYPE_FRAME_END_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (!s->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (!s->begun) return XR_ERROR_CALL_ORDER_INVALID;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE) return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
    if (const XrResult r = submitLayers(*s, *info); XR_FAILED(r)) return r;
    s->begun = false;
    if (!s->endQueued && playedToTheEnd(*s)) {
        s->endQueued = true;
        s->exitRequested = true;
        logLine("the recording has been played to its end; ending the session");
        stop(*s, s->lastPredicted);
    }
    return XR_SUCCESS;
}

}  // namespace fa::xrsim
