#include "xr_device_source.h"

#include <string>

namespace fa::xr {

std::string deviceIdOfUserPath(const char* userPath) {
    std::string id = userPath[0] == '/' ? userPath + 1 : userPath;
    for (char& c : id)
        if (c == '/') c = '_';
    return id;
}

namespace {

std::vector<RecordedDevice> slotDevices() {
    std::vector<RecordedDevice> devices;
    for (int s = 0; s < kUserPathCount; ++s) {
        const DeviceKind kind = s == 0 ? DeviceKind::Hmd : s <= 2 ? DeviceKind::Controller : DeviceKind::Tracker;
        devices.push_back({deviceIdOfUserPath(userPathText(static_cast<UserPath>(s))), kind});
    }
    return devices;
}

}  // namespace

DeviceSource::DeviceSource(Input& input, CalibrationLog say)
    : input_(input), say_(std::move(say)), devices_(slotDevices()), continuity_(devices_) {}

std::optional<Frame> DeviceSource::frameAt(XrTime time) {
    const auto states = input_.read(time);
    lastRead_ = states;
    Frame frame;
    for (int s = 0; s < kUserPathCount; ++s) {
        if (!states[s].tracked) continue;
        frame.samples.push_back({s, states[s].pose, devices_[s].kind == DeviceKind::Controller && states[s].trigger});
    }
    if (frame.samples.empty()) return std::nullopt;
    if (!firstTime_) firstTime_ = time;
    frame.time = *secondsAt(time);
    // The runtime's slots are roles; a role handed to another device must not move the device.
    return continuity_.follow(frame, say_);
}

std::optional<double> DeviceSource::secondsAt(XrTime time) const {
    if (!firstTime_) return std::nullopt;
    return static_cast<double>(time - *firstTime_) * 1e-9;
}

}  // namespace fa::xr
