#include "measurements.h"

namespace fa {

Measurements computeMeasurements(const TPoseHeights& h, const Vec3& leftShoulder,
                                 const Vec3& rightShoulder, const Vec3& neck,
                                 double armLengthLeft, double armLengthRight) {
    Measurements m;
    m.eyeHeight = h.hmd;
    m.rootHeight = h.root;
    m.leftFootHeight = h.leftFoot;
    m.rightFootHeight = h.rightFoot;
    m.armLengthLeft = armLengthLeft;
    m.armLengthRight = armLengthRight;
    m.legLength = h.root - (h.leftFoot + h.rightFoot) / 2.0;
    const double shoulderHeight = (leftShoulder.y + rightShoulder.y) / 2.0;  // h(C_shoulder)
    m.torsoLength = shoulderHeight - h.root;
    m.neckLength = neck.y - shoulderHeight;
    m.eyesLength = h.hmd - neck.y;
    m.shoulderWidth = glm::distance(leftShoulder, rightShoulder);
    return m;
}

namespace {
constexpr double kStandardEyeHeight = 1.62;
constexpr double kNeckBelowEyes = 0.11;
constexpr double kNeckBehindEyes = 0.09;
}  // namespace

Vec3 defaultNeckCentre(const Pose& hmd) {
    const double s = hmd.position.y / kStandardEyeHeight;
    // Heading only: a head tilted at the T-pose must not swing the default neck around.
    Vec3 forward = forwardOf(hmd);
    forward.y = 0;
    forward = glm::length(forward) > 1e-6 ? glm::normalize(forward) : Vec3(0, 0, -1);
    return hmd.position + s * (Vec3(0, -kNeckBelowEyes, 0) - kNeckBehindEyes * forward);
}

Vec3 defaultNeckInHmd(double eyeHeight) {
    const double s = eyeHeight / kStandardEyeHeight;
    return Vec3(0, -kNeckBelowEyes * s, kNeckBehindEyes * s);
}

Vec3 defaultHeadCentre(double eyeHeight) {
    return Vec3(0, 0, kNeckBehindEyes * eyeHeight / kStandardEyeHeight);
}

}  // namespace fa
