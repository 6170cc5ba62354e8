#include "role_samples.h"

#include <algorithm>
#include <limits>

#include "error.h"

namespace fa {

RoleSamples samplesByRole(const Recording& recording, const Profile& profile, const std::string& profileName,
                          const std::string& recordingName) {
    PerBodyPart<int> deviceOf;
    for (int part = 0; part < kBodyPartCount; ++part) {
        deviceOf[part] = -1;
        for (size_t d = 0; d < recording.devices.size(); ++d)
            if (recording.devices[d].id == profile.roles[part]) deviceOf[part] = static_cast<int>(d);
        if (deviceOf[part] < 0)
            throw InputError(profileName + ": roles." + bodyPartName(static_cast<BodyPart>(part)) + ": device '" +
                             profile.roles[part] + "' is not in " + recordingName);
    }
    RoleSamples out;
    out.firstSeen.fill(std::numeric_limits<double>::infinity());
    PerBodyPart<Pose> latest;
    PerBodyPart<bool> seen{};
    for (const Frame& frame : recording.frames) {
        for (const DeviceSample& s : frame.samples)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (deviceOf[part] == s.device) {
                    latest[part] = s.pose;
                    if (!seen[part]) out.firstSeen[part] = frame.time;
                    seen[part] = true;
                }
        if (std::find(seen.begin(), seen.end(), false) != seen.end()) continue;
        out.times.push_back(frame.time);
        out.devices.push_back(latest);
    }
    return out;
}

}  // namespace fa
