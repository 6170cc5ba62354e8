#pragma once
// An avatar's spring bones stepped at a fixed rate on a moving pose: what every path that
// draws a posed avatar frame after frame (the window's and headset's sessions, `render`'s walk
// up to its moment) calls once, after the pose solve and before the skinning palette.
//
// The step (spring_bone_job.h) runs at kStepHz whatever the frame rate, so hair swings the same
// at 60, 90 or 144 frames a second and `render` gives the same picture as the session did; a
// frame between steps turns the joints toward the tails of the last step on the frame's own
// pose. Off (the `--spring-bones off` switch), or for an avatar without spring bones, animate()
// leaves the pose exactly as the solver made it.
#include <span>
#include <vector>

#include "spring_bone_job.h"

namespace fa {

class SpringBoneAnimator {
public:
    static constexpr double kStepHz = 90;  // the headsets' common frame rate
    // A longer gap between frames (a pause, a hitch, a debugger) is not replayed step by step:
    // the springs go on from the last quarter second of it.
    static constexpr double kMostCatchUpSeconds = 0.25;

    SpringBoneAnimator() = default;
    SpringBoneAnimator(const SpringBones& springs, const FittedSkeleton& fitted, bool enabled);

    // `time`: seconds of the pose (any origin, non-decreasing; a step back starts again at
    // rest). `model`: every joint's transform as PoseSolver::solve wrote it (stage space); the
    // spring joints and those below them are rewritten. The first call puts the tails at rest.
    // Allocates nothing.
    void animate(double time, std::span<glm::mat4> model);
    // The same for the double-precision pose (tools, the desktop exercises): only the joints
    // the springs move are rewritten, each rounded through float.
    void animate(double time, std::vector<glm::dmat4>& model);

    bool active() const { return enabled_ && !rig_.empty(); }
    // Starts again at rest with the next animate().
    void reset() { state_.reset(rig_); }
    const SpringBoneState& state() const { return state_; }

private:
    SpringBoneRig rig_;
    SpringBoneState state_;
    bool enabled_ = false;
    double start_ = 0;        // the time of the first animate() since reset
    long long steps_ = 0;     // steps run since start_
    std::vector<glm::mat4> floatPose_;  // the double path's working copy
};

}  // namespace fa
