#pragma once
// §3.2: the body's measurements from the T-pose heights and the fitted joint centres.
#include "profile.h"

namespace fa {

struct TPoseHeights {
    double hmd = 0, root = 0, leftFoot = 0, rightFoot = 0;  // h(T_i), metres above the floor
};

Measurements computeMeasurements(const TPoseHeights& heights, const Vec3& leftShoulder,
                                 const Vec3& rightShoulder, const Vec3& neck,
                                 double armLengthLeft, double armLengthRight);

// Documented defaults for a user who skips the head rotations (2b): the neck pivot and head
// centre of the standard simulated body (eye height 1.62 m: neck pivot 11 cm below and 9 cm
// behind the eyes), scaled by eye height. hmd is the HMD's pose at the T-pose.
Vec3 defaultNeckCentre(const Pose& hmdAtTPose);
// The same default neck pivot in the HMD's own frame (+Z behind), which turns with the head.
Vec3 defaultNeckInHmd(double eyeHeight);
Vec3 defaultHeadCentre(double eyeHeight);

}  // namespace fa
