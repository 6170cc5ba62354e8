#pragma once
// Measurements no body has: the warnings a session shows when calibration ends, each with the
// step to repeat (issue 7; the checks are loose on purpose: children, tall adults and
// asymmetric arms pass, a mis-circled arm or a head that never turned does not).
#include <string>
#include <vector>

#include "profile.h"

namespace fa {

struct PlausibilityWarning {
    std::string measurement;  // the profile's field, "measurements.arm_length_left"
    std::string message;      // what is wrong, in words and centimetres
    std::string repeatStep;   // "2a, arm circles"
    std::string redoStep;     // "2a": what `session --redo` takes to repeat that step
};

// Nothing when every measurement is plausible. Stature is taken as eye height / 0.936 (the
// standard body's ratio).
std::vector<PlausibilityWarning> checkPlausibility(const Profile& profile);

// The line a session or `calibrate` prints for a warning, ending in the exact command that
// repeats its step on the saved profile: "...; repeat step 2a, arm circles: fitted-avatars
// session --profile P.json --redo 2a".
std::string warningLine(const PlausibilityWarning& warning, const std::string& profilePath);

}  // namespace fa
