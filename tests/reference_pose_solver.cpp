// TEST-ONLY REFERENCE: the pose solver as it was at commit 9499473 (see the header).
#include "reference_pose_solver.h"

#include "error.h"
#include "two_bone_ik.h"

namespace fa::reference {
namespace {

Quat rotationOf(const glm::dmat4& m) { return glm::normalize(glm::quat_cast(glm::dmat3(m))); }
Vec3 positionOf(const glm::dmat4& m) { return Vec3(m[3]); }
glm::dmat4 matrixOf(const Pose& p) { return glm::translate(glm::dmat4(1.0), p.position) * glm::mat4_cast(p.rotation); }

}  // namespace

ReferencePoseSolver::ReferencePoseSolver(const FittedSkeleton& avatar, const TrackerOffsets& offsets, const Profile& profile,
                       const Vec3& wristOffset)
    : skeleton_(avatar.skeleton), rest_(modelTransforms(avatar.skeleton)), children_(skeleton_.joints.size()),
      offsets_(offsets), wristOffset_(wristOffset) {
    for (size_t j = 0; j < skeleton_.joints.size(); ++j)
        if (skeleton_.joints[j].parent >= 0) children_[skeleton_.joints[j].parent].push_back(static_cast<int>(j));
    for (HumanBone b : {HumanBone::Spine, HumanBone::Chest, HumanBone::UpperChest})
        if (skeleton_.has(b)) spine_.push_back(skeleton_.bone[index(b)]);

    if (!profile.walkin) throw InputError("profile: no walk-in (step 4) to tie the avatar to its devices");
    // At the walk-in press the avatar stood in its T-pose where the offsets put it: the head,
    // hands and feet's rotations relative to their devices are taken then, and the head centre
    // in the head's frame.
    const Walkin& w = *profile.walkin;
    const Pose rootTracker = w.devices[index(BodyPart::Root)];
    const Pose hips = compose(rootTracker, inverse(offsets.root));
    const glm::dmat4 place = matrixOf(hips) * glm::inverse(rest_[skeleton_.bone[index(HumanBone::Hips)]]);
    auto jointAtWalkin = [&](HumanBone b) { return place * rest_[skeleton_.bone[index(b)]]; };
    const glm::dmat4 head = jointAtWalkin(HumanBone::Head);
    const Pose& hmd = w.devices[index(BodyPart::Head)];
    headCentreInHmd_ = profile.headCenter;
    headCentreInHead_ = Vec3(glm::inverse(head) * glm::dvec4(transformPoint(hmd, profile.headCenter), 1.0));
    headFromHmd_ = glm::normalize(glm::conjugate(hmd.rotation) * rotationOf(head));
    const HumanBone hands[2] = {HumanBone::LeftHand, HumanBone::RightHand};
    const BodyPart controllers[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    const HumanBone feet[2] = {HumanBone::LeftFoot, HumanBone::RightFoot};
    const BodyPart footTrackers[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};
    for (int s = 0; s < 2; ++s) {
        handFromController_[s] =
            glm::normalize(glm::conjugate(w.devices[index(controllers[s])].rotation) * rotationOf(jointAtWalkin(hands[s])));
        footFromTracker_[s] =
            glm::normalize(glm::conjugate(w.devices[index(footTrackers[s])].rotation) * rotationOf(jointAtWalkin(feet[s])));
    }
}

void ReferencePoseSolver::rotateSubtree(std::vector<glm::dmat4>& world, int joint, const Quat& rotation, const Vec3& pivot) const {
    const glm::dmat4 turn = glm::translate(glm::dmat4(1.0), pivot) * glm::mat4_cast(rotation) *
                            glm::translate(glm::dmat4(1.0), -pivot);
    std::vector<int> stack{joint};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        world[j] = turn * world[j];
        for (int c : children_[j]) stack.push_back(c);
    }
}

// Sets a joint's world rotation, its children following.
void ReferencePoseSolver::orient(std::vector<glm::dmat4>& world, HumanBone bone, const Quat& rotation) const {
    const int j = skeleton_.bone[index(bone)];
    rotateSubtree(world, j, glm::normalize(rotation * glm::conjugate(rotationOf(world[j]))), positionOf(world[j]));
}

void ReferencePoseSolver::reach(std::vector<glm::dmat4>& world, HumanBone root, HumanBone middle, HumanBone end,
                       const Vec3& target, const Vec3& pole) const {
    const int r = skeleton_.bone[index(root)], m = skeleton_.bone[index(middle)], e = skeleton_.bone[index(end)];
    TwoBoneIkJob job;
    job.root = positionOf(world[r]);
    job.middle = positionOf(world[m]);
    job.end = positionOf(world[e]);
    job.target = target;
    job.pole = pole;
    if (!job.Run()) return;  // a degenerate frame keeps the chain as it is
    rotateSubtree(world, r, job.rootRotation, job.root);
    rotateSubtree(world, m, job.middleRotation, positionOf(world[m]));
}

void ReferencePoseSolver::solve(const PerBodyPart<Pose>& devices, std::vector<glm::dmat4>& world) const {
    // Hips from the root tracker (joint = tracker * offset^-1); the body follows rigidly.
    const Pose hips = compose(devices[index(BodyPart::Root)], inverse(offsets_.root));
    const glm::dmat4 place = matrixOf(hips) * glm::inverse(rest_[skeleton_.bone[index(HumanBone::Hips)]]);
    world.resize(rest_.size());
    for (size_t j = 0; j < rest_.size(); ++j) world[j] = place * rest_[j];

    // A joint's rotation away from its rest rotation, applied to a model-space direction.
    auto turned = [&](HumanBone b, const Vec3& modelDirection) {
        const int j = skeleton_.bone[index(b)];
        return glm::normalize(rotationOf(world[j]) * glm::conjugate(rotationOf(rest_[j])) * modelDirection);
    };

    // Spine FK (§3.2.2): the chain turns so the avatar's head centre meets the user's, C_head
    // carried by the HMD; each spine joint takes an equal share of what is left, bottom up, so
    // a user bending forward or to the side sees the avatar bend, not only tilt its head.
    const Pose& hmd = devices[index(BodyPart::Head)];
    const Vec3 userHeadCentre = transformPoint(hmd, headCentreInHmd_);
    const int head = skeleton_.bone[index(HumanBone::Head)];
    const Quat headRotation = glm::normalize(hmd.rotation * headFromHmd_);
    auto avatarHeadCentre = [&] { return Vec3(world[head] * glm::dvec4(headCentreInHead_, 1.0)); };
    for (int pass = 0; pass < 3; ++pass) {
        orient(world, HumanBone::Head, headRotation);
        for (size_t k = 0; k < spine_.size(); ++k) {
            const Vec3 pivot = positionOf(world[spine_[k]]);
            const Quat full = shortestArc(avatarHeadCentre() - pivot, userHeadCentre - pivot);
            const double share = 1.0 / double(spine_.size() - k);
            rotateSubtree(world, spine_[k], glm::slerp(Quat(1, 0, 0, 0), full, share), pivot);
        }
    }
    orient(world, HumanBone::Head, headRotation);

    // Arms: the wrists to the controllers' wrist points. Elbows bend down and back from the
    // chest, and a little outward, so they never flip across the reach.
    const HumanBone chestBone = skeleton_.has(HumanBone::UpperChest) ? HumanBone::UpperChest : HumanBone::Chest;
    const Vec3 forward = turned(chestBone, Vec3(0, 0, -1)), down = turned(chestBone, Vec3(0, -1, 0));
    const Vec3 right = turned(chestBone, Vec3(1, 0, 0));
    const HumanBone arms[2][3] = {{HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand},
                                  {HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand}};
    const BodyPart controllers[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    for (int s = 0; s < 2; ++s) {
        const Pose& grip = devices[index(controllers[s])];
        const double outward = s ? 1.0 : -1.0;
        reach(world, arms[s][0], arms[s][1], arms[s][2], transformPoint(grip, wristOffset_),
              0.6 * down - 0.6 * forward + 0.3 * outward * right);
        orient(world, arms[s][2], glm::normalize(grip.rotation * handFromController_[s]));
    }

    // Legs: the ankles under the foot trackers (joint = tracker * offset^-1), knees forward of
    // the feet and the hips.
    const Vec3 hipsForward = turned(HumanBone::Hips, Vec3(0, 0, -1));
    const HumanBone legs[2][3] = {{HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot},
                                  {HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot}};
    const BodyPart trackers[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};
    const Pose* footOffsets[2] = {&offsets_.leftFoot, &offsets_.rightFoot};
    for (int s = 0; s < 2; ++s) {
        const Pose ankle = compose(devices[index(trackers[s])], inverse(*footOffsets[s]));
        const int foot = skeleton_.bone[index(legs[s][2])];
        const Vec3 footForward = glm::normalize(ankle.rotation * glm::conjugate(rotationOf(rest_[foot])) * Vec3(0, 0, -1));
        reach(world, legs[s][0], legs[s][1], legs[s][2], ankle.position, 0.75 * footForward + 0.25 * hipsForward);
        orient(world, legs[s][2], ankle.rotation);
    }
}

}  // namespace fa::reference
