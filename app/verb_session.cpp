// The main job (`fitted-avatars` with no verb) and `fitted-avatars session`. The guided
// session in a headset or a window needs the renderer and the OpenXR session, which are not
// built yet; headless with the simulated user it runs the whole calibration flow today.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "app_environment.h"
#include "arguments.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "calibration_truth.h"
#include "profile_adjustment.h"
#include "profile_io.h"
#include "plausibility.h"
#include "recording_io.h"
#include "desktop_session.h"
#include "guided_session.h"
#include "session_pictures.h"
#include "text.h"
#include "session_with_profile.h"
#include "simulation.h"
#include "simulation_outages.h"
#include "usage_error.h"
#include "vk_check.h"
#include "verbs.h"
#include "vmc_session_stream.h"
#include "xr_runtime_probe.h"
#include "xr_session.h"

namespace fa {

static constexpr const char* kSessionHelp = R"(usage: fitted-avatars [session] [--xr|--desktop|--headless] [--simulate BODY.json]
                                [--avatar NAME|FILE] [--profile IN.json [--redo STEP]] [--out DIR]
                                [--participant ID] [--spring-bones on|off]
                                [--vmc HOST:PORT|default [--vmc-unbundled] [--vmc-rate HZ]]

The guided calibration session with the built-in simulated user (the standard body, or
BODY.json), who follows the session's prompts: T-pose and trigger, arm circles until the
shoulders converge, head rotations, each leg's swings, then the walk into the avatar and the
trigger again. The calibration flow follows every step and prints it, a device missing for
0.25 s pauses the session until it is back, and at the end it prints the measured body beside
the simulated user's true one and the exercise time. Steps 3 and 4 fit the avatar (default
SA_male) and take the walk-in offsets.
(default)   in the headset where a live OpenXR runtime has one (as --xr), else in a desktop
            window where there is a display (as --desktop), else headless; --simulate and
            --redo choose the simulated user
--desktop   in a GLFW window: the mirror or top view and the prompts (ImGui); with no display
            it says so and runs headless
--headless  no window: a picture of each step, drawn on the Vulkan device there is (lavapipe
            without a GPU): step1_tpose.png ... step4_walkin_top.png
--avatar    a preset or a .glb, .gltf or .vrm file (calibrate --help lists the presets)
--out DIR   receives recording.csv, profile.json (saved the moment calibration ends) and the
            pictures (default ./fitted-avatars-session)
--profile IN.json  skip calibration: print what the profile holds and fit the avatar. In a
            window (--desktop, the default where there is a display): the avatar chooser, then
            straight to the exercises and the questionnaire (DIR/questionnaire.csv), the
            simulated user wearing the profile's devices; the fine adjustment's sliders start
            from IN.json's adjustment and Save rewrites IN.json (atomically). A profile without
            a walk-in or T-pose record, or no display: said so, and headless instead. Headless:
            the simulated user's arms and legs exercises into DIR/recording.csv, and the
            pictures the profile allows (step3_fitted_avatar.png; exercise_arms.png and
            exercise_legs.png when it has a walk-in)
--redo STEP with --profile, headless (not with --desktop): redo one step, 1 (T-pose),
            2a, 2b, 2c or 4 (walk-in): a T-pose (not for 4), that exercise alone, the others
            kept from IN.json, the skeleton fitted and the walk-in taken again; IN.json is
            rewritten (atomically)
--xr        the same flow live through the OpenXR loader, with whatever runtime
            XR_RUNTIME_JSON or the system names (a real headset, or the simulator runtime
            fitted-avatars-simulator.json beside this program, engine/xr_simulator/
            README.md), drawn for each eye through XR_KHR_vulkan_enable2: the room,
            the mirror, the devices and, from step 3, the avatar. Prints each step as it
            passes, records DIR/recording.csv as it goes and writes DIR/profile.json when
            calibration ends; then the embodiment exercises (free movement, four touch
            prompts, three balls, each prompt printed as it comes), then the embodiment
            questionnaire on the panel beside the mirror, answered by pointing a controller
            and pulling the trigger, scored into DIR/questionnaire.csv, and the session ends;
            exit status 1 with the XrResult when no runtime can be loaded.
            FA_VULKAN_VALIDATION=1: the Vulkan validation layer on, any message fails it
            Where there is a display, the desktop window shows the mirror and the top view
            beside the headset (the spectator view, on the runtime's Vulkan device)
--xr --no-spectator  the same without the desktop window
--xr --headless  the same in a headless session (XR_MND_headless), nothing drawn: the
            panel's questionnaire is laid out and answered all the same
--xr --profile IN.json  no calibration: the exercises and the questionnaire with IN.json's
            (its roles name the runtime's devices, checked for kind; it needs a walk-in
            and the T-pose record);
            DIR gets questionnaire.csv and exercises.csv only
            Every --xr session records the devices through the exercises, with their pauses,
            as DIR/exercises.csv (recording-v1): `animate DIR/exercises.csv --profile P.json`
            gives the avatar's joints through them
--participant ID  with --xr: questionnaire.csv's participant column (default headset); no
            commas, quotes or line breaks
--spring-bones on|off  the avatar's spring bones (a VRM's hair, skirts) swing in the mirror,
            the window's and the headset's and the pictures', at 90 Hz (default on); off: the
            pose solver's pose alone (engine/README.md, "Spring bones")
