#pragma once
// Steps 3 and 4 together, on a profile that steps 1 and 2 filled: the avatar's skeleton resized
// to the user (skeleton_fit.h), then the walk-in offsets taken with it (walkin_offsets.h), all
// printed as it goes. `calibrate` and the session run this after the calibration flow.
#include <string>

#include "calibration_flow.h"
#include "skeleton_fit.h"
#include "walkin_offsets.h"

namespace fa {

// Writes profile.offsets and profile.walkin->standingOff; returns the fitted skeleton.
FittedSkeleton coupleAvatar(Profile& profile, const Skeleton& avatar, const std::string& avatarName,
                            ScalingMethod method, WalkinMode mode, const CalibrationLog& log = {},
                            WalkinSpotShown spotShown = WalkinSpotShown::Yes);

}  // namespace fa
