#include "exercising_user_devices.h"

#include <algorithm>

namespace fa {
namespace {

SimulationOptions exerciseNoise(SimulationOptions o) {
    o.outages.clear();  // the calibration's outages are at its own times
    return o;
}

}  // namespace

ExercisingUserDevices::ExercisingUserDevices(const GuidedSessionOptions& o, const Profile& profile)
    : stream_(o.body, o.seed, exerciseNoise(o.simulation)),
      user_(o.body, stream_.style(), homeAfterWalkin(stream_.placement())), devices_(stream_.devices()) {
    const bool sameIds = std::any_of(devices_.begin(), devices_.end(), [&](const RecordedDevice& d) {
        return std::find(profile.roles.begin(), profile.roles.end(), d.id) != profile.roles.end();
    });
    if (sameIds) return;
    for (RecordedDevice& d : devices_)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (d.id == stream_.ids()[part]) {
                d.id = profile.roles[part];
                break;
            }
}

std::optional<double> ExercisingUserDevices::nextMoment() {
    if (!pending_) pending_ = stream_.nextTime();
    if (*pending_ > until_) return std::nullopt;
    time_ = *pending_;
    pending_.reset();
    return time_;
}

std::optional<Frame> ExercisingUserDevices::devicesAt(SessionPrompt) {
    return stream_.frame(time_, user_.stateAt(time_), joints_);
}

BasketballRoom ExercisingUserDevices::room() const {
    const SimPlacement home = homeAfterWalkin(stream_.placement());
    BasketballRoom room;
    room.centre = home.origin;
    room.forward = yawRotation(home.yaw) * Vec3(0, 0, -1);
    return room;
}

WindowExercises::WindowExercises(const GuidedSessionOptions& o, const GuidedSessionResult& r, const Avatar& avatar,
                                       const std::string& avatarName, const ExercisePlan& plan, CalibrationLog print)
    : devices_(o, r.profile) {
    ExerciseRunOptions options;
    options.dropoutSeconds = o.dropoutSeconds;
    run_ = std::make_unique<ExerciseRun>(
        ExerciseSetup{r.profile, avatar.skeleton, avatarName, r.recording.wristOffset, devices_.room(), o.seed, plan},
        devices_.devices(), options, std::move(print));
    run_->exercises().swingSpringBones(avatar.springBones, o.springBones);
    run_->exercises().steer(devices_.user(), devices_.joints());
}

void WindowExercises::advanceTo(double seconds) {
    devices_.playTo(seconds);
    while (run_->step(devices_)) {
    }
    run_->clockAt(seconds);
}

}  // namespace fa
