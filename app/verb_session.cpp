// The main job (`fitted-avatars` with no verb) and `fitted-avatars session`. The guided
// session in a headset or a window needs the renderer and the OpenXR session, which are not
// built yet; headless with the simulated user it runs the whole calibration flow today.
#include <cstdio>
#include <filesystem>

#include "arguments.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "calibration_truth.h"
#include "profile_io.h"
#include "plausibility.h"
#include "recording_io.h"
#include "session_pictures.h"
#include "simulation.h"
#include "usage_error.h"
#include "vk_check.h"
#include "verbs.h"
#include "xr_session.h"

namespace fa {

static constexpr const char* kSessionHelp = R"(usage: fitted-avatars [session] [--xr|--desktop|--headless] [--simulate BODY.json]
                                [--avatar NAME|FILE] [--out DIR]

The guided calibration session. Today it runs headless with the built-in simulated user
(the standard body, or BODY.json): the user stands in a T-pose and presses the trigger, circles
the arms, rotates the head, swings each leg, walks to the avatar and presses again; the
calibration flow follows every step and prints it, then prints the measured body beside the
simulated user's true one. Steps 3 and 4 fit the avatar (default SA_male) and take the
walk-in offsets.
--avatar    a preset or a .glb, .gltf or .vrm file (calibrate --help lists the presets)
--out DIR   receives recording.csv, profile.json (saved the moment calibration ends) and,
            with the simulated user, a picture of each step, drawn headless on the Vulkan
            device there is (lavapipe without a GPU): step1_tpose.png ... step4_walkin_top.png
            (default ./fitted-avatars-session)
--xr        the same flow live through the OpenXR loader, with whatever runtime
            XR_RUNTIME_JSON or the system names (a real headset, or the simulator runtime
            fitted-avatars-simulator.json beside this program, README "OpenXR and the
            simulator runtime"), drawn for each eye through XR_KHR_vulkan_enable2: the room,
            the mirror, the devices and, from step 3, the avatar. Prints each step as it
            passes, records DIR/recording.csv as it goes and writes DIR/profile.json when
            calibration ends; exit status 1 with the XrResult when no runtime can be loaded.
            FA_VULKAN_VALIDATION=1: the Vulkan validation layer on, any message fails it
--xr --headless  the same in a headless session (XR_MND_headless), nothing drawn
--desktop, --profile: the window is not joined to the session yet (README, "Status")
)";

namespace {

void printBody(const Profile& p, const CalibrationTruth& t, const CalibrationErrors& e) {
    const Measurements& m = p.measurements;
    std::printf("\nmeasured body (true value in brackets)\n");
    std::printf("  eye height        %.3f m  (%.3f)\n", m.eyeHeight, t.eyeHeight);
    std::printf("  arm length        %.3f / %.3f m  (%.3f / %.3f)\n", m.armLengthLeft, m.armLengthRight,
                t.armLength[0], t.armLength[1]);
    std::printf("  shoulder width    %.3f m  (%.3f)\n", m.shoulderWidth, m.shoulderWidth - e.shoulderWidth);
    std::printf("  leg length L_leg  %.3f m\n", m.legLength);
    std::printf("  torso, neck, eyes %.3f, %.3f, %.3f m\n", m.torsoLength, m.neckLength, m.eyesLength);
    std::printf("  shoulder centres  off by %.1f / %.1f mm\n", e.shoulderCentre[0] * 1000, e.shoulderCentre[1] * 1000);
    std::printf("  neck centre       off by %.1f mm; head centre off by %.1f mm\n", e.neckCentre * 1000,
                e.headCentre * 1000);
    if (e.hipCentre[0] && e.hipCentre[1])
        std::printf("  hip centres       off by %.1f / %.1f mm\n", *e.hipCentre[0] * 1000, *e.hipCentre[1] * 1000);
    std::printf("  roles             %s\n", e.rolesRight ? "all right" : "WRONG");
}

}  // namespace

int runSession(const VerbArgs& argv) {
    const Arguments args(argv, {"--simulate", "--avatar", "--profile", "--out"}, {"--xr", "--desktop", "--headless"});
    if (args.help()) {
        std::fputs(kSessionHelp, stdout);
        return 0;
    }
    if (!args.positionals().empty()) throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    if (args.has("--xr") && !args.has("--desktop") && !args.has("--profile") && !args.has("--simulate")) {
        return runXrSession({.out = args.value("--out").value_or("fitted-avatars-session"),
                             .avatarName = args.value("--avatar").value_or(kDefaultAvatar),
                             .headless = args.has("--headless")});
    }
    if (args.has("--xr") || args.has("--desktop") || args.has("--profile")) {
        std::fprintf(stderr, "fitted-avatars session: --xr with --simulate, --desktop and --profile are not "
                             "implemented yet; run --xr [--headless], or headless with the simulated user\n");
        return 1;
    }
    const std::string avatarName = args.value("--avatar").value_or(kDefaultAvatar);
    const Avatar avatar = resolveAvatar(avatarName);
    const std::filesystem::path out = args.value("--out").value_or("fitted-avatars-session");
    const SimulatedBody body = args.has("--simulate") ? readSimulatedBody(*args.value("--simulate")) : SimulatedBody{};

    std::printf("fitted-avatars: no headset and no window yet, running headless with the simulated user\n");
    const Simulation sim = simulate(SimScript::Calibration, body, 1);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError("cannot create '" + out.string() + "': " + ec.message());
    writeRecording(out / "recording.csv", sim.recording);

    auto print = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    StepTimes times;
    Profile profile = calibrateRecording(sim.recording, {}, print, [&](CalibrationStep s, double t) { times.note(s, t); });
    coupleAvatar(profile, avatar.skeleton, avatarName, ScalingMethod::Fitted, WalkinMode::Measured, print);
    writeProfile(out / "profile.json", profile);  // saved the moment calibration ends
    for (const PlausibilityWarning& w : checkPlausibility(profile))
        std::printf("warning: %s; repeat step %s\n", w.message.c_str(), w.repeatStep.c_str());
    printBody(profile, sim.calibration, compareWithTruth(profile, sim.calibration));
    std::printf("\nwrote %s and %s\n", (out / "recording.csv").c_str(), (out / "profile.json").c_str());

    // A picture of each step, as the user would have seen it in the mirror.
    try {
        for (const StepPicture& p : writeStepPictures(sim.recording, profile, avatar, avatarName, times, out))
            std::printf("  %-26s %5.1f s  %s\n", p.file.c_str(), p.time, p.caption.c_str());
    } catch (const render::GpuError& e) {
        std::fprintf(stderr, "fitted-avatars session: the profile is saved, but no pictures: %s\n", e.what());
        return 1;
    }
    return 0;
}

}  // namespace fa
