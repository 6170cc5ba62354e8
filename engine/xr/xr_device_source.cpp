#include "xr_device_source.h"

#include <string>

namespace fa::xr {

std::string deviceIdOfUserPath(const char* userPath) {
    std::string id = userPath[0] == '/' ? userPath + 1 : userPath;
    for (char& c : id)
        if (c == '/') c = '_';
    return id;
}

DeviceSource::DeviceSource(Input& input) : input_(input) {
    for (int s = 0; s < kDeviceSlotCount; ++s) {
        const DeviceKind kind = s == 0 ? DeviceKind::Hmd : s <= 2 ? DeviceKind::Controller : DeviceKind::Tracker;
        devices_.push_back({deviceIdOfUserPath(slotUserPath(static_cast<DeviceSlot>(s))), kind});
    }
}

std::optional<Frame> DeviceSource::frameAt(XrTime time) {
    const auto states = input_.read(time);
    lastRead_ = states;
    Frame frame;
    for (int s = 0; s < kDeviceSlotCount; ++s) {
        if (!states[s].tracked) continue;
        frame.samples.push_back({s, states[s].pose, devices_[s].kind == DeviceKind::Controller && states[s].trigger});
    }
    if (frame.samples.empty()) return std::nullopt;
    if (!firstTime_) firstTime_ = time;
    frame.time = *secondsAt(time);
    return frame;
}

std::optional<double> DeviceSource::secondsAt(XrTime time) const {
    if (!firstTime_) return std::nullopt;
    return static_cast<double>(time - *firstTime_) * 1e-9;
}

}  // namespace fa::xr
