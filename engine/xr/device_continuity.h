#pragma once
// Each physical device keeps its id when the runtime moves it to another role (users' complaint
// 1 in PRIOR-ART.md). A live source names its devices after the runtime's roles
// ("user_hand_left", a tracker role), but a runtime may hand a role to another device: SteamVR
// swaps the controllers' hands when one is switched off and on, and gives a tracker that powers
// off's role to another. The samples then jump: the role's pose becomes another device's in one
// frame. Step 1's identities are by geometry and are not asked again, so unfollowed the avatar
// would put the right hand where the left controller is, and a wrong profile would be saved.
//
// The rule: a device is where it was a moment ago. Within each kind (two controllers, three
// trackers), while every role's pose continues its device's last one, the roles keep their
// devices. When a role's pose leaps further than a body moves in the time (or a role comes back
// from a dropout), the roles are given to the devices whose last positions explain the new
// poses best, if that is clearly better than keeping them. A whole-room jump (the reference
// frame moved after a tracking loss) moves every device alike and keeps the roles.
#include <optional>
#include <vector>

#include "calibration_flow.h"
#include "recording.h"

namespace fa {

class DeviceContinuity {
public:
    // `devices` are the roles in the source's order; at first role r is device r.
    explicit DeviceContinuity(std::vector<RecordedDevice> devices);

    // The frame with each sample's `device` read as a role, turned into the device that role
    // now holds. A change of hands is said once through `say`, naming the roles and the time.
    Frame follow(const Frame& byRole, const CalibrationLog& say = {});

    int deviceOfRole(int role) const { return deviceOfRole_[role]; }

private:
    struct Last {
        Vec3 position{0.0};
        double time = 0;
        bool seen = false;
    };
    // roomLeap: how far the headset leapt this frame, taken out of every pose compared.
    void regroup(const Frame& byRole, const std::vector<int>& roles, const Vec3& roomLeap, const CalibrationLog& say);

    std::vector<RecordedDevice> devices_;
    std::vector<int> deviceOfRole_;
    std::vector<Last> last_;  // by device
};

}  // namespace fa
