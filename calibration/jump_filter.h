#pragma once
// Tracking jumps: a device's reported position leaps by centimetres for a sample or a few and
// comes back (a Lighthouse reflection near a window or a mirror, an occluded LED constellation).
// One such sample in a sphere capture pulls the centre by centimetres, or keeps it moving so
// that the capture never converges; at a trigger press it would put a device where it was not.
//
// A sample is a jump when it is further from where the device's own motion says it should be
// (constant velocity from the last two accepted samples) than a body can move it. Human limb
// ends in the calibration exercises accelerate by some tens of m/s^2: at 72-120 Hz that bends
// the path by millimetres from one sample to the next, far below the smallest jump that
// matters (a few centimetres), so the threshold needs no knowledge of the person or the pace.
#include <optional>

#include "pose.h"

namespace fa {

struct JumpFilterParams {
    // A sample further than this from the predicted position is a jump. Jumps that matter are
    // 5 cm and more; half of that leaves room for the prediction's own error (velocity from
    // two jittered samples) at any tracking rate.
    double tolerance = 0.025;  // metres
    // The prediction's error grows with the time since the last accepted sample as a body's
    // acceleration bends the path: 0.5 a dt^2 with a at most this. Within one sample it adds
    // under a centimetre; over a jump of a few samples it lets the device's return be taken.
    double maxAcceleration = 100.0;  // m/s^2, well above arm circles' and leg swings' 20-40
    // With a single sample in the history there is no velocity to predict with: the device may
    // then have moved this fast. Limb ends in the exercises move at up to 3 or 4 m/s.
    double maxSpeed = 6.0;  // m/s
    // A jump lasts a few samples (reports: 1 to 5 at 90 Hz, under 60 ms). A device that stays
    // away longer than this has really moved (or the runtime re-localised it): its new place
    // is taken, and the history restarts from it.
    double longestJump = 0.15;  // seconds
    // After a gap this long with no sample at all (a dropout) the motion is not predictable
    // and the next sample starts a new history.
    double longestGap = 0.1;  // seconds
};

class JumpFilter {
public:
    explicit JumpFilter(JumpFilterParams params = {}) : params_(params) {}

    // Offers the device's position at `time` (non-decreasing). True when the sample is a
    // jump, to be left out; false when it is taken.
    bool isJump(const Vec3& position, double time);

    // Jumps seen so far: a run of consecutive jump samples counts once.
    int jumps() const { return jumps_; }
    // The largest distance of a jump sample from its prediction, metres.
    double largestJump() const { return largest_; }
    // Whether the latest sample offered was a jump.
    bool inJump() const { return inJump_; }

private:
    struct Accepted {
        Vec3 position;
        double time;
    };
    void accept(const Vec3& position, double time);

    JumpFilterParams params_;
    std::optional<Accepted> last_, beforeLast_;
    bool inJump_ = false;
    double jumpStart_ = 0;
    Vec3 lastJump_{0.0};  // the latest jump sample, and when
    double lastJumpTime_ = 0;
    double lastOffered_ = -1e300;  // the latest sample's time, jump or not
    int jumps_ = 0;
    double largest_ = 0;
};

}  // namespace fa
