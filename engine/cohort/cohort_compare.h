#pragma once
// How far a calibrated profile is from a cohort person's truth: the cohort's counterpart of
// engine/sim/calibration_truth.h, for the accuracy commands and tests (which link fa_engine for
// calibration_errors.h; the cohort's own library does not need it).
#include "calibration_errors.h"
#include "cohort.h"
#include "profile.h"

namespace fa::cohort {

inline CalibrationErrors compare(const Profile& p, const Truth& t) {
    CalibrationErrors e;
    e.rolesRight = p.roles == t.roles;
    const Vec3 shoulders[2] = {p.joints.leftShoulder, p.joints.rightShoulder};
    const double arms[2] = {p.measurements.armLengthLeft, p.measurements.armLengthRight};
    for (int side = 0; side < 2; ++side) {
        e.shoulderCentre[side] = glm::distance(shoulders[side], t.shoulderCentre[side]);
        e.armLength[side] = arms[side] - t.armLength[side];
    }
    e.neckCentre = glm::distance(p.joints.neck, t.neckCentre);
    e.headCentre = glm::distance(p.headCenter, t.headCentreInHmd);
    e.eyeHeight = p.measurements.eyeHeight - t.eyeHeight;
    e.shoulderWidth = p.measurements.shoulderWidth - glm::distance(t.shoulderCentre[0], t.shoulderCentre[1]);
    if (p.hips) {
        e.hipCentre[0] = glm::distance(p.hips->leftInRoot, t.hipInRoot[0]);
        e.hipCentre[1] = glm::distance(p.hips->rightInRoot, t.hipInRoot[1]);
    }
    return e;
}

}  // namespace fa::cohort
