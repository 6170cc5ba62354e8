#include "pose_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "error.h"
#include "two_bone_ik.h"

namespace fa {
namespace {

const Quat kIdentity(1, 0, 0, 0);

Quat rotationOf(const glm::dmat4& m) { return glm::normalize(glm::quat_cast(glm::dmat3(m))); }
Vec3 positionOf(const glm::dmat4& m) { return Vec3(m[3]); }

// q^t for a unit q with w >= 0 (what shortestArc gives): the same axis, t times the angle.
// glm::slerp(identity, q, t) written out, without its acos and three sines: the half share is
// the bisector (exact, no trigonometry), other shares need one atan2 and one sine and cosine.
Quat fractionOf(const Quat& q, double t) {
    if (t == 1.0) return q;
    const Vec3 v(q.x, q.y, q.z);
    const double s = glm::length(v);  // sin(half angle)
    if (!(s > 1e-300)) return kIdentity;
    if (t == 0.5) return glm::normalize(Quat(1.0 + q.w, v.x, v.y, v.z));
    const double half = t * std::atan2(s, q.w);
    const Vec3 axis = v * (std::sin(half) / s);
    return Quat(std::cos(half), axis.x, axis.y, axis.z);
}

}  // namespace

PoseSolver::PoseSolver(const FittedSkeleton& avatar, const TrackerOffsets& offsets, const Profile& profile,
                       const Vec3& wristOffset)
    : skeleton_(avatar.skeleton), offsets_(offsets), wristOffset_(wristOffset) {
    const std::vector<SkeletonJoint>& joints = skeleton_.joints;
    const int count = static_cast<int>(joints.size());
    for (const SkeletonJoint& j : joints)
        if (j.scale != Vec3(1.0)) throw InputError("pose solver: joint " + j.name + " has a scale; joints must be rigid");
    const std::vector<glm::dmat4> rest = modelTransforms(skeleton_);
    auto bone = [&](HumanBone b) {
        if (!skeleton_.has(b)) throw InputError(std::string("pose solver: the avatar has no ") + humanBoneName(b));
        return skeleton_.bone[index(b)];
    };

    // The chains: every ancestor of the head, the hands and the feet.
    std::vector<int> chainOf(count, -1);
    std::vector<bool> onChain(count, false), onTrunk(count, false);
    for (HumanBone end : {HumanBone::Head, HumanBone::LeftHand, HumanBone::RightHand, HumanBone::LeftFoot,
                          HumanBone::RightFoot})
        for (int j = bone(end); j >= 0; j = joints[j].parent) onChain[j] = true;
    for (int j = bone(HumanBone::Head); j >= 0; j = joints[j].parent) onTrunk[j] = true;
    for (int j = 0; j < count; ++j) {
        if (!onChain[j]) continue;
        chainOf[j] = static_cast<int>(chainJoint_.size());
        chainJoint_.push_back(j);
        chainParent_.push_back(joints[j].parent < 0 ? -1 : chainOf[joints[j].parent]);
        chainRestModel_.push_back({rotationOf(rest[j]), positionOf(rest[j])});
        chainRestLocal_.push_back({glm::normalize(joints[j].rotation), joints[j].translation});
    }
    if (chainJoint_.size() > size_t(kMaxChainJoints))
        throw InputError("pose solver: more than " + std::to_string(kMaxChainJoints) +
                         " joints between the root and the head, hands and feet");
    hips_ = chainOf[bone(HumanBone::Hips)];
    head_ = chainOf[bone(HumanBone::Head)];
    chest_ = chainOf[bone(skeleton_.has(HumanBone::UpperChest) ? HumanBone::UpperChest : HumanBone::Chest)];
    for (HumanBone b : {HumanBone::Spine, HumanBone::Chest, HumanBone::UpperChest})
        if (skeleton_.has(b)) {
            if (!onTrunk[bone(b)]) throw InputError(std::string("pose solver: ") + humanBoneName(b) + " is not above the head");
            spineTargets_.push_back(chainOf[bone(b)]);
        }
    if (!std::is_sorted(spineTargets_.begin(), spineTargets_.end()))
        throw InputError("pose solver: spine, chest and upperChest are not in that order from the hips");
    spineTargets_.push_back(head_);
    for (int c = 0; c < static_cast<int>(chainJoint_.size()); ++c)
        if (onTrunk[chainJoint_[c]] && std::find(spineTargets_.begin(), spineTargets_.end(), c) == spineTargets_.end())
            trunkRest_.push_back(c);

    const HumanBone limbBones[4][3] = {{HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand},
                                       {HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand},
                                       {HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot},
                                       {HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot}};
    std::vector<bool> inLimb(count, false);
    for (int l = 0; l < 4; ++l) {
        // The limb's joints below the trunk, parents first; each must be its own (a joint in two
        // limbs would be turned by both, which the chains below do not model).
        for (int j = bone(limbBones[l][2]); j >= 0 && !onTrunk[j]; j = joints[j].parent) {
            if (inLimb[j]) throw InputError("pose solver: joint " + joints[j].name + " is on two limbs");
            inLimb[j] = true;
            limbs_[l].push_back(chainOf[j]);
        }
        std::reverse(limbs_[l].begin(), limbs_[l].end());
        for (int k = 0; k < 3; ++k) {
            const auto at = std::find(limbs_[l].begin(), limbs_[l].end(), chainOf[bone(limbBones[l][k])]);
            if (at == limbs_[l].end())
                throw InputError(std::string("pose solver: ") + humanBoneName(limbBones[l][k]) + " is above the head");
            limbBones_[l][k] = static_cast<int>(at - limbs_[l].begin());
        }
    }
    footRestRotation_ = {chainRestModel_[chainOf[bone(HumanBone::LeftFoot)]].rotation,
                         chainRestModel_[chainOf[bone(HumanBone::RightFoot)]].rotation};

    // Every other joint is rigid to its nearest chain ancestor.
    for (int j = 0; j < count; ++j) {
        if (onChain[j]) continue;
        int a = joints[j].parent;
        while (a >= 0 && !onChain[a]) a = joints[a].parent;
        const glm::dmat4 relative = a < 0 ? rest[j] : glm::inverse(rest[a]) * rest[j];
        offChain_.push_back({j, a < 0 ? kMaxChainJoints : chainOf[a], relative, glm::mat4(relative)});
    }

    if (!profile.walkin) throw InputError("profile: no walk-in (step 4) to tie the avatar to its devices");
    // At the walk-in press the avatar stood in its T-pose where the offsets put it: the head,
    // hands and feet's rotations relative to their devices are taken then, and the head centre
    // in the head's frame.
    const Walkin& w = *profile.walkin;
    const Pose hips = compose(w.devices[index(BodyPart::Root)], inverse(offsets.root));
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), hips.position) * glm::mat4_cast(hips.rotation) *
                             glm::inverse(rest[bone(HumanBone::Hips)]);
    auto jointAtWalkin = [&](HumanBone b) { return place * rest[bone(b)]; };
    const glm::dmat4 head = jointAtWalkin(HumanBone::Head);
    const Pose& hmd = w.devices[index(BodyPart::Head)];
    headCentreInHmd_ = profile.headCenter;
    headCentreInHead_ = Vec3(glm::inverse(head) * glm::dvec4(transformPoint(hmd, profile.headCenter), 1.0));
    headFromHmd_ = glm::normalize(glm::conjugate(hmd.rotation) * rotationOf(head));
    const BodyPart controllers[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    const BodyPart footTrackers[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};
    for (int s = 0; s < 2; ++s) {
        handFromController_[s] = glm::normalize(glm::conjugate(w.devices[index(controllers[s])].rotation) *
                                                rotationOf(jointAtWalkin(limbBones[s][2])));
        footFromTracker_[s] = glm::normalize(glm::conjugate(w.devices[index(footTrackers[s])].rotation) *
                                             rotationOf(jointAtWalkin(limbBones[2 + s][2])));
    }
}

