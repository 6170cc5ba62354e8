// The simulator runtime (engine/xr_simulator) through the real loader and the core validation
// layer, by the raw OpenXR API: negotiation, extensions, the session's states, frames paced
// by the recording, spaces, actions and the VIVE trackers.
#include <gtest/gtest.h>

#include <openxr/openxr.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "command_support.h"
#include "recording_io.h"
#include "xr_raw_api.h"
#include "xr_runtime_fixture.h"
#include "xr_test_support.h"

namespace fa {
namespace {

using namespace testing_support;

constexpr XrSpaceLocationFlags kTracked = XR_SPACE_LOCATION_POSITION_VALID_BIT |
                                          XR_SPACE_LOCATION_ORIENTATION_VALID_BIT |
                                          XR_SPACE_LOCATION_POSITION_TRACKED_BIT |
                                          XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT;

TEST_F(XrRuntime, OffersTheExtensionsTheApplicationUses) {
    uint32_t count = 0;
    XR_OK(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr));
    std::vector<XrExtensionProperties> props(count, {XR_TYPE_EXTENSION_PROPERTIES});
    XR_OK(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, props.data()));
    std::set<std::string> names;
    for (const auto& p : props) names.insert(p.extensionName);
    for (const char* e : {"XR_MND_headless", "XR_HTCX_vive_tracker_interaction", "XR_KHR_vulkan_enable2",
                          "XR_EXT_debug_utils"})
        EXPECT_TRUE(names.count(e)) << e;
    createInstance();
    XrInstanceProperties ip{XR_TYPE_INSTANCE_PROPERTIES};
    XR_OK(xrGetInstanceProperties(instance, &ip));
    EXPECT_STREQ(ip.runtimeName, "fitted-avatars simulator");
    // The recommended view size: the small default, FITTED_AVATARS_SIM_VIEW otherwise.
    const std::vector<XrViewConfigurationView> v = stereoViews();
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0].recommendedImageRectWidth, 320u);
    EXPECT_EQ(v[0].recommendedImageRectHeight, 360u);
}

TEST_F(XrRuntime, ViewSizeFromTheEnvironment) {
    {
        const testing_support::ScopedEnv view("FITTED_AVATARS_SIM_VIEW", "640x480");
        createInstance();
    }
    const std::vector<XrViewConfigurationView> v = stereoViews();
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[1].recommendedImageRectWidth, 640u);
    EXPECT_EQ(v[1].recommendedImageRectHeight, 480u);
}

TEST_F(XrRuntime, HeadlessSessionNeedsTheExtension) {
    createInstance({});
    XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
    info.systemId = system;
    EXPECT_EQ(xrCreateSession(instance, &info, &session), XR_ERROR_GRAPHICS_DEVICE_INVALID);
    // The layer says so too: no graphics binding without XR_MND_headless is its VUID.
    EXPECT_NE(validationMessages(dir / "validation.txt").find("VUID-xrCreateSession-next-parameter"), std::string::npos);
    checkValidation = false;
}

TEST_F(XrRuntime, PathsRoundTripAndMalformedOnesAreRefused) {
    createInstance();
    const XrPath p = toPath("/user/hand/left");
    EXPECT_EQ(toPath("/user/hand/left"), p);
    char text[64];
    uint32_t n = 0;
    XR_OK(xrPathToString(instance, p, sizeof text, &n, text));
    EXPECT_STREQ(text, "/user/hand/left");
    EXPECT_EQ(n, std::strlen("/user/hand/left") + 1);
    XrPath bad = XR_NULL_PATH;
    EXPECT_EQ(xrStringToPath(instance, "/user/Hand", &bad), XR_ERROR_PATH_FORMAT_INVALID);
    EXPECT_EQ(xrStringToPath(instance, "/user//hand", &bad), XR_ERROR_PATH_FORMAT_INVALID);
    EXPECT_EQ(xrStringToPath(instance, "/user/hand/", &bad), XR_ERROR_PATH_FORMAT_INVALID);
}