--vmc       also the pose live by the VMC protocol (OSC over UDP) to HOST:PORT, as animate
            --vmc sends it (`default` is 127.0.0.1:39539): while calibrating, each frame's
            OK says loaded 0 and the calibration state (1 waiting for the T-pose press, 2
            calibrating); once the avatar is fitted and posed (headless after the walk-in
            press, in the window and the headset through the exercises), every humanoid
            bone and OK calibrated (3). Headless, the session is then paced in real time by the
            simulated user's clock (FITTED_AVATARS_SIM_PACE=fast: as fast as it computes);
            a --redo streams its step, then the walk-in's pose; the headless --profile
            session streams the simulated user's exercises
--vmc-unbundled  one datagram a message instead of bundles
--vmc-rate HZ    at most HZ frames a second of the session's clock (default 60)
--xr with --simulate or --desktop: not joined yet (README.md, "Status")
Environment: FITTED_AVATARS_SIM_SEED=N (which simulated user, default 1),
FITTED_AVATARS_SIM_DROPOUT=ROLE:START:SECONDS[,...] (a device out of tracking),
FITTED_AVATARS_SIM_PACE=fast (the window's simulated user, and the headless one with --vmc,
not in real time),
FITTED_AVATARS_DESKTOP_EXIT=calibrated (the window closes once the profile is saved; with
--profile, once the exercises begin),
FITTED_AVATARS_WINDOW=WxH (the window's size, default 1280x720).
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


// FITTED_AVATARS_SIM_SEED (as the simulator runtime reads it): which simulated user; default 1.
std::uint64_t simulatedUserSeed() {
    const std::string text = appHook(AppHook::SimSeed);
    if (text.empty()) return 1;
    const char* v = text.c_str();
    char* end = nullptr;
    const unsigned long long seed = std::strtoull(v, &end, 10);
    if (*end || v[0] == '-') throw InputError(std::string("FITTED_AVATARS_SIM_SEED: '") + v + "' is not a seed (0, 1, 2, ...)");
    return seed;
}

void printExerciseTimes(const GuidedSessionResult& r) {
    std::string parts;
    for (const ExerciseTime& e : r.exercises)
        parts += formatText("%s%s %.1f s", parts.empty() ? "" : ", ", calibrationStepLabel(e.step), e.seconds);
    std::printf("exercise time: %.1f s (%s); the whole calibration %.1f s from the first prompt to the walk-in press",
                r.exerciseSeconds, parts.empty() ? "no exercise" : parts.c_str(), r.calibrationSeconds);
    if (r.pauses) std::printf(", pauses left out (%d, %.1f s)", r.pauses, r.pausedSeconds);
    std::printf("\n");
}

std::filesystem::path makeOut(const std::filesystem::path& out) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError("cannot create '" + out.string() + "': " + ec.message());
    return out;
}

int drawPictures(const GuidedSessionResult& r, const Profile& profile, const Avatar& avatar,
                 const std::string& avatarName, const std::filesystem::path& out, bool springBones,
                 std::optional<CalibrationStep> redo = {}) {
    // A redone step has the pictures of the steps that ran: its own, the T-pose before it (not
    // for the walk-in alone), the fitted avatar and the walk-in.
    std::set<std::string> only;
    if (redo) {
        only = {"step3_fitted_avatar.png", "step4_walkin_mirror.png", "step4_walkin_top.png"};
        if (*redo != CalibrationStep::WalkIn) only.insert("step1_tpose.png");
        if (*redo == CalibrationStep::ArmCircles) only.insert("step2a_arm_circles.png");
        if (*redo == CalibrationStep::HeadRotations) only.insert("step2b_head_rotations.png");
        if (*redo == CalibrationStep::LegSwings) only.insert("step2c_leg_swings.png");
    }
    try {
        for (const StepPicture& p : writeStepPictures(r.recording, profile, avatar, avatarName, r.times, out, only, springBones))
            std::printf("  %-26s %5.1f s  %s\n", p.file.c_str(), p.time, p.caption.c_str());
    } catch (const render::GpuError& e) {
        std::fprintf(stderr, "fitted-avatars session: the profile is saved, but no pictures: %s\n", e.what());
        return 1;
    }
    return 0;
}

