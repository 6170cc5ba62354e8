#pragma once
// TEST-ONLY REFERENCE: engine/pose_solver.{h,cpp} as they were at commit 9499473, before the
// solver was rewritten for speed (local transforms, chains only, one local-to-model pass).
// The rewrite must give the same joints (tests/pose_solver_test.cpp, within 0.01 mm) and
// tests/bench/solve_benchmark.cpp times both. Do not change its algorithm: it is the record of
// what the solver did. The original header comment follows.
//
// The avatar's pose each frame from the six devices (§3.2.2, §3.4): hips from the root tracker
// through its walk-in offset, the spine bent by forward kinematics so the avatar's head centre
// meets the user's (the HMD's head_center), the head turned with the HMD, the arms reaching
// the controllers' wrist points and the legs the ankles under the foot trackers, by two-bone
// IK. The avatar keeps its fitted bone lengths: a target out of reach is approached, not
// stretched to.
#include <array>
#include <vector>

#include "pose.h"
#include "profile.h"
#include "skeleton_fit.h"

namespace fa::reference {

class ReferencePoseSolver {
public:
    // The fitted avatar, its offsets, and the profile for the head centre and the walk-in
    // moment (which ties the head and hands to their devices). wristOffset: the recording's.
    ReferencePoseSolver(const FittedSkeleton& avatar, const TrackerOffsets& offsets, const Profile& profile,
               const Vec3& wristOffset);

    // devices: stage-space poses by body part. out_world: every joint's stage-space transform.
    void solve(const PerBodyPart<Pose>& devices, std::vector<glm::dmat4>& out_world) const;

    const Skeleton& skeleton() const { return skeleton_; }

private:
    void rotateSubtree(std::vector<glm::dmat4>& world, int joint, const Quat& rotation, const Vec3& pivot) const;
    void reach(std::vector<glm::dmat4>& world, HumanBone root, HumanBone middle, HumanBone end, const Vec3& target,
               const Vec3& pole) const;
    void orient(std::vector<glm::dmat4>& world, HumanBone joint, const Quat& rotation) const;

    Skeleton skeleton_;
    std::vector<glm::dmat4> rest_;                // fitted rest pose, model space
    std::vector<std::vector<int>> children_;
    TrackerOffsets offsets_;
    Vec3 wristOffset_;
    Vec3 headCentreInHmd_{0.0};                   // C_head in the HMD's frame (profile)
    Vec3 headCentreInHead_{0.0};                  // C_head in the head joint's frame
    std::vector<int> spine_;                      // spine, chest, upperChest: the bent chain
    Quat headFromHmd_{1, 0, 0, 0};                // head joint rotation relative to the HMD's
    std::array<Quat, 2> handFromController_{};    // hand joint rotation relative to the grip's
    std::array<Quat, 2> footFromTracker_{};       // ankle rotation relative to the foot tracker's
};

}  // namespace fa::reference
