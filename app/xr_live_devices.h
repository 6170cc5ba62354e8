#pragma once
// OpenXR input as a live session's device source (live_calibration.h): the devices the
// runtime reports (xr::DeviceSource) at each frame's predicted display time.
#include <optional>
#include <vector>

#include "live_calibration.h"
#include "xr_device_source.h"

namespace fa {

class XrLiveDevices final : public LiveDeviceSource {
public:
    explicit XrLiveDevices(xr::DeviceSource& source) : source_(source) {}

    // The frame about to be shown: the next moment is its predicted display time.
    void showing(XrTime displayTime) { displayTime_ = displayTime; }
    const std::vector<RecordedDevice>& devices() const override { return source_.devices(); }
    // Reads the devices at the display time, then says its time: the clock starts with the
    // first frame in which a device was tracked. Once a frame: a second core stepped in the
    // same frame (the calibration ending, then the exercises beginning) gets the same moment.
    std::optional<double> nextMoment() override {
        if (!readAt_ || *readAt_ != displayTime_) {
            frame_ = source_.frameAt(displayTime_);
            readAt_ = displayTime_;
        }
        return source_.secondsAt(displayTime_);
    }
    // A person reads the prompt on the panel: the devices are what they are.
    std::optional<Frame> devicesAt(SessionPrompt) override { return frame_; }
    // The frame nextMoment() read, for what the surface does with it besides calibrating.
    const std::optional<Frame>& frame() const { return frame_; }

private:
    xr::DeviceSource& source_;
    XrTime displayTime_ = 0;
    std::optional<XrTime> readAt_;  // the display time frame_ was read at
    std::optional<Frame> frame_;
};

}  // namespace fa
