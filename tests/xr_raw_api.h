#pragma once
// What the tests that drive the simulator runtime by the raw OpenXR API share (xr_runtime_test,
// xr_swapchain_test): XR_OK, which fails the test naming the call, and reference spaces and a
// session with its STAGE space made one way. Each helper returns the first XrResult that is not XR_SUCCESS, so that the
// caller's XR_OK reports it.
#include <gtest/gtest.h>

#include <openxr/openxr.h>

#define XR_OK(call) ASSERT_EQ((call), XR_SUCCESS) << #call

namespace fa::testing_support {

// The session's reference space of `type`, at that space's origin and upright.
inline XrResult createReferenceSpace(XrSession session, XrReferenceSpaceType type, XrSpace& out_space) {
    XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    info.referenceSpaceType = type;
    info.poseInReferenceSpace.orientation.w = 1;
    return xrCreateReferenceSpace(session, &info, &out_space);
}

// A session on `system` with `binding` (the graphics binding, first in the create info's next
// chain; null for XR_MND_headless), and its STAGE reference space at the stage's origin: the
// space every test locates the devices and the views in.
inline XrResult createSessionWithStage(XrInstance instance, XrSystemId system, const void* binding,
                                       XrSession& out_session, XrSpace& out_stage) {
    XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
    info.next = binding;
    info.systemId = system;
    if (const XrResult r = xrCreateSession(instance, &info, &out_session); r != XR_SUCCESS) return r;
    return createReferenceSpace(out_session, XR_REFERENCE_SPACE_TYPE_STAGE, out_stage);
}

}  // namespace fa::testing_support
