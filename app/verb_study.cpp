// `fitted-avatars study`: one participant's part of the perceptual study (study_session.h).
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app_environment.h"
#include "arguments.h"
#include "desktop_study.h"
#include "error.h"
#include "profile_io.h"
#include "study_session.h"
#include "usage_error.h"
#include "verbs.h"
#include "xr_profile_start.h"
#include "xr_study.h"

namespace fa {

static constexpr const char* kStudyHelp = R"(usage: fitted-avatars study --profile P.json --participant ID --gender male|female
                            [--index N] [--simulate BODY.json] [--csv STUDY.csv] [--out DIR]
                            [--desktop|--headless|--xr [--headless]] [--spring-bones on|off]

One participant's part of the seed paper's perceptual study (section 4.2.2): the four
conditions SA_uniform, SA_fitted, DA_uniform and DA_fitted in the participant's row of the
balanced Latin square, DA made for them from their profile (as make-avatar makes avatars), the
arms and legs exercises with each avatar, then the embodiment questionnaire, each answer saved
to the study's CSV as it is given (one long-form file for the whole study; a condition answered
again replaces its row). The simulated user plays the participant in the exercises.
(default)   in a desktop window where there is a display (as --desktop), else headless
--desktop   in a GLFW window: each condition's avatar in the mirror doing the touch prompts and
            the basketball game, then the questionnaire answered with the mouse; with no
            display it says so and runs headless
--headless  no window: the arms and legs exercises, and the answers come from a model of what
            the simulated user felt (app/README.md, "The study flow"): they are not data
--xr        in one OpenXR session (XR_RUNTIME_JSON picks the runtime), drawn for each eye
            (no spectator window): each condition's avatar in the mirror doing the headset's
            exercises, then the questionnaire on the headset panel, answered by pointing a
            controller; the next condition begins at its "done". The runtime's user is the
            participant (the simulator runtime's: FITTED_AVATARS_SIM_CONDITIONS=4, engine/xr_simulator/README.md); the
            profile's roles must be the runtime's devices (session --xr calibrated it)
--xr --headless  the same session headless (XR_MND_headless): the panel laid out and clicked
            undrawn
--profile    the participant's calibration (session's profile.json); it needs the walk-in
--participant  the CSV's participant column: no commas, no line breaks
--gender     which SA, and DA's shape: SA_male or SA_female
--index N    the participant's order of arrival, 0-based: the Latin square's row N mod 4
             (default: the number of other participants already in the CSV)
--csv        the study's questionnaire CSV (default DIR/study.csv)
--out DIR    receives DA's avatar, ID_DA_....glb (default ./fitted-avatars-study)
--spring-bones on|off  drawn (the window, the headset): a VRM avatar's spring bones swing in
             the mirror at 90 Hz (default on; the presets have none); off, the pose alone
)";

int runStudy(const VerbArgs& argv) {
    const Arguments args(argv, {"--profile", "--participant", "--gender", "--index", "--simulate", "--csv", "--out",
                                "--spring-bones"},
                         {"--desktop", "--headless", "--xr"});
    if (args.help()) {
        std::fputs(kStudyHelp, stdout);
        return 0;
    }
    if (!args.positionals().empty()) throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    const bool springBones = args.onOff("--spring-bones", true);
    if (args.has("--desktop") && args.has("--headless")) throw UsageError("--desktop and --headless: one or the other");
    const bool xr = args.has("--xr");
    if (xr && args.has("--desktop")) throw UsageError("--xr and --desktop: one or the other");
    if (xr && args.has("--simulate"))
        throw UsageError("--simulate with --xr: the OpenXR runtime's user is the participant");
    StudyParticipant who;
    who.id = args.required("--participant");
    if (who.id.empty() || who.id.find_first_of(",\n\r") != std::string::npos)
        throw UsageError("--participant '" + who.id + "' must be non-empty, without commas or line breaks");
    const std::string gender = args.required("--gender");
    if (gender == "male") who.gender = BodyGender::Male;
    else if (gender == "female") who.gender = BodyGender::Female;
    else throw UsageError("--gender '" + gender + "' is not male or female");
    const std::filesystem::path out = args.value("--out").value_or("fitted-avatars-study");
    const std::filesystem::path csv = args.value("--csv").value_or((out / "study.csv").string());
    requireQuestionnaireCsv(csv.string());  // before the index is counted from it, or a condition is run
    if (auto index = args.value("--index")) {
        size_t used = 0;
        int n = -1;
        try {
            n = std::stoi(*index, &used);
        } catch (const std::exception&) {
        }
        if (n < 0 || used != index->size()) throw UsageError("--index '" + *index + "' is not 0, 1, 2, ...");
        who.index = n;
    } else {
        who.index = participantsBefore(csv, who.id);
    }
    const std::string profilePath = args.required("--profile");
    // In the headset the profile also needs the T-pose record (xr_profile_start.h).
    who.profile = xr ? readHeadsetProfile(profilePath) : readProfile(profilePath);
    if (auto body = args.value("--simulate")) who.body = readSimulatedBody(*body);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError("cannot create '" + out.string() + "': " + ec.message());

    if (xr) {
        const bool headset = !args.has("--headless");
        std::printf("fitted-avatars study: participant %s (index %d), in the headset (OpenXR%s): the runtime's user "
                    "is the participant and answers on the headset panel\n",
                    who.id.c_str(), who.index, headset ? ", drawn for each eye" : ", headless");
        const int status = runXrStudy(who, profilePath, csv, out, !headset, springBones);
        if (status == 0) std::printf("answers saved to %s\n", csv.c_str());
        return status;
    }
    auto headless = [&] {
        std::printf("fitted-avatars study: participant %s (index %d), headless with the simulated user and its "
                    "modelled answers\n",
                    who.id.c_str(), who.index);
        runStudySession(who, csv, out);
        std::printf("answers saved to %s\n", csv.c_str());
        return 0;
    };
    // As `session`: a window where there is a display, else headless.
    if (args.has("--desktop") || (!args.has("--headless") && displayAvailable())) return runDesktopStudy(who, csv, out, headless, springBones);
    return headless();
}

}  // namespace fa
