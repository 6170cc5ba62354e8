#pragma once
// One moment of a recording as the renderer needs it: every device's pose (each holding its
// last pose up to the moment, as `animate` does), where the user faced the mirror, and the
// avatar's skinning palette, fitted and posed with the profile's calibration (steps 3 and 4,
// the pose solver).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "avatar.h"
#include "profile.h"
#include "recording.h"

namespace fa {

struct RecordedMoment {
    PerBodyPart<Pose> devices;       // stage space
    Pose facing;                     // the HMD when the user faced the mirror: the walk-in's,
                                     // else the T-pose's, else the HMD at the moment
    std::vector<glm::mat4> palette;  // per avatar joint, rest model space to stage space
};

// recordingName, profileName: for messages. Throws InputError naming the file and field when a
// role's device is not in the recording, when a device has not been seen by `time`, or when
// the profile cannot drive the avatar (no walk-in). springBones: the avatar's spring bones
// (spring_bone_animator.h) stepped at 90 Hz from the first moment every device has been seen
// up to `time`, on the pose solved at every step, so the same moment always gives the same
// picture; false: the pose solver's pose as it is (the `--spring-bones off` switch).
RecordedMoment recordedMoment(const Recording& recording, const std::string& recordingName, const Profile& profile,
                              const std::string& profileName, const Avatar& avatar, const std::string& avatarName,
                              double time, bool springBones = true);

}  // namespace fa
