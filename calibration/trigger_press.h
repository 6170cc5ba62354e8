#pragma once
// session-flow.md: a trigger press is a row at which a controller's trigger is 1 while that
// controller's previous row had 0. A controller's first row, and its first row after it lost
// tracking (a sample time at which it had no row), are never presses. Presses of both
// controllers at one sample are one press.
#include <vector>

#include "recording.h"

namespace fa {

class TriggerPressDetector {
public:
    explicit TriggerPressDetector(int deviceCount) : state_(deviceCount) {}

    // Feed every frame in order; true when the frame holds a press.
    bool pressedAt(const Frame& frame, const std::vector<RecordedDevice>& devices);

private:
    struct ControllerState {
        bool seenLastFrame = false;
        bool trigger = false;
    };
    std::vector<ControllerState> state_;
};

}  // namespace fa