// The heart of fast pacing: every recorded sample, in order, once, at its own time; a device
// without a row at a frame is not located then; the session ends when the recording does.
TEST_F(XrRuntime, FastPacingPlaysEveryFrameOnceThenEndsTheSession) {
    createInstance();
    createSession();
    XrSpace view = XR_NULL_HANDLE;
    XR_OK(createReferenceSpace(session, XR_REFERENCE_SPACE_TYPE_VIEW, view));
    poll();
    ASSERT_EQ(states, (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY,
                                                   XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE,
                                                   XR_SESSION_STATE_FOCUSED}));
    std::vector<XrTime> times;
    for (int f = 0; !has(XR_SESSION_STATE_STOPPING); ++f) {
        ASSERT_LT(f, 20) << "the runtime never ended the session";
        const XrFrameState state = frame();
        times.push_back(state.predictedDisplayTime);
        const XrSpaceLocation head = locate(view, state.predictedDisplayTime);
        ASSERT_EQ(head.locationFlags, kTracked) << "frame " << f;
        EXPECT_NEAR(head.pose.position.x, 0.001 * f, 1e-6) << "frame " << f;
        EXPECT_NEAR(head.pose.position.y, 1.6, 1e-6);
        if (f == 0) {
            // The eyes 64 mm apart about the head, along its +X.
            XrViewLocateInfo info{XR_TYPE_VIEW_LOCATE_INFO};
            info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
            info.displayTime = state.predictedDisplayTime;
            info.space = stage;
            XrViewState viewState{XR_TYPE_VIEW_STATE};
            std::vector<XrView> eyes(2, {XR_TYPE_VIEW});
            uint32_t n = 0;
            XR_OK(xrLocateViews(session, &info, &viewState, 2, &n, eyes.data()));
            EXPECT_EQ(viewState.viewStateFlags, kTracked);
            EXPECT_NEAR(eyes[1].pose.position.x - eyes[0].pose.position.x, 0.064, 1e-3);
            EXPECT_NEAR(eyes[0].pose.position.y, 1.6, 1e-6);
            // LOCAL: the HMD's first pose, upright, so the head starts at its origin.
            XrSpace local = XR_NULL_HANDLE;
            XR_OK(createReferenceSpace(session, XR_REFERENCE_SPACE_TYPE_LOCAL, local));
            XrSpaceLocation inLocal{XR_TYPE_SPACE_LOCATION};
            XR_OK(xrLocateSpace(view, local, state.predictedDisplayTime, &inLocal));
            EXPECT_NEAR(inLocal.pose.position.y, 0.0, 1e-6);
            EXPECT_NEAR(inLocal.pose.position.x, 0.0, 1e-6);
            XR_OK(xrDestroySpace(local));
        }
        endFrame(state.predictedDisplayTime);
        poll();
    }
    ASSERT_EQ(times.size(), recording.frames.size());
    for (size_t f = 1; f < times.size(); ++f)
        EXPECT_NEAR((times[f] - times[0]) * 1e-9, recording.frames[f].time - recording.frames[0].time, 1e-9);
    EXPECT_EQ(states.back(), XR_SESSION_STATE_EXITING);
    const std::vector<XrSessionState> tail(states.end() - 5, states.end());
    EXPECT_EQ(tail, (std::vector<XrSessionState>{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED,
                                                 XR_SESSION_STATE_STOPPING, XR_SESSION_STATE_IDLE,
                                                 XR_SESSION_STATE_EXITING}));
    XR_OK(xrDestroySession(session));
    session = XR_NULL_HANDLE;
}