const auto kPrint = [](const std::string& line) { std::printf("%s\n", line.c_str()); };

// Steps 3 and 4 on the session's calibration, the profile and recording saved, the body and
// the exercise time printed; with pictures, a picture of each step.
int saveCalibration(const GuidedSessionResult& r, const std::filesystem::path& out, const Avatar& avatar,
                    const std::string& avatarName, bool pictures, bool springBones) {
    makeOut(out);
    writeRecording(out / "recording.csv", r.recording);
    Profile profile = r.profile;
    coupleAvatar(profile, avatar.skeleton, avatarName, ScalingMethod::Fitted, WalkinMode::Measured, kPrint);
    writeProfile(out / "profile.json", profile);  // saved the moment calibration ends
    for (const PlausibilityWarning& w : checkPlausibility(profile))
        std::printf("%s\n", warningLine(w, (out / "profile.json").string()).c_str());
    if (r.truth) printBody(profile, *r.truth, compareWithTruth(profile, *r.truth));
    std::printf("\nwrote %s and %s\n", (out / "recording.csv").c_str(), (out / "profile.json").c_str());
    const int status = pictures ? drawPictures(r, profile, avatar, avatarName, out, springBones) : 0;
    printExerciseTimes(r);
    return status;
}

int calibrate(const GuidedSessionOptions& session, const std::filesystem::path& out, const Avatar& avatar,
              const std::string& avatarName, VmcSessionStream& vmc) {
    std::printf("fitted-avatars: running headless with the simulated user\n");
    // Streamed, the session is paced in real time, unless the tests' hook asks for it fast.
    const bool paced = appHook(AppHook::SimPace) != "fast";
    const GuidedSessionResult r = vmc ? runGuidedSessionStreaming(session, kPrint, avatar.skeleton, avatarName, vmc, paced)
                                      : runGuidedSession(session, kPrint);
    vmc.summary();
    return saveCalibration(r, out, avatar, avatarName, true, session.springBones);
}

// --profile FILE --redo STEP: that step's exercise alone, then steps 3 and 4 again, FILE rewritten.
int redoStep(const GuidedSessionOptions& session, const std::filesystem::path& file, const std::filesystem::path& out,
             const Avatar& avatar, const std::string& avatarName, VmcSessionStream& vmc) {
    const Profile& before = *session.previous;
    std::printf("fitted-avatars: redoing step %s of %s, headless with the simulated user\n",
                calibrationStepLabel(*session.redo), file.c_str());
    const bool paced = appHook(AppHook::SimPace) != "fast";
    GuidedSessionResult r = vmc ? runGuidedSessionStreaming(session, kPrint, avatar.skeleton, avatarName, vmc, paced)
                                : runGuidedSession(session, kPrint);
    vmc.summary();
    makeOut(out);
    writeRecording(out / "recording.csv", r.recording);
    Profile profile = r.profile;
    // A profile from before the T-pose record cannot carry the measured joints to the walk-in:
    // its offsets are taken where the avatar stood, as the paper does.
    const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
    if (!profile.tpose) std::printf("the profile has no T-pose record: walk-in offsets as the paper takes them\n");
    coupleAvatar(profile, avatar.skeleton, avatarName, ScalingMethod::Fitted, mode, kPrint);
    // The user's fine adjustment of the old profile, made again on what was measured anew.
    CarriedAdjustment carried = carryAdjustment(profile, before, &avatar.skeleton);
    if (carried.carried)
        std::printf("fine adjustment of %s made again on the new measurements: %s (fitted-avatars adjust %s --reset "
                    "undoes it)\n",
                    file.c_str(), describeChange(*carried.carried).c_str(), file.c_str());
    if (carried.dropped)
        std::printf("warning: the fine adjustment of %s is not made again: adjustments.%s: %s; the profile is as "
                    "measured (fitted-avatars adjust %s sets a new one)\n",
                    file.c_str(), carried.dropped->field.c_str(), carried.dropped->message.c_str(), file.c_str());
    profile = std::move(carried.profile);
    writeProfile(file, profile);  // atomically: the old profile stays whole until the new one is
    const Measurements& a = before.measurements;
    const Measurements& b = profile.measurements;
    std::printf("\nmeasurements before -> after\n");
    std::printf("  eye height        %.3f -> %.3f m\n", a.eyeHeight, b.eyeHeight);
    std::printf("  arm length        %.3f / %.3f -> %.3f / %.3f m\n", a.armLengthLeft, a.armLengthRight, b.armLengthLeft,
                b.armLengthRight);
    std::printf("  shoulder width    %.3f -> %.3f m\n", a.shoulderWidth, b.shoulderWidth);
    std::printf("  torso, neck, eyes %.3f, %.3f, %.3f -> %.3f, %.3f, %.3f m\n", a.torsoLength, a.neckLength,
                a.eyesLength, b.torsoLength, b.neckLength, b.eyesLength);
    for (const PlausibilityWarning& w : checkPlausibility(profile)) std::printf("%s\n", warningLine(w, file.string()).c_str());
    std::printf("\nrewrote %s; wrote %s\n", file.c_str(), (out / "recording.csv").c_str());
    const int status = drawPictures(r, profile, avatar, avatarName, out, session.springBones, session.redo);
    printExerciseTimes(r);
    return status;
}

