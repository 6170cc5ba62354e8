// `fitted-avatars calibrate REC.csv [--avatar NAME|FILE] [--stopping fitted|paper]
//  [--walkin measured|paper] --out PROFILE.json`
#include <cstdio>

#include "arguments.h"
#include "calibration_flow.h"
#include "profile_io.h"
#include "recording_io.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kCalibrateHelp = R"(usage: fitted-avatars calibrate REC.csv [--stopping fitted|paper] --out PROFILE.json

Runs the seed paper's calibration on a recording (session-flow.md) and writes the body profile
(profile-v1.md), printing each step as it passes:
  1   T-pose identification at the first trigger press (Algorithm 1)
  2a  arm circles: shoulder centres and arm lengths (Algorithm 2)
  2b  head rotations: neck centre and head centre (section 3.2.2)
  2c  leg swings: hip joint centres in the root tracker's frame
  4   the walk-in press: every device's pose
--stopping fitted  (default) finish a fit when its centre is well determined: the captured
                   cap is wide enough both ways, the centre's standard error is small and it
                   has stopped moving; tells the user what is missing
--stopping paper   Algorithm 2 as published (n points d apart, centre moved less than tau)
--avatar, --walkin step 3 (skeleton adjustment) and step 4's offsets need an avatar: not
                   implemented yet (README, "Status")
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
    if (args.has("--avatar") || args.has("--walkin")) {
        std::fprintf(stderr, "fitted-avatars calibrate: --avatar and --walkin (steps 3 and 4's offsets) are not implemented yet\n");
        return 1;
    }
    const std::string out = args.required("--out");
    const Recording recording = readRecording(args.positionals()[0]);
    const Profile profile = calibrateRecording(recording, options, [](const std::string& line) {
        std::printf("%s\n", line.c_str());
    });
    writeProfile(out, profile);
    std::printf("profile written to %s\n", out.c_str());
    return 0;
}

}  // namespace fa
