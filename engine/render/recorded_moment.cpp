#include "recorded_moment.h"

#include <cstdio>

#include "error.h"
#include "pose_solver.h"
#include "skinning.h"
#include "walkin_offsets.h"

namespace fa::render {

RecordedMoment recordedMoment(const Recording& recording, const std::string& recordingName, const Profile& profile,
                              const std::string& profileName, const Avatar& avatar, const std::string& avatarName,
                              double time) {
    // The profile's roles name devices of this recording.
    PerBodyPart<int> deviceOf;
    for (int part = 0; part < kBodyPartCount; ++part) {
        deviceOf[part] = -1;
        for (size_t d = 0; d < recording.devices.size(); ++d)
            if (recording.devices[d].id == profile.roles[part]) deviceOf[part] = static_cast<int>(d);
        if (deviceOf[part] < 0)
            throw InputError(profileName + ": roles." + bodyPartName(static_cast<BodyPart>(part)) + ": device '" +
                             profile.roles[part] + "' is not in " + recordingName);
    }
    RecordedMoment m;
    PerBodyPart<bool> seen{};
    for (const Frame& frame : recording.frames) {
        if (frame.time > time) break;
        for (const DeviceSample& s : frame.samples)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (deviceOf[part] == s.device) {
                    m.devices[part] = s.pose;
                    seen[part] = true;
                }
    }
    for (int part = 0; part < kBodyPartCount; ++part)
        if (!seen[part]) {
            char when[48];
            std::snprintf(when, sizeof when, "%g s", time);
            throw InputError(recordingName + ": the " + bodyPartName(static_cast<BodyPart>(part)) + " device ('" +
                             profile.roles[part] + "') has not been seen by " + when);
        }

    const FittedSkeleton fitted = fitSkeleton(avatar.skeleton, profile, ScalingMethod::Fitted);
    const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
    const TrackerOffsets offsets = computeWalkinOffsets(profile, fitted, avatarName, ScalingMethod::Fitted, mode).offsets;
    const PoseSolver solver(fitted, offsets, profile, recording.wristOffset);
    std::vector<glm::dmat4> world;
    solver.solve(m.devices, world);
    for (const glm::dmat4& j : skinningPalette(world, fitted, avatar.inverseBind)) m.palette.emplace_back(j);

    m.facing = profile.walkin  ? profile.walkin->devices[index(BodyPart::Head)]
               : profile.tpose ? profile.tpose->devices[index(BodyPart::Head)]
                               : m.devices[index(BodyPart::Head)];
    return m;
}

}  // namespace fa::render
