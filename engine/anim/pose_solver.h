#pragma once
// The avatar's pose each frame from the six devices (§3.2.2, §3.4): hips from the root tracker
// through its walk-in offset, the spine bent by forward kinematics so the avatar's head centre
// meets the user's (the HMD's head_center), the head turned with the HMD, the arms reaching
// the controllers' wrist points and the legs the ankles under the foot trackers, by two-bone
// IK. The avatar keeps its fitted bone lengths: a target out of reach is approached, not
// stretched to.
//
// Every step turns one joint about its own position, its subtree following. Only the joints on
// the solved chains (root to head, to each hand and to each foot) are carried while solving, as
// stage-space rotation + position in double; every other joint (fingers, toes, eyes, twist
// bones) is rigid to its nearest chain ancestor and is placed once, at the end, from a rest
// transform relative to that ancestor. No allocation per frame.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "cpu_dispatch.h"
#include "profile.h"
#include "skeleton_fit.h"

namespace fa {

class PoseSolver {
public:
    // The fitted avatar, its offsets, and the profile for the head centre and the walk-in
    // moment (which ties the head and hands to their devices). wristOffset: the recording's.
    // The skeleton's joints must be rigid (unit scale, as avatar loading and fitting make them).
    PoseSolver(const FittedSkeleton& avatar, const TrackerOffsets& offsets, const Profile& profile,
               const Vec3& wristOffset);

    // The per-frame path. devices: stage-space poses by body part. out_model: jointCount()
    // entries, each joint's stage-space transform (metres). The solve runs in double; only the
    // output is rounded to float, which keeps positions within about a micrometre of the double
    // result inside a few metres of the stage origin.
    void solve(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out_model) const;
    // The same in double, for tools and tests: out_world resized to jointCount().
    void solve(const PerBodyPart<Pose>& devices, std::vector<glm::dmat4>& out_world) const;

    const Skeleton& skeleton() const { return skeleton_; }
    size_t jointCount() const { return skeleton_.joints.size(); }

private:
    // The constructor's steps, in order.
    struct ChainMap;
    int boneJoint(HumanBone b) const;  // throws naming a missing bone
    ChainMap findChains();
    void findTrunk(const ChainMap& map);
    void findLimbs(const ChainMap& map);
    void placeOffChain(const ChainMap& map);
    void anchorChains(const ChainMap& map);
    void tieToWalkin(const ChainMap& map, const Profile& profile, const TrackerOffsets& offsets);

    // A rigid transform; no initialisers, so the per-frame working arrays cost nothing to make.
    struct Rigid {
        Quat rotation;   // to stage (Work), model space or the anchor's frame (rest tables)
        Vec3 position;   // metres, in the same space
    };
    // Most joints the chains may hold; more is an avatar this solver refuses (constructor).
    static constexpr int kMaxChainJoints = 63;
    // Stage-space transforms of the chain joints, by chain index; the last slot holds `place`
    // (model to stage at the hips).
    using Work = std::array<Rigid, kMaxChainJoints + 1>;

    // The solve, compiled twice (engine/anim/cpu_dispatch.h): solve() calls one of these.
    void solvePortable(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out) const;
    void solvePortable(const PerBodyPart<Pose>& devices, std::span<glm::dmat4> out) const;
#if FA_HAS_X86_64_V3
    FA_TARGET_X86_64_V3 void solveX86_64_v3(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out) const;
    FA_TARGET_X86_64_V3 void solveX86_64_v3(const PerBodyPart<Pose>& devices, std::span<glm::dmat4> out) const;
#endif
    // Their shared body, inlined into each, and its steps in order.
    struct LimbJobs;
    void solveChains(const PerBodyPart<Pose>& devices, Work& w) const;
    void placeAtHips(const PerBodyPart<Pose>& devices, Work& w) const;
    void setUpLegs(const PerBodyPart<Pose>& devices, Work& w, LimbJobs& limbs) const;
    void bendSpine(const PerBodyPart<Pose>& devices, Work& w) const;
    void setUpLimb(const PerBodyPart<Pose>& devices, Work& w, int l, const Vec3& pole, LimbJobs& limbs) const;
    void turnLimbs(const LimbJobs& limbs, Work& w) const;
    Vec3 turned(const Work& w, int c, const Vec3& modelDirection) const;
    void fill(Work& w, const std::vector<int>& chain) const;
    template <typename T>
    void writeModel(const Work& w, std::span<glm::mat<4, 4, T>> out) const;
    template <typename T>
    void solveInto(const PerBodyPart<Pose>& devices, std::span<glm::mat<4, 4, T>> out) const;  // solveChains, writeModel

    Skeleton skeleton_;
    TrackerOffsets offsets_;
    Vec3 wristOffset_;
    Vec3 headCentreInHmd_{0.0};                   // C_head in the HMD's frame (profile), metres
    Vec3 headCentreInHead_{0.0};                  // C_head in the head joint's frame, metres
    Quat headFromHmd_{1, 0, 0, 0};                // head joint rotation relative to the HMD's
    std::array<Quat, 2> handFromController_{};    // hand joint rotation relative to the grip's

    // The chain joints (ancestors of the head, hands and feet, themselves included), parents
    // first; a chain index c names chainJoint_[c] in the skeleton.
    std::vector<int> chainJoint_;
    std::vector<Rigid> chainRestModel_;    // rest pose, model space
    std::vector<int> chainAnchor_;         // index into Work that fill() places the joint from
    std::vector<Rigid> chainFromAnchor_;   // rest pose relative to that anchor (metres)
    int hips_ = -1, head_ = -1, chest_ = -1;  // chain indices: hips, head, upperChest or chest
    std::vector<int> spineTargets_;        // chain indices: spine, chest, upperChest (those present)
    std::vector<int> trunkRest_;           // trunk joints no step turns, parents first
    std::vector<int> trunkBelowSpine_;     // those of them no spine turn moves (root to hips)
    bool legsBeforeSpine_ = false;         // the hips and both legs hang from those only
    std::array<std::vector<int>, 4> limbs_;  // left/right arm, left/right leg: chain indices
                                             // below the trunk down to the end joint
    std::array<std::array<int, 3>, 4> limbBones_{};  // positions in limbs_ of root, middle, end
    std::array<Quat, 2> footRestRotation_{};  // the ankles' rest rotations, model space
    Vec3 headInTop_{0.0};                  // the head joint in the top spine joint's rest frame,
                                           // metres (the joints between never turn)
    Pose hipsInRoot_;                      // offsets.root inverted: the hips in the tracker's frame
    std::array<Pose, 2> ankleInFootTracker_{};  // the foot offsets inverted

    // The joints off the chains: each is rigid to an anchor (a chain index, or kMaxChainJoints
    // for `place` when no chain joint is above it).
    struct OffChain {
        int joint;           // skeleton index
        int anchor;          // index into Work
        glm::dmat4 relative; // rest transform relative to the anchor's
        glm::mat4 relativeF; // the same, float
    };
    std::vector<OffChain> offChain_;
    // The float path's products for the off-chain joints anchored at a chain joint, in the form
    // multiplyAffine() takes: out[offJoint_[i]] = out[offAnchorJoint_[i]] * offRelativeF_[i].
    std::vector<std::uint16_t> offJoint_, offAnchorJoint_;
    std::vector<glm::mat4> offRelativeF_;
    // The rest of them, anchored at `place` (none in a humanoid, whose root is on the chains):
    // listed apart so that the float path does not scan offChain_ for them every frame.
    std::vector<OffChain> offPlace_;
};

}  // namespace fa
