#pragma once
// How far a calibrated profile is from what a simulated user really is: the comparison
// behind the README's accuracy figures and the main job's printout.
#include <optional>

#include "profile.h"
#include "simulation.h"

namespace fa {

struct CalibrationErrors {
    bool rolesRight = false;
    double shoulderCentre[2] = {0, 0};  // metres, left and right
    double armLength[2] = {0, 0};       // signed, measured - true
    double neckCentre = 0;
    double headCentre = 0;              // in the HMD's frame
    double eyeHeight = 0;               // signed
    double shoulderWidth = 0;           // signed
    std::optional<double> hipCentre[2]; // in the root tracker's frame, when measured
};

CalibrationErrors compareWithTruth(const Profile& profile, const CalibrationTruth& truth);

}  // namespace fa
