// `fitted-avatars animate REC.csv --profile P.json [--avatar NAME|FILE] [--method fitted|uniform]
//  --out JOINTS.csv [--bvh MOTION.bvh] [--vmc HOST:PORT|default [--vmc-unbundled] [--vmc-rate HZ]]`
#include <chrono>
#include <charconv>
#include <cmath>
#include <optional>
#include <cstdio>
#include <memory>

#include "arguments.h"
#include "atomic_file.h"
#include "avatar_source.h"
#include "bvh_writer.h"
#include "joints_csv.h"
#include "pose_solver.h"
#include "profile_io.h"
#include "recording_io.h"
#include "role_samples.h"
#include "usage_error.h"
#include "verbs.h"
#include "vmc_option.h"
#include "walkin_offsets.h"

namespace fa {

static constexpr const char* kAnimateHelp = R"(usage: fitted-avatars animate REC.csv --profile P.json [--avatar NAME|FILE] [--method fitted|uniform] --out JOINTS.csv [--bvh MOTION.bvh]
                        [--vmc HOST:PORT|default [--vmc-unbundled] [--vmc-rate HZ]]

Drives an avatar from a recording with the profile's calibration and writes every humanoid
joint at every sample (time,joint,x,y,z; stage space, metres; VRM bone names, where each bone
begins). Samples before all six devices have been seen once are left out; a device that drops
out holds its last pose.
--avatar   a preset or a .glb, .gltf or .vrm file; default the avatar of the profile's offsets,
           else SA_male
--method   fitted (default): steps 3's chains; uniform: the eye-height scale only
Offsets are recomputed from the profile's walk-in for the avatar and method asked for (from
the measured joints where the profile has its T-pose record, else as the paper takes them).
--bvh      also the motion on the fitted skeleton as BVH: Y up, metres, ZXY Euler angles in
           degrees; frame 0 the fitted T-pose, then one frame every 1/90 s from JOINTS.csv's
           first sample, each the pose of the last sample at or before its time
--vmc      also the pose live by the VMC protocol (OSC over UDP) to HOST:PORT, paced in real
           time by the recording's times; `default` is 127.0.0.1:39539, VMC's usual receiver
           port. Root/Pos, a Bone/Pos for each humanoid bone (Unity's HumanBodyBones names,
           Unity's left-handed frame, rotations local to the rest pose), OK and T a frame,
           one OSC bundle a frame (split to stay under 1400 bytes a datagram)
--vmc-unbundled  one datagram a message instead of bundles
--vmc-rate HZ    at most HZ frames a second (default 60)
)";

// animate --bvh's frame rate (app/README.md): the headsets' usual 90 Hz, fixed, so that a
// file's frames do not depend on the recorder's sampling.
constexpr double kBvhRate = 90.0;

namespace {

void appendNumber(std::string& out, double v) {
    char buffer[32];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, end);
}

// JOINTS.csv's rows of one sample: time,joint,x,y,z for each of `joints`, where each begins.
void appendJointRows(std::string& csv, double time, const std::vector<glm::dmat4>& world, const Skeleton& skeleton,
                     const std::vector<HumanBone>& joints) {
    for (HumanBone b : joints) {
        const Vec3 p(world[skeleton.bone[index(b)]][3]);
        appendNumber(csv, time);
        csv += ',';
        csv += humanBoneName(b);
        for (int i = 0; i < 3; ++i) {
            csv += ',';
            appendNumber(csv, p[i]);
        }
        csv += '\n';
    }
}

}  // namespace

