#include "simulated_user_devices.h"

namespace fa {

SimulatedUserDevices::SimulatedUserDevices(const SimulatedBody& body, std::uint64_t seed,
                                           const SimulationOptions& simulation, const Profile* wornAs)
    : stream_(body, seed, simulation), user_(body, stream_.style(), stream_.placement()), header_(stream_.header()) {
    if (wornAs)
        for (RecordedDevice& d : header_.devices)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (d.id == stream_.ids()[part]) {
                    d.id = wornAs->roles[part];
                    break;
                }
    for (size_t d = 0; d < header_.devices.size(); ++d)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (header_.devices[d].id == (wornAs ? wornAs->roles[part] : stream_.ids()[part])) partOf_.push_back(part);
}

std::optional<double> SimulatedUserDevices::nextMoment() {
    time_ = stream_.nextTime();
    return time_;
}

std::optional<Frame> SimulatedUserDevices::devicesAt(SessionPrompt prompt) {
    if (prompt != told_) {
        told_ = prompt;
        user_.prompt(prompt, time_);
    }
    SimJoints joints;
    Frame frame = stream_.frame(time_, user_.stateAt(time_), joints);
    for (const DeviceSample& s : frame.samples) devicesNow_[partOf_[s.device]] = s.pose;
    return frame;
}

}  // namespace fa
