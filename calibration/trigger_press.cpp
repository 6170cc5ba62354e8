#include "trigger_press.h"

namespace fa {

bool TriggerPressDetector::pressedAt(const Frame& frame, const std::vector<RecordedDevice>& devices) {
    bool pressed = false;
    std::vector<bool> present(state_.size(), false);
    for (const DeviceSample& s : frame.samples) {
        if (s.device < 0 || s.device >= static_cast<int>(state_.size())) continue;
        if (devices[s.device].kind != DeviceKind::Controller) continue;
        ControllerState& c = state_[s.device];
        if (c.seenLastFrame && !c.trigger && s.trigger) pressed = true;
        c.trigger = s.trigger;
        present[s.device] = true;
    }
    for (size_t i = 0; i < state_.size(); ++i) state_[i].seenLastFrame = present[i];
    return pressed;
}

}  // namespace fa