int runAnimate(const VerbArgs& argv) {
    const Arguments args(argv, {"--profile", "--avatar", "--method", "--out", "--bvh", kVmcOption, kVmcRateOption},
                         {kVmcUnbundledSwitch});
    if (args.help()) {
        std::fputs(kAnimateHelp, stdout);
        return 0;
    }
    if (args.positionals().size() != 1) throw UsageError("needs exactly one REC.csv");
    ScalingMethod method = ScalingMethod::Fitted;
    if (auto m = args.value("--method")) {
        if (*m == "uniform") method = ScalingMethod::Uniform;
        else if (*m != "fitted") throw UsageError("--method '" + *m + "' is not fitted or uniform");
    }
    const std::string out = args.required("--out");
    const std::optional<VmcRequest> vmcAsked = vmcRequest(args);
    const Recording recording = readRecording(args.positionals()[0]);
    const std::string profilePath = args.required("--profile");
    const Profile profile = readProfile(profilePath);
    const std::string avatarName =
        args.value("--avatar").value_or(profile.offsets ? profile.offsets->avatar : std::string(kDefaultAvatar));

    const RoleSamples samples = samplesByRole(recording, profile, profilePath, args.positionals()[0]);

    const FittedSkeleton fitted = fitSkeleton(resolveAvatarSkeleton(avatarName), profile, method);
    const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
    const TrackerOffsets offsets = computeWalkinOffsets(profile, fitted, avatarName, method, mode).offsets;
    const PoseSolver solver(fitted, offsets, profile, recording.wristOffset);

    std::string csv = "time,joint,x,y,z\n";
    std::vector<glm::dmat4> world;
    const std::vector<HumanBone> joints = jointsCsvBones(fitted.skeleton);
    const std::optional<std::string> bvhPath = args.value("--bvh");
    const double t0 = samples.times.empty() ? 0.0 : samples.times.front();
    // Frame i >= 1 is at t0 + (i - 1) / rate; a microsecond's slack keeps a sample that falls on
    // a frame's time from being missed by rounding.
    const size_t motionFrames =
        samples.times.empty() ? 0 : static_cast<size_t>(std::floor((samples.times.back() - t0) * kBvhRate + 1e-6)) + 1;
    std::optional<BvhWriter> bvh;
    if (bvhPath) {
        bvh.emplace(fitted.skeleton, motionFrames + 1, 1.0 / kBvhRate);
        bvh->frame(modelTransforms(fitted.skeleton));
    }
    std::unique_ptr<VmcSender> vmc;
    if (vmcAsked) vmc = openVmcSender(*vmcAsked, fitted.skeleton, "animate");
    // The stream is paced by the recording: sample k leaves at the start plus its time from t0.
    const auto wallStart = std::chrono::steady_clock::now();
    size_t nextFrame = 0;  // of the motion frames
    for (size_t k = 0; k < samples.times.size(); ++k) {
        solver.solve(samples.devices[k], world);
        if (vmc) {
            waitForStreamTime(wallStart, samples.times[k] - t0);
            vmc->send(world, samples.times[k], VmcCalibrationState::Calibrated);
        }
        const double until = k + 1 < samples.times.size() ? samples.times[k + 1] : samples.times[k] + 1.0;
        while (bvh && nextFrame < motionFrames && t0 + nextFrame / kBvhRate < until - 1e-6) {
            bvh->frame(world);
            ++nextFrame;
        }
        appendJointRows(csv, samples.times[k], world, fitted.skeleton, joints);
    }
    const std::string motion = bvh ? bvh->finish() : std::string();
    writeFileAtomically(out, csv);
    std::printf("animate: %s (%s) over %zu samples, %zu joints each, written to %s\n", avatarName.c_str(),
                scalingMethodName(method), samples.times.size(), joints.size(), out.c_str());
    if (bvh) {
        writeFileAtomically(*bvhPath, motion);
        std::printf("animate: BVH of %zu joints, the T-pose and %zu frames at %g Hz, written to %s\n",
                    fitted.skeleton.joints.size(), motionFrames, kBvhRate, bvhPath->c_str());
    }
    if (vmc)
        std::printf("animate: VMC, %zu frames sent to %s, %zu datagrams failed\n", vmc->framesSent(),
                    vmc->describe().c_str(), vmc->failedSends());
    return 0;
}

}  // namespace fa