TEST_F(XrRuntime, ActionsTrackersAndDropouts) {
    createInstance();
    createSession();
    XrActionSetCreateInfo setInfo{XR_TYPE_ACTION_SET_CREATE_INFO};
    std::strcpy(setInfo.actionSetName, "test");
    std::strcpy(setInfo.localizedActionSetName, "Test");
    XrActionSet set = XR_NULL_HANDLE;
    XR_OK(xrCreateActionSet(instance, &setInfo, &set));
    const XrPath hands[2] = {toPath("/user/hand/left"), toPath("/user/hand/right")};
    const XrPath roles[3] = {toPath("/user/vive_tracker_htcx/role/waist"), toPath("/user/vive_tracker_htcx/role/left_foot"),
                             toPath("/user/vive_tracker_htcx/role/right_foot")};
    auto action = [&](const char* name, XrActionType type, const XrPath* subs, uint32_t n) {
        XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
        std::strcpy(info.actionName, name);
        std::strcpy(info.localizedActionName, name);
        info.actionType = type;
        info.countSubactionPaths = n;
        info.subactionPaths = subs;
        XrAction a = XR_NULL_HANDLE;
        EXPECT_EQ(xrCreateAction(set, &info, &a), XR_SUCCESS) << name;
        return a;
    };
    const XrAction grip = action("grip", XR_ACTION_TYPE_POSE_INPUT, hands, 2);
    const XrAction click = action("click", XR_ACTION_TYPE_BOOLEAN_INPUT, hands, 2);
    const XrAction value = action("value", XR_ACTION_TYPE_FLOAT_INPUT, hands, 2);
    const XrAction puck = action("puck", XR_ACTION_TYPE_POSE_INPUT, roles, 3);
    auto suggest = [&](const char* profile, std::vector<std::pair<XrAction, const char*>> list) {
        std::vector<XrActionSuggestedBinding> b;
        for (auto& [a, p] : list) b.push_back({a, toPath(p)});
        XrInteractionProfileSuggestedBinding s{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
        s.interactionProfile = toPath(profile);
        s.countSuggestedBindings = static_cast<uint32_t>(b.size());
        s.suggestedBindings = b.data();
        return xrSuggestInteractionProfileBindings(instance, &s);
    };
    EXPECT_EQ(suggest("/interaction_profiles/khr/simple_controller",
                      {{grip, "/user/hand/left/input/grip/pose"}, {click, "/user/hand/left/input/select/click"}}),
              XR_SUCCESS);
    EXPECT_EQ(suggest("/interaction_profiles/htc/vive_controller",
                      {{grip, "/user/hand/left/input/grip/pose"}, {grip, "/user/hand/right/input/grip/pose"},
                       {click, "/user/hand/left/input/trigger/click"}, {click, "/user/hand/right/input/trigger/click"},
                       {value, "/user/hand/right/input/trigger/value"}}),
              XR_SUCCESS);
    EXPECT_EQ(suggest("/interaction_profiles/htc/vive_controller", {{click, "/user/hand/left/input/x/click"}}),
              XR_ERROR_PATH_UNSUPPORTED);  // no X button on a wand
    EXPECT_EQ(suggest("/interaction_profiles/htc/vive_tracker_htcx",
                      {{puck, "/user/vive_tracker_htcx/role/waist/input/grip/pose"},
                       {puck, "/user/vive_tracker_htcx/role/left_foot/input/grip/pose"},
                       {puck, "/user/vive_tracker_htcx/role/right_foot/input/grip/pose"}}),
              XR_SUCCESS);
    XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
    attach.countActionSets = 1;
    attach.actionSets = &set;
    XR_OK(xrAttachSessionActionSets(session, &attach));
    XrInteractionProfileState current{XR_TYPE_INTERACTION_PROFILE_STATE};
    XR_OK(xrGetCurrentInteractionProfile(session, hands[0], &current));
    EXPECT_EQ(current.interactionProfile, toPath("/interaction_profiles/htc/vive_controller"));  // preferred

    auto space = [&](XrAction a, XrPath sub) {
        XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
        info.action = a;
        info.subactionPath = sub;
        info.poseInActionSpace.orientation.w = 1;
        XrSpace s = XR_NULL_HANDLE;
        EXPECT_EQ(xrCreateActionSpace(session, &info, &s), XR_SUCCESS);
        return s;
    };
    const XrSpace left = space(grip, hands[0]), right = space(grip, hands[1]);
    const XrSpace leftFoot = space(puck, roles[1]), waist = space(puck, roles[0]);

    PFN_xrEnumerateViveTrackerPathsHTCX enumerate = nullptr;
    XR_OK(xrGetInstanceProcAddr(instance, "xrEnumerateViveTrackerPathsHTCX", reinterpret_cast<PFN_xrVoidFunction*>(&enumerate)));
    uint32_t trackers = 0;
    XR_OK(enumerate(instance, 0, &trackers, nullptr));
    EXPECT_EQ(trackers, 3u);

    poll();
    EXPECT_EQ(otherEvents[XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX], 3);
    EXPECT_EQ(connectedRoles, (std::set<XrPath>{roles[0], roles[1], roles[2]}));
    EXPECT_EQ(otherEvents[XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED], 1);
    ASSERT_TRUE(has(XR_SESSION_STATE_FOCUSED));

    for (int f = 0; f < 8; ++f) {
        const XrFrameState state = frame();
        XrActiveActionSet active{set, XR_NULL_PATH};
        XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
        sync.countActiveActionSets = 1;
        sync.activeActionSets = &active;
        XR_OK(xrSyncActions(session, &sync));
        XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
        get.action = click;
        get.subactionPath = hands[1];
        XrActionStateBoolean pressed{XR_TYPE_ACTION_STATE_BOOLEAN};
        XR_OK(xrGetActionStateBoolean(session, &get, &pressed));
        EXPECT_TRUE(pressed.isActive);
        EXPECT_EQ(pressed.currentState, f >= 3 && f <= 5) << "frame " << f;
        EXPECT_EQ(pressed.changedSinceLastSync, f == 3 || f == 6) << "frame " << f;
        get.action = value;
        XrActionStateFloat amount{XR_TYPE_ACTION_STATE_FLOAT};
        XR_OK(xrGetActionStateFloat(session, &get, &amount));
        EXPECT_EQ(amount.currentState, (f >= 3 && f <= 5) ? 1.0f : 0.0f);
        get.subactionPath = hands[0];
        get.action = click;
        XR_OK(xrGetActionStateBoolean(session, &get, &pressed));
        EXPECT_FALSE(pressed.currentState);
        get.action = grip;
        XrActionStatePose poseState{XR_TYPE_ACTION_STATE_POSE};
        XR_OK(xrGetActionStatePose(session, &get, &poseState));
        EXPECT_TRUE(poseState.isActive);

        // Roles from the geometry: the controller on the HMD's left is /user/hand/left.
        const XrSpaceLocation l = locate(left, state.predictedDisplayTime);
        const XrSpaceLocation r = locate(right, state.predictedDisplayTime);
        EXPECT_EQ(l.locationFlags, kTracked);
        EXPECT_NEAR(l.pose.position.x, -0.3 + 0.001 * f, 1e-6);
        EXPECT_NEAR(r.pose.position.x, 0.3 + 0.001 * f, 1e-6);
        EXPECT_NEAR(locate(waist, state.predictedDisplayTime).pose.position.y, 1.0, 1e-6);
        const XrSpaceLocation foot = locate(leftFoot, state.predictedDisplayTime);
        if (f == 4) {
            EXPECT_EQ(foot.locationFlags, 0u) << "the left foot has no row at frame 4";
        } else {
            EXPECT_EQ(foot.locationFlags, kTracked) << "frame " << f;
            EXPECT_NEAR(foot.pose.position.x, -0.1 + 0.001 * f, 1e-6);
        }
        endFrame(state.predictedDisplayTime);
    }
}

TEST_F(XrRuntime, RequestExitSessionEndsIt) {
    createInstance();
    createSession();
    poll();
    const XrFrameState state = frame();
    endFrame(state.predictedDisplayTime);
    XR_OK(xrRequestExitSession(session));
    poll();
    EXPECT_EQ(states.back(), XR_SESSION_STATE_EXITING);
    EXPECT_EQ(xrWaitFrame(session, nullptr, nullptr), XR_ERROR_VALIDATION_FAILURE);  // caught by the layer
    checkValidation = false;  // that last call was wrong on purpose
}

TEST_F(XrRuntime, RealTimePacingWaitsForTheDisplay) {
    const testing_support::ScopedEnv pace("FITTED_AVATARS_SIM_PACE", "realtime");
    createInstance();
    createSession();
    poll();
    const auto start = std::chrono::steady_clock::now();
    XrTime last = 0;
    for (int f = 0; f < 6; ++f) {
        const XrFrameState state = frame();
        EXPECT_GT(state.predictedDisplayTime, last);
        last = state.predictedDisplayTime;
        endFrame(state.predictedDisplayTime);
    }
    // Six 90 Hz frames cannot pass in less than four periods (a lower bound, not a timing).
    EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(44));
}

