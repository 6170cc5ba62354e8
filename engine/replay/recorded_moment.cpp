#include "recorded_moment.h"

#include <algorithm>
#include <cstdio>

#include "error.h"
#include "pose_solver.h"
#include "role_samples.h"
#include "skinning.h"
#include "spring_bone_animator.h"
#include "walkin_offsets.h"

namespace fa {
namespace {

// The springs stepped from the moment every device has been seen up to `time`, each step on
// the pose solved from the devices then (each holding its last pose), and the result put on
// `world`, the pose at `time`.
void swingSprings(const RoleSamples& samples, const PoseSolver& solver, const Avatar& avatar,
                  const FittedSkeleton& fitted, double time, std::vector<glm::dmat4>& world) {
    SpringBoneAnimator springs(avatar.springBones, fitted, true);
    if (!springs.active()) return;
    double start = samples.firstSeen[0];
    for (double seen : samples.firstSeen) start = std::max(start, seen);
    std::vector<glm::mat4> pose(solver.jointCount());
    size_t k = 0;
    for (long long n = 0;; ++n) {
        const double t = start + double(n) / SpringBoneAnimator::kStepHz;
        if (t >= time) break;
        while (k + 1 < samples.times.size() && samples.times[k + 1] <= t) ++k;
        solver.solve(samples.devices[k], pose);
        springs.animate(t, pose);
    }
    springs.animate(time, world);
}

}  // namespace

RecordedMoment recordedMoment(const Recording& recording, const std::string& recordingName, const Profile& profile,
                              const std::string& profileName, const Avatar& avatar, const std::string& avatarName,
                              double time, bool springBones) {
    // The profile's roles name devices of this recording; each holds its last pose up to T.
    const RoleSamples samples = samplesByRole(recording, profile, profileName, recordingName);
    for (int part = 0; part < kBodyPartCount; ++part)
        if (!(samples.firstSeen[part] <= time)) {
            char when[48];
            std::snprintf(when, sizeof when, "%g s", time);
            throw InputError(recordingName + ": the " + bodyPartName(static_cast<BodyPart>(part)) + " device ('" +
                             profile.roles[part] + "') has not been seen by " + when);
        }
    size_t k = 0;
    while (k + 1 < samples.times.size() && samples.times[k + 1] <= time) ++k;
    RecordedMoment m;
    m.devices = samples.devices[k];
    const FittedSkeleton fitted = fitSkeleton(avatar.skeleton, profile, ScalingMethod::Fitted);
    const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
    const TrackerOffsets offsets = computeWalkinOffsets(profile, fitted, avatarName, ScalingMethod::Fitted, mode).offsets;
    const PoseSolver solver(fitted, offsets, profile, recording.wristOffset);
    std::vector<glm::dmat4> world;
    solver.solve(m.devices, world);
    if (springBones) swingSprings(samples, solver, avatar, fitted, time, world);
    for (const glm::dmat4& j : skinningPalette(world, fitted, avatar.inverseBind)) m.palette.emplace_back(j);

    m.facing = profile.walkin  ? profile.walkin->devices[index(BodyPart::Head)]
               : profile.tpose ? profile.tpose->devices[index(BodyPart::Head)]
                               : m.devices[index(BodyPart::Head)];
    return m;
}

}  // namespace fa
