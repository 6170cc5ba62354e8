#pragma once
// The raw-API fixture of the simulator runtime's tests (xr_runtime_test.cpp,
// xr_profiles_test.cpp): an instance and a headless session through the real loader with the
// core validation layer, whose log must be empty when the test ends.
#include <gtest/gtest.h>

#include <openxr/openxr.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <vector>

#include "command_support.h"
#include "recording_io.h"
#include "xr_raw_api.h"
#include "xr_test_support.h"

namespace fa {

class XrRuntime : public testing_support::ScratchDirTest {
protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        recording = testing_support::standingRecording(8);
        writeRecording(path("rec.csv"), recording);
        testing_support::useSimulatorRuntime(dir / "validation.txt", path("rec.csv"));
    }
    void TearDown() override {
        if (instance != XR_NULL_HANDLE) {
            EXPECT_EQ(xrDestroyInstance(instance), XR_SUCCESS);
        }
        if (checkValidation) {
            EXPECT_EQ(testing_support::validationMessages(dir / "validation.txt"), "");
        }
        ScratchDirTest::TearDown();
    }

    void createInstance(std::vector<const char*> extensions = {XR_MND_HEADLESS_EXTENSION_NAME,
                                                               XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME}) {
        XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
        std::snprintf(info.applicationInfo.applicationName, sizeof info.applicationInfo.applicationName, "xr_runtime_test");
        info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
        info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
        info.enabledExtensionNames = extensions.data();
        XR_OK(xrCreateInstance(&info, &instance));
        XrSystemGetInfo systemInfo{XR_TYPE_SYSTEM_GET_INFO};
        systemInfo.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
        XR_OK(xrGetSystem(instance, &systemInfo, &system));
    }
    XrPath toPath(const char* text) {
        XrPath p = XR_NULL_PATH;
        EXPECT_EQ(xrStringToPath(instance, text, &p), XR_SUCCESS) << text;
        return p;
    }
    // The primary stereo configuration's views, asked for the two-call way: the count, then the views.
    std::vector<XrViewConfigurationView> stereoViews() {
        uint32_t n = 0;
        EXPECT_EQ(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &n,
                                                    nullptr),
                  XR_SUCCESS);
        std::vector<XrViewConfigurationView> views(n, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
        EXPECT_EQ(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, n, &n,
                                                    views.data()),
                  XR_SUCCESS);
        return views;
    }
    void createSession() { XR_OK(testing_support::createSessionWithStage(instance, system, nullptr, session, stage)); }
    // Every queued event; session states in `states`, other events counted by type.
    void poll() {
        for (;;) {
            XrEventDataBuffer e{XR_TYPE_EVENT_DATA_BUFFER};
            const XrResult r = xrPollEvent(instance, &e);
            ASSERT_TRUE(r == XR_SUCCESS || r == XR_EVENT_UNAVAILABLE) << r;
            if (r == XR_EVENT_UNAVAILABLE) return;
            if (e.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
                const XrSessionState state = reinterpret_cast<XrEventDataSessionStateChanged&>(e).state;
                states.push_back(state);
                if (state == XR_SESSION_STATE_READY) {
                    XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
                    begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                    XR_OK(xrBeginSession(session, &begin));
                }
                if (state == XR_SESSION_STATE_STOPPING) {
                    XR_OK(xrEndSession(session));
                }
            } else {
                ++otherEvents[e.type];
                if (e.type == XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX)
                    connectedRoles.insert(reinterpret_cast<XrEventDataViveTrackerConnectedHTCX&>(e).paths->rolePath);
            }
        }
    }
    bool has(XrSessionState s) const { return std::find(states.begin(), states.end(), s) != states.end(); }
    XrFrameState frame() {
        XrFrameState state{XR_TYPE_FRAME_STATE};
        EXPECT_EQ(xrWaitFrame(session, nullptr, &state), XR_SUCCESS);
        EXPECT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
        return state;
    }
    void endFrame(XrTime time) {
        XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
        end.displayTime = time;
        end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        EXPECT_EQ(xrEndFrame(session, &end), XR_SUCCESS);
    }
    XrSpaceLocation locate(XrSpace space, XrTime time) {
        XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
        EXPECT_EQ(xrLocateSpace(space, stage, time, &location), XR_SUCCESS);
        return location;
    }

    Recording recording;
    XrInstance instance = XR_NULL_HANDLE;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    XrSession session = XR_NULL_HANDLE;
    XrSpace stage = XR_NULL_HANDLE;
    std::vector<XrSessionState> states;
    std::map<XrStructureType, int> otherEvents;
    std::set<XrPath> connectedRoles;
    bool checkValidation = true;
};

}  // namespace fa
