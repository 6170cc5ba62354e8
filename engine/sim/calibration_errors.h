#pragma once
// How far a calibrated profile is from a simulated person's truth, whichever simulator made
// the person: the first family's (calibration_truth.h) and the second's (cohort/cohort_compare.h)
// fill the same figures.
#include <optional>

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

}  // namespace fa
