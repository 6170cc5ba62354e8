#pragma once
// The live runtime as a source of calibration's frames: at each predicted display time, the
// six devices' stage-space poses and the triggers as DeviceSample rows (recording.h), with
// device ids a recording can carry. Like a recording or the simulated user, it gives Frames;
// the session decides what to do with them.
#include <openxr/openxr.h>

#include <array>
#include <optional>
#include <vector>

#include "calibration_flow.h"
#include "device_continuity.h"
#include "recording.h"
#include "xr_input.h"

namespace fa::xr {

// "/user/hand/left" -> "user_hand_left": a stable device id without commas or blanks
// (recording-v1.md), the same in every session on every runtime.
std::string deviceIdOfUserPath(const char* userPath);

class DeviceSource {
public:
    // `say` hears when the runtime hands a role to another device (device_continuity.h): the
    // devices keep their ids, so the frames and the recording stay the physical devices'.
    explicit DeviceSource(Input& input, CalibrationLog say = {});

    // The six devices, named after the UserPath each was first seen in; Frame samples index
    // into this.
    const std::vector<RecordedDevice>& devices() const { return devices_; }

    // The devices at `time`. Frame::time is in seconds since the first frame this source
    // gave; devices that are not tracked then have no sample. Nothing when no device is
    // tracked at all (out of focus, or the room is empty), so no empty frame is recorded.
    std::optional<Frame> frameAt(XrTime time);
    // `time` on the clock of Frame::time; nothing before the first frame. For the moments
    // that have no frame (every device lost) but still pass on the session's clock.
    std::optional<double> secondsAt(XrTime time) const;
    // What the last frameAt read of each device, the controllers' aim poses included (the
    // headset panel's pointing rays), in UserPath order; all untracked before the first.
    const std::array<DeviceState, kUserPathCount>& lastRead() const { return lastRead_; }

private:
    Input& input_;
    CalibrationLog say_;
    std::vector<RecordedDevice> devices_;
    DeviceContinuity continuity_;  // after devices_, which it is made from
    std::optional<XrTime> firstTime_;
    std::array<DeviceState, kUserPathCount> lastRead_{};
};

}  // namespace fa::xr