// The validation log can fail a test: a call that breaks a valid-usage rule shows up in it.
TEST_F(XrRuntime, ValidationLayerIsListening) {
    createInstance();
    XrSystemProperties wrong{XR_TYPE_INSTANCE_PROPERTIES};  // the wrong structure type on purpose
    EXPECT_EQ(xrGetSystemProperties(instance, system, &wrong), XR_ERROR_VALIDATION_FAILURE);
    const std::string log = validationMessages(dir / "validation.txt");
    EXPECT_NE(log.find("VUID-XrSystemProperties-type-type"), std::string::npos) << log;
    checkValidation = false;
}

// FITTED_AVATARS_SIM_DROPOUT takes a device out of tracking for a while, as the headless
// simulated user's does: here the headset from 20 ms to 50 ms after the first frame, which is
// frames 2 to 4 of the 1/90 s frames; the application sees a VIEW space without valid bits.
TEST_F(XrRuntime, ADropoutFromTheEnvironmentUntracksThatRole) {
    {
        const testing_support::ScopedEnv dropout("FITTED_AVATARS_SIM_DROPOUT", "head:0.02:0.03");
        createInstance();
    }
    createSession();
    XrSpace view = XR_NULL_HANDLE;
    XR_OK(createReferenceSpace(session, XR_REFERENCE_SPACE_TYPE_VIEW, view));
    poll();
    for (int f = 0; f < 8; ++f) {
        const XrFrameState state = frame();
        const XrSpaceLocation head = locate(view, state.predictedDisplayTime);
        if (f >= 2 && f <= 4) {
            EXPECT_EQ(head.locationFlags, 0u) << "frame " << f;
        } else {
            EXPECT_EQ(head.locationFlags, kTracked) << "frame " << f;
            EXPECT_NEAR(head.pose.position.x, 0.001 * f, 1e-6) << "frame " << f;
        }
        endFrame(state.predictedDisplayTime);
    }
}

