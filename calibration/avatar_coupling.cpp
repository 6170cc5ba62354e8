#include "avatar_coupling.h"

#include <cmath>
#include <numbers>

#include "text.h"

namespace fa {
FittedSkeleton coupleAvatar(Profile& profile, const Skeleton& avatar, const std::string& avatarName,
                            ScalingMethod method, WalkinMode mode, const CalibrationLog& log,
                            WalkinSpotShown spotShown) {
    auto say = [&](const std::string& text) {
        if (log) log(text);
    };
    FittedSkeleton fitted = fitSkeleton(avatar, profile, method);
    const double paperScale = profile.measurements.eyeHeight / avatar.eyeHeight;
    const std::string lowered = std::abs(fitted.uniformScale - paperScale) > 1e-9
                                    ? formatText(", lowered from %.3f: the head is large for the body", paperScale)
                                    : std::string();
    say(formatText("step 3, skeleton adjustment of %s (%s): uniform scale %.3f (eye height %.3f m over the avatar's %.3f m, %s%s)",
             avatarName.c_str(), scalingMethodName(method), fitted.uniformScale, profile.measurements.eyeHeight,
             avatar.eyeHeight, avatar.eyeHeightSource.c_str(), lowered.c_str()));
    for (const ChainReport& c : fitted.chains)
        say(formatText("  %-15s %.3f m -> %.3f m  (%s)", c.chain.c_str(), c.original, c.fitted, c.target.c_str()));

    const WalkinResult walkin = computeWalkinOffsets(profile, fitted, avatarName, method, mode);
    profile.offsets = walkin.offsets;
    profile.walkin->standingOff = walkin.standingOff;
    const std::string where =
        spotShown == WalkinSpotShown::Yes
            ? formatText("%s): the user stood %.1f cm from the avatar's joints", walkinModeName(mode), walkin.standingOff * 100)
            : std::string("measured joints at the press; headless, no avatar waited at a walk-in spot, so there is no "
                          "distance from one to report)");
    // Measured: the avatar as the user stood (walkin_offsets.h), in degrees.
    const double degrees = 180.0 / std::numbers::pi;
    const std::string stood =
        mode == WalkinMode::Measured
            ? formatText("; the avatar as the user stood: feet turned out %.0f deg, legs out %.1f / %.1f deg, torso "
                         "leaned %.1f deg %s",
                         walkin.toeOut * degrees, walkin.stanceTurn[0] * degrees, walkin.stanceTurn[1] * degrees,
                         std::abs(walkin.torsoLean) * degrees, walkin.torsoLean >= 0 ? "forward" : "back")
            : std::string();
    say(formatText("step 4, walk-in offsets (%s; root offset %.1f cm, feet %.1f / %.1f cm%s", where.c_str(),
                   glm::length(walkin.offsets.root.position) * 100, glm::length(walkin.offsets.leftFoot.position) * 100,
                   glm::length(walkin.offsets.rightFoot.position) * 100, stood.c_str()));
    return fitted;
}

}  // namespace fa