namespace {

// Turns the chain joints chain[from..] (each below the one before) by `rotation` about
// `pivot`, the first joint's position: that joint's subtree turns rigidly with it.
template <typename W>
void turnAbout(W& w, const int* chain, const int* end, const Quat& rotation, const Vec3& pivot) {
    for (const int* c = chain; c != end; ++c) {
        w[*c].position = pivot + rotation * (w[*c].position - pivot);
        w[*c].rotation = rotation * w[*c].rotation;
    }
}

}  // namespace

// Places the chain joints `chain` (parents first) at their rest local transforms below their
// parents: no step has turned them yet. No renormalisation: a frame multiplies only a handful
// of unit quaternions.
void PoseSolver::fill(Work& w, const std::vector<int>& chain) const {
    for (int c : chain) {
        const Rigid& parent = w[chainParent_[c] < 0 ? kMaxChainJoints : chainParent_[c]];
        w[c].position = parent.position + parent.rotation * chainRestLocal_[c].position;
        w[c].rotation = parent.rotation * chainRestLocal_[c].rotation;
    }
}

// Two-bone IK on a limb (limbs_ entry), then the turns applied to the limb below each bone.
void PoseSolver::reach(Work& w, const std::vector<int>& limb, const std::array<int, 3>& bones, const Vec3& target,
                       const Vec3& pole) const {
    TwoBoneIkJob job;
    job.root = w[limb[bones[0]]].position;
    job.middle = w[limb[bones[1]]].position;
    job.end = w[limb[bones[2]]].position;
    job.target = target;
    job.pole = pole;
    if (!job.Run()) return;  // a degenerate frame keeps the chain as it is
    const int* all = limb.data();
    turnAbout(w, all + bones[0], all + limb.size(), job.rootRotation, job.root);
    turnAbout(w, all + bones[1], all + limb.size(), job.middleRotation, w[limb[bones[1]]].position);
}

