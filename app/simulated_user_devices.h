#pragma once
// The simulated user as a live session's device source (live_calibration.h): the devices of
// SimulatedDeviceStream, worn by a PromptedSimUser who does what the session's prompt asks, a
// moment after it appears.
#include <cstdint>
#include <optional>
#include <vector>

#include "live_calibration.h"
#include "simulation.h"
#include "simulation_prompted.h"

namespace fa {

class SimulatedUserDevices final : public LiveDeviceSource {
public:
    // wornAs: redoing a step of that profile, the user wears the devices it names (the same
    // hardware), so the header's device ids are the profile's roles. Null: the stream's own.
    SimulatedUserDevices(const SimulatedBody& body, std::uint64_t seed, const SimulationOptions& simulation,
                         const Profile* wornAs);

    // The recording's metadata, wrist offset, walk-in spot and devices (ids as worn).
    const Recording& header() const { return header_; }
    const std::vector<RecordedDevice>& devices() const override { return header_.devices; }
    std::optional<double> nextMoment() override;
    std::optional<Frame> devicesAt(SessionPrompt prompt) override;

    // Every device's latest pose by the body part the user wears it on (for the display: the
    // simulator knows, the calibration does not until step 1).
    const PerBodyPart<Pose>& devicesNow() const { return devicesNow_; }
    const std::optional<CalibrationTruth>& truth() const { return stream_.calibrationTruth(); }
    const std::vector<SimActivitySpan>& activities() const { return user_.activities(); }

private:
    SimulatedDeviceStream stream_;
    PromptedSimUser user_;
    Recording header_;
    std::vector<int> partOf_;  // body part by device index
    PerBodyPart<Pose> devicesNow_{};
    SessionPrompt told_ = SessionPrompt::None;
    double time_ = 0;
};

}  // namespace fa
