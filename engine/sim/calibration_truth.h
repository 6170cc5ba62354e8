#pragma once
// How far a calibrated profile is from what a simulated user really is: the comparison
// behind tests/bench/README.md's accuracy figures and the main job's printout.
#include "calibration_errors.h"
#include "profile.h"
#include "simulation.h"

namespace fa {

CalibrationErrors compareWithTruth(const Profile& profile, const CalibrationTruth& truth);

}  // namespace fa