// cli.md: with no choice made, a live OpenXR runtime with a headset takes the session; the
// simulated user (--simulate) and --redo are the desktop's and headless's only.
bool headsetChosen(const Arguments& args) {
    if (args.has("--xr")) return true;
    if (args.has("--desktop") || args.has("--headless") || args.has("--simulate") || args.has("--redo")) return false;
    const xr::RuntimeProbe probe = xr::probeRuntime({.runtimeJson = loaderVariable(LoaderVariable::RuntimeJson),
                                                     .configHome = loaderVariable(LoaderVariable::ConfigHome),
                                                     .home = loaderVariable(LoaderVariable::Home),
                                                     .configDirs = loaderVariable(LoaderVariable::ConfigDirs)});
    if (probe.headset)
        std::printf("fitted-avatars: the OpenXR runtime '%s' has a headset: the session runs in it (--desktop or "
                    "--headless for the simulated user instead)\n",
                    probe.runtime.c_str());
    else
        std::printf("fitted-avatars: no headset: %s; the simulated user instead\n", probe.reason.c_str());
    std::fflush(stdout);
    return probe.headset;
}

// `session --xr` (xr_session.h).
int headsetSession(const Arguments& args, bool springBones, const std::optional<VmcRequest>& vmcAsked) {
    const std::string participant = args.value("--participant").value_or(kHeadsetParticipant);
    if (participant.empty() || participant.find_first_of(",\n\r\"") != std::string::npos)
        throw UsageError("--participant '" + participant + "' must be non-empty, without commas, quotes or line breaks");
    std::optional<std::filesystem::path> profile;
    if (auto p = args.value("--profile")) profile = *p;
    VmcSessionStream vmc(vmcAsked);
    return runXrSession({.out = args.value("--out").value_or("fitted-avatars-session"),
                         .avatarName = args.value("--avatar").value_or(kDefaultAvatar),
                         .chooseAvatar = !args.has("--avatar"),
                         .headless = args.has("--headless"),
                         .spectator = !args.has("--no-spectator"),
                         .profile = profile,
                         .participant = participant,
                         .springBones = springBones,
                         .vmc = &vmc});
}

// `session --profile FILE` without --redo: the window's exercises, or headless the profile session.
int profileSession(const Arguments& args, bool springBones, const std::optional<VmcRequest>& vmcAsked) {
    const ProfileSessionOptions loaded{.profile = *args.value("--profile"),
                                       .out = args.value("--out").value_or("fitted-avatars-session"),
                                       .avatarName = args.value("--avatar").value_or(kDefaultAvatar),
                                       .body = args.has("--simulate") ? readSimulatedBody(*args.value("--simulate"))
                                                                      : SimulatedBody{},
                                       .seed = simulatedUserSeed(),
                                       .springBones = springBones,
                                       .exercisesRecorded = {}};
    // As without --profile: a window where there is a display, headless where not.
    if (args.has("--desktop") || (!args.has("--headless") && displayAvailable())) {
        GuidedSessionOptions user;  // who wears the profile's devices in the window
        user.body = loaded.body;
        user.seed = simulatedUserSeed();
        user.springBones = springBones;
        VmcSessionStream vmc(vmcAsked);
        return runDesktopProfileSession(loaded, user, kPrint, vmc);
    }
    VmcSessionStream vmc(vmcAsked);
    ProfileSessionOptions headless = loaded;
    if (vmc) {
        // Streamed, the exercises go out in real time, unless the tests' hook asks for them fast.
        const bool paced = appHook(AppHook::SimPace) != "fast";
        // paced by value: it ends with this block, the call comes later.
        headless.exercisesRecorded = [&, paced](const Profile& profile, const Skeleton& avatar, const Recording& recording) {
            streamRecordedExercises(profile, avatar, loaded.avatarName, recording, loaded.profile.string(), vmc, paced);
        };
    }
    return runProfileSession(headless);
}