// With the simulator's variable `name` set to `value`, instance creation fails: the runtime says
// XR_ERROR_RUNTIME_FAILURE and why on stderr, and the loader passes on a failure.
void expectInstanceCreationFails(XrInstance& instance, const char* name, const std::string& value) {
    const testing_support::ScopedEnv setting(name, value);
    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::snprintf(info.applicationInfo.applicationName, sizeof info.applicationInfo.applicationName, "t");
    info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
    EXPECT_TRUE(XR_FAILED(xrCreateInstance(&info, &instance))) << name << "=" << value;
    instance = XR_NULL_HANDLE;
}

// A dropout list that is not ROLE:START:SECONDS fails instance creation, as a bad recording does.
TEST_F(XrRuntime, ABadDropoutListFailsInstanceCreation) {
    expectInstanceCreationFails(instance, "FITTED_AVATARS_SIM_DROPOUT", "elbow:1:2");
    checkValidation = false;  // the layer notes the failed creation
}

TEST_F(XrRuntime, ABadRecordingFailsInstanceCreation) {
    std::ofstream(path("bad.csv")) << "# fitted-avatars recording v1\nnot a header\n";
    expectInstanceCreationFails(instance, "FITTED_AVATARS_SIM_RECORDING", path("bad.csv"));
    checkValidation = false;  // the layer notes the failed creation
}

}  // namespace
}  // namespace fa
