// `fitted-avatars calibrate REC.csv [--avatar NAME|FILE] [--stopping fitted|paper]
//  [--walkin measured|paper] --out PROFILE.json`
#include <cstdio>

#include "arguments.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "plausibility.h"
#include "profile_io.h"
#include "recording_io.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kCalibrateHelp = R"(usage: fitted-avatars calibrate REC.csv [--avatar NAME|FILE] [--stopping fitted|paper]
                                  [--walkin measured|paper] --out PROFILE.json

Runs the seed paper's calibration on a recording (session-flow.md) and writes the body profile
(profile-v1.md), printing each step as it passes:
  1   T-pose identification at the first trigger press (Algorithm 1)
  2a  arm circles: shoulder centres and arm lengths (Algorithm 2)
  2b  head rotations: neck centre and head centre (section 3.2.2)
  2c  leg swings: hip joint centres in the root tracker's frame
  3   skeleton adjustment of the avatar: uniform scale by eye height, then legs, arms,
      shoulder width, spine and neck (section 3.3); prints each chain before and after
  4   the walk-in press: every device's pose and the trackers' offsets to their joints
--avatar NAME|FILE a preset (SA_male, N_SA_male, W_SA_male, L_LA_male, S_LA_male and the
                   _female five) or a .glb, .gltf or .vrm file; default SA_male
--stopping fitted  (default) finish a fit when its centre is well determined: the captured
                   cap is wide enough both ways, the centre's standard error is small and it
                   has stopped moving; tells the user what is missing
--stopping paper   Algorithm 2 as published (n points d apart, centre moved less than tau)
--walkin measured  (default) the offsets from the user's own joints, measured in step 2 and
                   carried to the press by the trackers that moved with them: a user standing
                   a centimetre or two off inside the avatar does not carry that error
--walkin paper     the offsets from where the avatar stood, as the paper takes them
)";

int runCalibrate(const VerbArgs& argv) {
    const Arguments args(argv, {"--avatar", "--stopping", "--walkin", "--out"});
    if (args.help()) {
        std::fputs(kCalibrateHelp, stdout);
        return 0;
    }
    if (args.positionals().size() != 1) throw UsageError("needs exactly one REC.csv");
    CalibrationOptions options;
    if (auto s = args.value("--stopping")) {
        if (*s == "paper") options.stopping = StoppingRule::Paper;
        else if (*s != "fitted") throw UsageError("--stopping '" + *s + "' is not fitted or paper");
    }
    WalkinMode walkin = WalkinMode::Measured;
    if (auto w = args.value("--walkin")) {
        if (*w == "paper") walkin = WalkinMode::Paper;
        else if (*w != "measured") throw UsageError("--walkin '" + *w + "' is not measured or paper");
    }
    const std::string avatarName = args.value("--avatar").value_or(kDefaultAvatar);
    const Skeleton avatar = resolveAvatarSkeleton(avatarName);
    const std::string out = args.required("--out");
    const Recording recording = readRecording(args.positionals()[0]);
    auto print = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    Profile profile = calibrateRecording(recording, options, print);
    for (const PlausibilityWarning& w : checkPlausibility(profile))
        std::printf("%s\n", warningLine(w, out).c_str());
    coupleAvatar(profile, avatar, avatarName, ScalingMethod::Fitted, walkin, print);
    writeProfile(out, profile);
    std::printf("profile written to %s\n", out.c_str());
    return 0;
}

}  // namespace fa
