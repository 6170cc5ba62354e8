#include "spring_bone_animator.h"

#include <cmath>
#include <stdexcept>

namespace fa {

SpringBoneAnimator::SpringBoneAnimator(const SpringBones& springs, const FittedSkeleton& fitted, bool enabled)
    : rig_(springs, fitted), enabled_(enabled) {
    state_.reset(rig_);
    floatPose_.resize(rig_.jointCount());
}

void SpringBoneAnimator::animate(double time, std::span<glm::mat4> model) {
    if (!active()) return;
    SpringBoneJob job;
    job.rig = &rig_;
    job.model = model;
    job.state = &state_;
    if (!job.Validate()) throw std::invalid_argument("SpringBoneAnimator: the pose has a different joint count than the rig");
    if (!std::isfinite(time)) throw std::invalid_argument("SpringBoneAnimator: the frame's time is not finite");
    if (!state_.started || time < start_ + double(steps_) / kStepHz) {
        // The first frame, or time went back (another recording, a reset clock): at rest.
        state_.started = false;
        start_ = time;
        steps_ = 0;
        job.Run();
        return;
    }
    // Steps are counted from start_, not summed, so that the same times give the same steps.
    const long long due = static_cast<long long>(std::floor((time - start_) * kStepHz + 1e-9));
    const long long most = static_cast<long long>(kMostCatchUpSeconds * kStepHz);
    if (due - steps_ > most) steps_ = due - most;
    if (steps_ == due) {
        // Between steps (frames faster than 90 Hz): this frame's pose, the joints turned
        // toward the tails of the last step.
        job.deltaTime = 0.0f;
        job.Run();
        return;
    }
    job.deltaTime = static_cast<float>(1.0 / kStepHz);
    for (; steps_ < due; ++steps_) job.Run();
}

void SpringBoneAnimator::animate(double time, std::vector<glm::dmat4>& model) {
    if (!active()) return;
    if (model.size() != floatPose_.size())
        throw std::invalid_argument("SpringBoneAnimator: the pose has a different joint count than the rig");
    for (size_t j = 0; j < model.size(); ++j) floatPose_[j] = glm::mat4(model[j]);
    animate(time, std::span<glm::mat4>(floatPose_));
    for (int j : rig_.movedJoints()) model[j] = glm::dmat4(floatPose_[j]);
}

}  // namespace fa
