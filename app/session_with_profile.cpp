#include "session_with_profile.h"

#include <cstdio>

#include "avatar_source.h"
#include "error.h"
#include "plausibility.h"
#include "profile_io.h"
#include "recording_io.h"
#include "session_pictures.h"
#include "simulation.h"
#include "skeleton_fit.h"
#include "text.h"
#include "vk_check.h"

namespace fa {
namespace {

std::string vec(const Vec3& v) { return formatText("(%.3f, %.3f, %.3f)", v.x, v.y, v.z); }

// The simulated user puts on the devices the profile names: the same hardware as last time.
void wearProfileDevices(Recording& recording, const CalibrationTruth& truth, const Profile& profile) {
    for (RecordedDevice& d : recording.devices)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (d.id == truth.roles[part]) {
                d.id = profile.roles[part];
                break;
            }
}

// The legs exercise after the arms exercise, one second apart, as one recording.
Recording oneAfterTheOther(const Recording& arms, const Recording& legs, double& out_legsStart) {
    Recording all = arms;
    out_legsStart = arms.frames.back().time + 1.0;
    for (Frame f : legs.frames) {
        f.time += out_legsStart;
        all.frames.push_back(std::move(f));
    }
    for (auto& [key, value] : all.metadata)
        if (key == "source") value = "fitted-avatars session --profile: the simulated user's arms, then legs exercise";
    return all;
}

}  // namespace

SimulatedExercises simulateExercises(const Profile& profile, const SimulatedBody& body, std::uint64_t seed) {
    Simulation arms = simulate(SimScript::Arms, body, seed);
    Simulation legs = simulate(SimScript::Legs, body, seed);
    wearProfileDevices(arms.recording, arms.calibration, profile);
    wearProfileDevices(legs.recording, legs.calibration, profile);
    SimulatedExercises e;
    e.both = oneAfterTheOther(arms.recording, legs.recording, e.legsStart);
    e.arms = std::move(arms.recording);
    e.legs = std::move(legs.recording);
    return e;
}

std::vector<std::string> describeProfile(const Profile& p) {
    std::vector<std::string> out;
    std::string roles;
    for (int part = 0; part < kBodyPartCount; ++part)
        roles += formatText("%s%s %s", part ? ", " : "", bodyPartName(static_cast<BodyPart>(part)), p.roles[part].c_str());
    out.push_back("  roles             " + roles);
    const Measurements& m = p.measurements;
    out.push_back(formatText("  eye height        %.3f m; arms %.3f / %.3f m (left / right); leg L_leg %.3f m", m.eyeHeight,
                             m.armLengthLeft, m.armLengthRight, m.legLength));
    out.push_back(formatText("  torso, neck, eyes %.3f, %.3f, %.3f m; shoulder width %.3f m", m.torsoLength, m.neckLength,
                             m.eyesLength, m.shoulderWidth));
    out.push_back("  shoulder centres  " + vec(p.joints.leftShoulder) + " / " + vec(p.joints.rightShoulder) + "; neck " +
                  vec(p.joints.neck) + "; head centre in the HMD " + vec(p.headCenter));
    out.push_back(p.hips ? formatText("  hip joints        in the root tracker's frame, hip to foot %.3f / %.3f m",
                                      p.hips->leftLegLength, p.hips->rightLegLength)
                         : std::string("  hip joints        none (no leg swings): the legs use L_leg"));
    std::string fits;
    for (int f = 0; f < kFitCount; ++f)
        if (p.fit[f])
            fits += formatText("%s%s %d points %.1f s", fits.empty() ? "" : ", ", fitName(static_cast<FitName>(f)),
                               p.fit[f]->points, p.fit[f]->seconds);
    out.push_back("  fits              " + (fits.empty() ? std::string("none recorded") : fits));
    out.push_back(p.walkin ? formatText("  walk-in           at %.2f s, the avatar at x %.2f, z %.2f, yaw %.0f deg",
                                        p.walkin->time, p.walkin->spot.x, p.walkin->spot.z, p.walkin->spot.yawDeg)
                           : std::string("  walk-in           none: no tracker offsets (redo it with --redo 4)"));
    if (!p.tpose) out.push_back("  T-pose record     none (an older profile): --redo needs a new whole calibration");
    return out;
}

std::vector<std::string> plausibilityLines(const Profile& profile, const std::filesystem::path& profilePath) {
    std::vector<std::string> out;
    for (const PlausibilityWarning& w : checkPlausibility(profile))
        out.push_back(warningLine(w, profilePath.string()));
    return out;
}

void printLoadedProfile(const Profile& profile, const std::filesystem::path& file) {
    std::printf("fitted-avatars: loaded %s, skipping calibration\n", file.c_str());
    for (const std::string& line : describeProfile(profile)) std::printf("%s\n", line.c_str());
    for (const std::string& line : plausibilityLines(profile, file)) std::printf("%s\n", line.c_str());
}

void printFittedAvatar(const Profile& profile, const Skeleton& avatar, const std::string& avatarName) {
    const FittedSkeleton fitted = fitSkeleton(avatar, profile, ScalingMethod::Fitted);
    std::printf("step 3, skeleton adjustment of %s (fitted): uniform scale %.3f\n", avatarName.c_str(), fitted.uniformScale);
    for (const ChainReport& c : fitted.chains)
        std::printf("  %-15s %.3f m -> %.3f m  (%s)\n", c.chain.c_str(), c.original, c.fitted, c.target.c_str());
}

std::optional<std::string> whyNoExercisesInWindow(const Profile& profile, const std::filesystem::path& file) {
    if (!profile.walkin)
        return "it has no walk-in, so no tracker offsets to drive the avatar with (fitted-avatars session --profile " +
               file.string() + " --redo 4 takes them)";
    if (!profile.tpose)
        return std::string("it has no T-pose record (an older profile), so its measured joints cannot be carried to the "
                           "walk-in (a new calibration, fitted-avatars session, makes one)");
    return std::nullopt;
}

int runProfileSession(const ProfileSessionOptions& o) {
    const Profile profile = readProfile(o.profile);
    const Avatar avatar = resolveAvatar(o.avatarName);
    printLoadedProfile(profile, o.profile);
    printFittedAvatar(profile, avatar.skeleton, o.avatarName);

    // The exercises, by the simulated user wearing the profile's devices.
    std::printf("exercises: the simulated user does the arms exercise (circles, up, forward), then the legs "
                "exercise (squats)\n");
    const SimulatedExercises simulated = simulateExercises(profile, o.body, o.seed);
    const Recording& recording = simulated.both;
    const double legsStart = simulated.legsStart;
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) throw InputError("cannot create '" + o.out.string() + "': " + ec.message());
    writeRecording(o.out / "recording.csv", recording);
    std::printf("wrote %s\n", (o.out / "recording.csv").c_str());
    if (o.exercisesRecorded) o.exercisesRecorded(profile, avatar.skeleton, recording);

    const WalkinSpot spot = profile.walkin ? profile.walkin->spot : simulated.arms.walkinSpot;
    std::vector<ExerciseRecording> exercises = {
        {&recording, "exercise_arms.png", "the arms exercise: circling, the avatar on the user", 8.0},
        {&recording, "exercise_legs.png", "the legs exercise: squatting, the avatar on the user", legsStart + 2.5},
    };
    if (!profile.walkin)
        std::printf("no walk-in in the profile, so no tracker offsets: the exercises are not drawn on the avatar "
                    "(fitted-avatars session --profile %s --redo 4 takes them)\n",
                    o.profile.c_str());
    try {
        for (const StepPicture& p : writeProfilePictures(profile, avatar, o.avatarName, spot, exercises, o.out, o.springBones))
            std::printf("  %-26s %5.1f s  %s\n", p.file.c_str(), p.time, p.caption.c_str());
    } catch (const render::GpuError& e) {
        std::fprintf(stderr, "fitted-avatars session: no pictures: %s\n", e.what());
        return 1;
    }
    return 0;
}

}  // namespace fa
