#include "dropout_watch.h"

#include "text.h"

namespace fa {
namespace {

const char* roleWords(BodyPart part) {
    switch (part) {
        case BodyPart::Head: return "the headset";
        case BodyPart::LeftHand: return "the left controller";
        case BodyPart::RightHand: return "the right controller";
        case BodyPart::Root: return "the waist tracker";
        case BodyPart::LeftFoot: return "the left foot tracker";
        case BodyPart::RightFoot: return "the right foot tracker";
    }
    return "?";
}

}  // namespace

std::string deviceByRole(const std::vector<RecordedDevice>& devices, const std::optional<TrackerIdentification>& roles,
                         int device) {
    const std::string& id = devices[device].id;
    if (roles)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (roles->device[part] == device) return formatText("%s (%s)", roleWords(static_cast<BodyPart>(part)), id.c_str());
    switch (devices[device].kind) {
        case DeviceKind::Hmd: return "the headset (" + id + ")";
        case DeviceKind::Controller: return "a controller (" + id + ")";
        case DeviceKind::Tracker: return "a tracker (" + id + ")";
    }
    return id;
}

DropoutWatch::DropoutWatch(size_t deviceCount, double dropoutSeconds)
    : dropoutSeconds_(dropoutSeconds), lastSeen_(deviceCount, 0.0) {}

void DropoutWatch::seen(int device, double time) {
    if (device >= 0 && device < static_cast<int>(lastSeen_.size())) lastSeen_[device] = time;
}

std::optional<RecordingEvent> DropoutWatch::check(double t, const std::vector<RecordedDevice>& devices,
                                                  const std::optional<TrackerIdentification>& roles,
                                                  const CalibrationLog& say) {
    std::vector<int> missing;
    for (size_t d = 0; d < lastSeen_.size(); ++d)
        if (t - lastSeen_[d] > dropoutSeconds_) missing.push_back(static_cast<int>(d));
    if (!paused_ && !missing.empty()) {
        std::string who;
        for (int d : missing) who += (who.empty() ? "" : ", ") + deviceByRole(devices, roles, d);
        if (say)
            say(formatText("session paused at %.2f s: %s %s not tracked; waiting for %s", t, who.c_str(),
                           missing.size() > 1 ? "are" : "is", missing.size() > 1 ? "them" : "it"));
        paused_ = true;
        pausedFor_ = who;
        pauseStart_ = t;
        ++pauses_;
        return RecordingEvent{t, "pause", who + " not tracked"};
    }
    if (paused_ && missing.empty()) {
        if (say)
            say(formatText("session resumed at %.2f s: every device is tracked again, after %.1f s", t, t - pauseStart_));
        paused_ = false;
        pausedFor_.clear();
        pausedSeconds_ += t - pauseStart_;
        return RecordingEvent{t, "resume", ""};
    }
    return std::nullopt;
}

}  // namespace fa
