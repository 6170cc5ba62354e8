#pragma once
// A recording's devices by the body part the profile gave them (step 1's roles), sample by
// sample: what the pose solver takes each frame. Shared by every verb that replays a
// recording through a calibrated avatar (animate, evaluate, render).
#include <string>
#include <vector>

#include "profile.h"
#include "recording.h"

namespace fa {

struct RoleSamples {
    std::vector<double> times;                 // seconds, the recording's sample times
    std::vector<PerBodyPart<Pose>> devices;    // stage space, by body part, at each time
    PerBodyPart<double> firstSeen{};           // seconds: each role's device's first sample
                                               // (infinity when it never reported)
};

// Every frame from the first at which all six devices have been seen. A device that drops out
// holds its last pose (documented in the README). Throws InputError when a role's device is
// not in the recording, naming the role, the device and `recordingName`.
RoleSamples samplesByRole(const Recording& recording, const Profile& profile, const std::string& profileName,
                          const std::string& recordingName);

}  // namespace fa
