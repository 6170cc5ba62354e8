#include "xr_profile_start.h"

#include "error.h"
#include "profile_io.h"
#include "text.h"

namespace fa {
namespace {

DeviceKind kindWornOn(BodyPart part) {
    switch (part) {
        case BodyPart::Head: return DeviceKind::Hmd;
        case BodyPart::LeftHand:
        case BodyPart::RightHand: return DeviceKind::Controller;
        default: return DeviceKind::Tracker;
    }
}

constexpr const char* kCalibrateAfresh = "calibrate afresh: fitted-avatars session --xr";

}  // namespace

Profile readHeadsetProfile(const std::string& path) {
    Profile p = readProfile(path);
    if (!p.walkin)
        throw InputError(path + ": the profile has no walk-in, so no tracker offsets to drive the avatar with "
                                "(fitted-avatars session --profile " + path + " --redo 4 takes them)");
    // The avatar is posed with the measured joints carried to the walk-in (WalkinMode::Measured),
    // which needs step 1's record; an older profile has none.
    if (!p.tpose)
        throw InputError(path + ": the profile has no T-pose record (an older profile), so the measured joints cannot "
                                "be carried to the walk-in; " + kCalibrateAfresh);
    return p;
}

PerBodyPart<int> profileDevicesIn(const Profile& profile, const std::vector<RecordedDevice>& devices,
                                  const std::string& profilePath) {
    PerBodyPart<int> deviceOf{};
    for (int part = 0; part < kBodyPartCount; ++part) {
        const BodyPart b = static_cast<BodyPart>(part);
        deviceOf[part] = -1;
        for (size_t d = 0; d < devices.size(); ++d)
            if (devices[d].id == profile.roles[part]) deviceOf[part] = static_cast<int>(d);
        if (deviceOf[part] < 0)
            throw InputError(profilePath + ": the profile's " + bodyPartName(b) + " device '" + profile.roles[part] +
                             "' is not one of this OpenXR session's devices (the profile was made with other "
                             "hardware: " + kCalibrateAfresh + ")");
        const DeviceKind kind = devices[deviceOf[part]].kind;
        if (kind != kindWornOn(b))
            throw InputError(profilePath + ": the profile's " + bodyPartName(b) + " device '" + profile.roles[part] +
                             "' is a " + deviceKindName(kind) + " in this session, not a " +
                             deviceKindName(kindWornOn(b)) + " (" + kCalibrateAfresh + ")");
    }
    return deviceOf;
}

std::optional<ExerciseStart> exerciseStartFromProfile(const PerBodyPart<int>& deviceOf,
                                                      const std::vector<std::optional<Pose>>& latest, double time) {
    for (int d : deviceOf)
        if (!latest[d]) return std::nullopt;
    return ExerciseStart{time, *latest[deviceOf[index(BodyPart::Root)]], *latest[deviceOf[index(BodyPart::Head)]]};
}

std::vector<std::string> roleWarnings(const PerBodyPart<int>& deviceOf, const std::vector<std::optional<Pose>>& latest) {
    auto at = [&](BodyPart p) { return latest[deviceOf[index(p)]]->position; };
    std::vector<std::string> out;
    const Vec3 waist = at(BodyPart::Root), left = at(BodyPart::LeftFoot), right = at(BodyPart::RightFoot);
    if (waist.y <= left.y || waist.y <= right.y)
        out.push_back(formatText("the profile's waist tracker stands at %.2f m, not above both feet's (%.2f, %.2f m): "
                                 "the trackers are worn otherwise than when the profile was made; %s",
                                 waist.y, left.y, right.y, kCalibrateAfresh));
    const Pose& hmd = *latest[deviceOf[index(BodyPart::Head)]];
    Vec3 r = rightOf(hmd);
    r.y = 0;
    if (glm::length(r) > 1e-6 && glm::dot(left - right, glm::normalize(r)) > 0)
        out.push_back(std::string("the profile's left foot tracker is on the HMD's right of its right foot's: the feet's "
                                  "trackers are swapped since the profile was made; ") + kCalibrateAfresh);
    return out;
}

}  // namespace fa
