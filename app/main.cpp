// fitted-avatars: one executable, one verb per job (../shared/spec/cli.md).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "error.h"
#include "usage_error.h"
#include "verbs.h"

namespace {

constexpr const char* kUsage = R"(fitted-avatars: fit a VR self-avatar to the body of the person wearing the headset

usage: fitted-avatars [VERB] [ARGS...]     (every verb takes --help)

  (no verb)     the main job: the guided calibration session (see `session`)
  session       the guided session with the choices made explicit
  simulate      a simulated user performing a script, written as a recording
  calibrate     steps 1 to 4 of the seed paper on a recording, writing a body profile
  animate       drive an avatar from a recording, writing every joint
  evaluate      the paper's accuracy evaluation (Table 1, evaluation.json, figures)
  render        a picture of a recorded moment: mirror, top or first-person view
  make-avatar   a procedural humanoid as a skinned glTF
  adjust        fine adjustment of a profile's lengths after calibration
  export        the fitted avatar as a .glb or .vrm for other engines and applications
  study         one participant's four conditions and questionnaires (the simulated user, headless)

Exit status: 0 done, 2 bad arguments or bad input (one line on stderr naming the file, the
line or the field), 1 any other failure.
)";

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    std::string verb;
    if (!args.empty() && args[0].rfind("-", 0) != 0) {
        verb = args[0];
        args.erase(args.begin());
    }
    try {
        if (verb.empty() && !args.empty() && (args[0] == "--help" || args[0] == "-h")) {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (verb.empty() || verb == "session") return fa::runSession(args);
        if (verb == "simulate") return fa::runSimulate(args);
        if (verb == "calibrate") return fa::runCalibrate(args);
        if (verb == "make-avatar") return fa::runMakeAvatar(args);
        if (verb == "animate") return fa::runAnimate(args);
        if (verb == "evaluate") return fa::runEvaluate(args);
        if (verb == "render") return fa::runRender(args);
        if (verb == "study") return fa::runStudy(args);
        if (verb == "adjust") return fa::runAdjust(args);
        if (verb == "export") return fa::runExport(args);
        std::fprintf(stderr, "fitted-avatars: unknown verb '%s'; try fitted-avatars --help\n", verb.c_str());
        return 2;
    } catch (const fa::UsageError& e) {
        std::fprintf(stderr, "fitted-avatars %s: %s (see fitted-avatars %s --help)\n", verb.c_str(), e.what(),
                     verb.c_str());
        return 2;
    } catch (const fa::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fitted-avatars: internal error: %s\n", e.what());
        return 1;
    }
}