// The simulated user's calibration (or, --redo, one step of it): in the window, or headless.
int simulatedSession(const Arguments& args, bool springBones, const std::optional<VmcRequest>& vmcAsked) {
    const std::string avatarName = args.value("--avatar").value_or(kDefaultAvatar);
    const std::filesystem::path out = args.value("--out").value_or("fitted-avatars-session");
    GuidedSessionOptions session;
    session.body = args.has("--simulate") ? readSimulatedBody(*args.value("--simulate")) : SimulatedBody{};
    session.seed = simulatedUserSeed();
    session.simulation.outages = parseSimOutages(appHook(AppHook::SimDropout));
    session.springBones = springBones;
    std::optional<Profile> previous;
    if (auto redo = args.value("--redo")) {
        session.redo = parseRedoStep(*redo);
        if (!session.redo)
            throw UsageError("--redo '" + *redo + "' is not a step with something to redo: 1, 2a, 2b, 2c or 4 (step 3 "
                             "is redone with each of them)");
        previous = readProfile(*args.value("--profile"));
        session.previous = &*previous;
    }
    const Avatar avatar = resolveAvatar(avatarName);
    VmcSessionStream vmc(vmcAsked);
    // cli.md: with no runtime, a desktop window; with no display either, headless.
    const bool display = displayAvailable();
    if (args.has("--desktop") || (!args.has("--headless") && !previous && display)) {
        return runDesktopSession(session, kPrint, [&](const GuidedSessionResult& r, const Avatar& chosen, const std::string& name) {
            return saveCalibration(r, out, chosen, name, false, session.springBones);
        }, [&] { return calibrate(session, out, avatar, avatarName, vmc); }, avatar, avatarName, out, vmc);
    }
    return previous ? redoStep(session, *args.value("--profile"), out, avatar, avatarName, vmc)
                    : calibrate(session, out, avatar, avatarName, vmc);
}

}  // namespace

int runSession(const VerbArgs& argv) {
    const Arguments args(argv,
                         {"--simulate", "--avatar", "--profile", "--redo", "--out", "--participant", "--spring-bones",
                          kVmcOption, kVmcRateOption},
                         {"--xr", "--desktop", "--headless", "--no-spectator", kVmcUnbundledSwitch});
    if (args.help()) {
        std::fputs(kSessionHelp, stdout);
        return 0;
    }
    if (!args.positionals().empty()) throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    const bool springBones = args.onOff("--spring-bones", true);
    const std::optional<VmcRequest> vmcAsked = vmcRequest(args);
    const bool xr = headsetChosen(args);
    if (args.has("--no-spectator") && (!xr || args.has("--headless")))
        throw UsageError("--no-spectator turns off the desktop window of the headset session: only with --xr, not --headless");
    if (args.has("--participant") && !xr)
        throw UsageError("--participant files the headset's questionnaire: only with --xr");
    if (xr && args.has("--redo"))
        throw UsageError("--redo redoes a step of the simulated user's calibration: not with --xr");
    if (xr && !args.has("--desktop") && !args.has("--simulate")) return headsetSession(args, springBones, vmcAsked);
    if (args.has("--xr")) {
        std::fprintf(stderr, "fitted-avatars session: --xr with --simulate or --desktop is not implemented yet; run "
                             "--xr [--headless] [--profile P.json], or --desktop, or headless with the simulated user\n");
        return 1;
    }
    if (args.has("--desktop") && (args.has("--headless") || args.has("--redo")))
        throw UsageError("--desktop runs the session in a window: not with --headless or --redo (--profile FILE "
                         "--redo STEP redoes a step headless)");
    if (args.has("--redo") && !args.has("--profile")) throw UsageError("--redo needs --profile FILE, the profile to redo a step of");
    if (args.has("--profile") && !args.has("--redo")) return profileSession(args, springBones, vmcAsked);
    return simulatedSession(args, springBones, vmcAsked);
}

}  // namespace fa
