#include "calibration_truth.h"

namespace fa {

CalibrationErrors compareWithTruth(const Profile& p, const CalibrationTruth& t) {
    CalibrationErrors e;
    e.rolesRight = p.roles == t.roles;
    const Vec3 shoulders[2] = {p.joints.leftShoulder, p.joints.rightShoulder};
    const double arms[2] = {p.measurements.armLengthLeft, p.measurements.armLengthRight};
    for (int side = 0; side < 2; ++side) {
        e.shoulderCentre[side] = glm::distance(shoulders[side], t.tposeJoints.upperArm[side]);
        e.armLength[side] = arms[side] - t.armLength[side];
    }
    e.neckCentre = glm::distance(p.joints.neck, t.neckCentre);
    e.headCentre = glm::distance(p.headCenter, t.headCentreInHmd);
    e.eyeHeight = p.measurements.eyeHeight - t.eyeHeight;
    e.shoulderWidth = p.measurements.shoulderWidth -
                      glm::distance(t.tposeJoints.upperArm[0], t.tposeJoints.upperArm[1]);
    if (p.hips) {
        e.hipCentre[0] = glm::distance(p.hips->leftInRoot, t.hipInRoot[0]);
        e.hipCentre[1] = glm::distance(p.hips->rightInRoot, t.hipInRoot[1]);
    }
    return e;
}

}  // namespace fa
