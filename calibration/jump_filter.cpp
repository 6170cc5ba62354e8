#include "jump_filter.h"

#include <algorithm>

namespace fa {
namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    return glm::distance(p, a + t * ab);
}

}  // namespace

void JumpFilter::accept(const Vec3& position, double time) {
    // Two samples at one time give no velocity: keep the earlier as the base.
    if (last_ && time > last_->time) beforeLast_ = last_;
    last_ = Accepted{position, time};
}

bool JumpFilter::isJump(const Vec3& position, double time) {
    if (!isFinite(position)) return true;
    const double sinceOffered = time - lastOffered_;
    lastOffered_ = time;
    if (!last_ || sinceOffered > params_.longestGap) {
        // Nothing to predict from: a new history. A jump that began before the gap ends here.
        beforeLast_.reset();
        last_.reset();
        inJump_ = false;
        accept(position, time);
        return false;
    }
    const double dt = time - last_->time;
    Vec3 velocity(0.0);  // from the last two accepted samples
    if (beforeLast_) velocity = (last_->position - beforeLast_->position) / (last_->time - beforeLast_->time);
    const Vec3 predicted = last_->position + velocity * dt;
    const double allowed = params_.tolerance + 0.5 * params_.maxAcceleration * dt * dt +
                           (beforeLast_ ? 0.0 : params_.maxSpeed * dt);
    // Measured from the path between where the device was and where its motion leads: a limb
    // end brought to a sudden stop (a foot set down) falls short of the prediction without
    // leaping anywhere.
    const double off = distanceToSegment(position, last_->position, predicted);
    // A jump begins with a leap no body makes in one sample. It ends with a sample back where
    // the motion before it leads, and nearer there than to where the jump itself was going
    // (a glitch's offset rides on the body's motion): the prediction's tolerance widens over
    // the jump, and a jump lasting a few samples must not be taken for the body simply
    // because the tolerance grew to its size.
    const bool back =
        off <= allowed &&
        (!inJump_ || off < glm::distance(position, lastJump_ + velocity * (time - lastJumpTime_)));
    if (back) {
        inJump_ = false;
        accept(position, time);
        return false;
    }
    lastJump_ = position;
    lastJumpTime_ = time;
    if (!inJump_) {
        inJump_ = true;
        jumpStart_ = time;
        ++jumps_;
    } else if (time - jumpStart_ > params_.longestJump) {
        // Away too long to be a glitch: the device is there now. The run stays counted.
        inJump_ = false;
        beforeLast_.reset();
        last_.reset();
        accept(position, time);
        return false;
    }
    largest_ = std::max(largest_, off);
    return true;
}

}  // namespace fa
