#pragma once
// How far a calibrated profile is from a cohort person's truth: the cohort's counterpart of
// engine/calibration_truth.h, for the accuracy commands and tests.
#include <cmath>
#include <optional>

#include "cohort.h"
#include "profile.h"

namespace fa::cohort {

struct Errors {
    bool rolesRight = false;
    double shoulderCentre[2] = {0, 0};   // metres, left and right
    double armLength[2] = {0, 0};        // signed, measured - true
    double neckCentre = 0;
    double headCentre = 0;               // in the HMD's frame
    double eyeHeight = 0;                // signed
    double shoulderWidth = 0;            // signed
    std::optional<double> hipCentre[2];  // in the root tracker's frame, when measured
};

inline Errors compare(const Profile& p, const Truth& t) {
    Errors e;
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