void PoseSolver::solveChains(const PerBodyPart<Pose>& devices, Work& w) const {
    // Hips from the root tracker (joint = tracker * offset^-1); `place` takes the rest pose
    // (model space) there, the body following rigidly.
    const Pose hips = compose(devices[index(BodyPart::Root)], inverse(offsets_.root));
    Rigid& place = w[kMaxChainJoints];
    place.rotation = hips.rotation * glm::conjugate(chainRestModel_[hips_].rotation);
    place.position = hips.position - place.rotation * chainRestModel_[hips_].position;
    for (int c : spineTargets_) {
        w[c].position = place.position + place.rotation * chainRestModel_[c].position;
        w[c].rotation = place.rotation * chainRestModel_[c].rotation;
    }

    // Spine FK (§3.2.2): the chain turns so the avatar's head centre meets the user's, C_head
    // carried by the HMD; each spine joint takes an equal share of what is left, bottom up, so
    // a user bending forward or to the side sees the avatar bend, not only tilt its head. Only
    // the spine joints and the head are carried here; the joints between them follow in fill().
    const Pose& hmd = devices[index(BodyPart::Head)];
    const Vec3 userHeadCentre = transformPoint(hmd, headCentreInHmd_);
    const Quat headRotation = glm::normalize(hmd.rotation * headFromHmd_);
    const int* targets = spineTargets_.data();
    const size_t spineCount = spineTargets_.size() - 1;
    for (int pass = 0; pass < 3; ++pass) {
        w[head_].rotation = headRotation;
        for (size_t k = 0; k < spineCount; ++k) {
            const Vec3 pivot = w[targets[k]].position;
            const Vec3 avatarHeadCentre = w[head_].position + w[head_].rotation * headCentreInHead_;
            const Quat full = shortestArc(avatarHeadCentre - pivot, userHeadCentre - pivot);
            turnAbout(w, targets + k, targets + spineCount + 1, fractionOf(full, 1.0 / double(spineCount - k)), pivot);
        }
    }
    w[head_].rotation = headRotation;
    fill(w, trunkRest_);

    // A joint's rotation away from its rest rotation, applied to a model-space direction.
    auto turned = [&](int c, const Vec3& modelDirection) {
        return glm::normalize(w[c].rotation * glm::conjugate(chainRestModel_[c].rotation) * modelDirection);
    };

    // Arms: the wrists to the controllers' wrist points. Elbows bend down and back from the
    // chest, and a little outward, so they never flip across the reach.
    const Vec3 forward = turned(chest_, Vec3(0, 0, -1)), down = turned(chest_, Vec3(0, -1, 0));
    const Vec3 right = turned(chest_, Vec3(1, 0, 0));
    const BodyPart controllers[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    for (int s = 0; s < 2; ++s) {
        const Pose& grip = devices[index(controllers[s])];
        const double outward = s ? 1.0 : -1.0;
        fill(w, limbs_[s]);
        reach(w, limbs_[s], limbBones_[s], transformPoint(grip, wristOffset_),
              0.6 * down - 0.6 * forward + 0.3 * outward * right);
        const int hand = limbs_[s][limbBones_[s][2]];
        const Quat turn = glm::normalize(grip.rotation * handFromController_[s]) * glm::conjugate(w[hand].rotation);
        turnAbout(w, limbs_[s].data() + limbBones_[s][2], limbs_[s].data() + limbs_[s].size(), turn, w[hand].position);
    }

    // Legs: the ankles under the foot trackers (joint = tracker * offset^-1), knees forward of
    // the feet and the hips.
    const Vec3 hipsForward = turned(hips_, Vec3(0, 0, -1));
    const BodyPart trackers[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};
    const Pose* footOffsets[2] = {&offsets_.leftFoot, &offsets_.rightFoot};
    for (int s = 0; s < 2; ++s) {
        const std::vector<int>& leg = limbs_[2 + s];
        const Pose ankle = compose(devices[index(trackers[s])], inverse(*footOffsets[s]));
        const Vec3 footForward = glm::normalize(ankle.rotation * glm::conjugate(footRestRotation_[s]) * Vec3(0, 0, -1));
        fill(w, leg);
        reach(w, leg, limbBones_[2 + s], ankle.position, 0.75 * footForward + 0.25 * hipsForward);
        const int foot = leg[limbBones_[2 + s][2]];
        const Quat turn = ankle.rotation * glm::conjugate(w[foot].rotation);
        turnAbout(w, leg.data() + limbBones_[2 + s][2], leg.data() + leg.size(), turn, w[foot].position);
    }
}

namespace {

template <typename T>
glm::mat<4, 4, T> matrixOf(const Quat& q, const Vec3& p) {
    glm::mat<4, 4, T> m(glm::mat<3, 3, T>(glm::mat3_cast(q)));
    m[3] = glm::vec<4, T>(glm::vec<3, T>(p), T(1));
    return m;
}

// a * b for affine a and b (last rows 0 0 0 1): three columns of a combined per column of b.
template <typename T>
glm::mat<4, 4, T> affineProduct(const glm::mat<4, 4, T>& a, const glm::mat<4, 4, T>& b) {
    glm::mat<4, 4, T> r;
    for (int c = 0; c < 3; ++c) r[c] = a[0] * b[c][0] + a[1] * b[c][1] + a[2] * b[c][2];
    r[3] = a[0] * b[3][0] + a[1] * b[3][1] + a[2] * b[3][2] + a[3];
    return r;
}

}  // namespace

template <typename T>
void PoseSolver::writeModel(const Work& w, std::span<glm::mat<4, 4, T>> out) const {
    for (size_t c = 0; c < chainJoint_.size(); ++c) out[chainJoint_[c]] = matrixOf<T>(w[c].rotation, w[c].position);
    const glm::mat<4, 4, T> place = matrixOf<T>(w[kMaxChainJoints].rotation, w[kMaxChainJoints].position);
    for (const OffChain& o : offChain_) {
        const glm::mat<4, 4, T>& anchor = o.anchor == kMaxChainJoints ? place : out[chainJoint_[o.anchor]];
        if constexpr (std::is_same_v<T, float>) out[o.joint] = affineProduct(anchor, o.relativeF);
        else out[o.joint] = affineProduct(anchor, o.relative);
    }
}

void PoseSolver::solve(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out_model) const {
    if (out_model.size() != jointCount()) throw std::logic_error("PoseSolver::solve: out_model is not jointCount() long");
    Work w;
    solveChains(devices, w);
    writeModel<float>(w, out_model);
}

void PoseSolver::solve(const PerBodyPart<Pose>& devices, std::vector<glm::dmat4>& out_world) const {
    out_world.resize(jointCount());
    Work w;
    solveChains(devices, w);
    writeModel<double>(w, std::span<glm::dmat4>(out_world));
}

}  // namespace fa
