#include "pose_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "affine_products.h"
#include "error.h"
#include "pose_solver_turns.h"
#include "two_bone_ik_solve.h"

namespace fa {
namespace {


Quat rotationOf(const glm::dmat4& m) { return glm::normalize(glm::quat_cast(glm::dmat3(m))); }
Vec3 positionOf(const glm::dmat4& m) { return Vec3(m[3]); }

}  // namespace

namespace {

const HumanBone kLimbBones[4][3] = {{HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand},
                                    {HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand},
                                    {HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot},
                                    {HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot}};

}  // namespace

// What the constructor's steps share about the skeleton, by skeleton index.
struct PoseSolver::ChainMap {
    std::vector<glm::dmat4> rest;  // each joint's rest transform, model space
    std::vector<int> chainOf;      // its chain index, or -1 off the chains
    std::vector<bool> onChain;     // an ancestor of the head, a hand or a foot (or one of them)
    std::vector<bool> onTrunk;     // an ancestor of the head (or the head)
};

PoseSolver::PoseSolver(const FittedSkeleton& avatar, const TrackerOffsets& offsets, const Profile& profile,
                       const Vec3& wristOffset)
    : skeleton_(avatar.skeleton), offsets_(offsets), wristOffset_(wristOffset) {
    for (const SkeletonJoint& j : skeleton_.joints)
        if (j.scale != Vec3(1.0)) throw InputError("pose solver: joint " + j.name + " has a scale; joints must be rigid");
    const ChainMap map = findChains();
    findTrunk(map);
    findLimbs(map);
    placeOffChain(map);
    anchorChains(map);
    hipsInRoot_ = inverse(offsets.root);
    ankleInFootTracker_ = {inverse(offsets.leftFoot), inverse(offsets.rightFoot)};
    tieToWalkin(map, profile, offsets);
}

int PoseSolver::boneJoint(HumanBone b) const {
    if (!skeleton_.has(b)) throw InputError(std::string("pose solver: the avatar has no ") + humanBoneName(b));
    return skeleton_.bone[index(b)];
}

// The chains: every ancestor of the head, the hands and the feet.
PoseSolver::ChainMap PoseSolver::findChains() {
    const std::vector<SkeletonJoint>& joints = skeleton_.joints;
    const int count = static_cast<int>(joints.size());
    ChainMap map{modelTransforms(skeleton_), std::vector<int>(count, -1), std::vector<bool>(count, false),
                 std::vector<bool>(count, false)};
    for (HumanBone end : {HumanBone::Head, HumanBone::LeftHand, HumanBone::RightHand, HumanBone::LeftFoot,
                          HumanBone::RightFoot})
        for (int j = boneJoint(end); j >= 0; j = joints[j].parent) map.onChain[j] = true;
    for (int j = boneJoint(HumanBone::Head); j >= 0; j = joints[j].parent) map.onTrunk[j] = true;
    for (int j = 0; j < count; ++j) {
        if (!map.onChain[j]) continue;
        map.chainOf[j] = static_cast<int>(chainJoint_.size());
        chainJoint_.push_back(j);
        chainRestModel_.push_back({rotationOf(map.rest[j]), positionOf(map.rest[j])});
    }
    if (count > 65535) throw InputError("pose solver: more than 65535 joints");
    if (chainJoint_.size() > size_t(kMaxChainJoints))
        throw InputError("pose solver: more than " + std::to_string(kMaxChainJoints) +
                         " joints between the root and the head, hands and feet");
    return map;
}

// The hips, head and chest, the spine joints a spine turn moves, and the trunk joints none does.
void PoseSolver::findTrunk(const ChainMap& map) {
    hips_ = map.chainOf[boneJoint(HumanBone::Hips)];
    head_ = map.chainOf[boneJoint(HumanBone::Head)];
    chest_ = map.chainOf[boneJoint(skeleton_.has(HumanBone::UpperChest) ? HumanBone::UpperChest : HumanBone::Chest)];
    for (HumanBone b : {HumanBone::Spine, HumanBone::Chest, HumanBone::UpperChest})
        if (skeleton_.has(b)) {
            if (!map.onTrunk[boneJoint(b)])
                throw InputError(std::string("pose solver: ") + humanBoneName(b) + " is not above the head");
            spineTargets_.push_back(map.chainOf[boneJoint(b)]);
        }
    if (!std::is_sorted(spineTargets_.begin(), spineTargets_.end()))
        throw InputError("pose solver: spine, chest and upperChest are not in that order from the hips");
    if (spineTargets_.empty()) throw InputError("pose solver: the avatar has no spine, chest or upperChest");
    for (int c = 0; c < static_cast<int>(chainJoint_.size()); ++c)
        if (map.onTrunk[chainJoint_[c]] && c != head_ &&
            std::find(spineTargets_.begin(), spineTargets_.end(), c) == spineTargets_.end())
            trunkRest_.push_back(c);
}

void PoseSolver::findLimbs(const ChainMap& map) {
    const std::vector<SkeletonJoint>& joints = skeleton_.joints;
    std::vector<bool> inLimb(joints.size(), false);
    for (int l = 0; l < 4; ++l) {
        // The limb's joints below the trunk, parents first; each must be its own (a joint in two
        // limbs would be turned by both, which the chains below do not model).
        for (int j = boneJoint(kLimbBones[l][2]); j >= 0 && !map.onTrunk[j]; j = joints[j].parent) {
            if (inLimb[j]) throw InputError("pose solver: joint " + joints[j].name + " is on two limbs");
            inLimb[j] = true;
            limbs_[l].push_back(map.chainOf[j]);
        }
        std::reverse(limbs_[l].begin(), limbs_[l].end());
        for (int k = 0; k < 3; ++k) {
            const auto at = std::find(limbs_[l].begin(), limbs_[l].end(), map.chainOf[boneJoint(kLimbBones[l][k])]);
            if (at == limbs_[l].end())
                throw InputError(std::string("pose solver: ") + humanBoneName(kLimbBones[l][k]) + " is above the head");
            limbBones_[l][k] = static_cast<int>(at - limbs_[l].begin());
        }
    }
    footRestRotation_ = {chainRestModel_[map.chainOf[boneJoint(HumanBone::LeftFoot)]].rotation,
                         chainRestModel_[map.chainOf[boneJoint(HumanBone::RightFoot)]].rotation};
}

// Every other joint is rigid to its nearest chain ancestor.
void PoseSolver::placeOffChain(const ChainMap& map) {
    const std::vector<SkeletonJoint>& joints = skeleton_.joints;
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
        if (map.onChain[j]) continue;
        int a = joints[j].parent;
        while (a >= 0 && !map.onChain[a]) a = joints[a].parent;
        const glm::dmat4 relative = a < 0 ? map.rest[j] : glm::inverse(map.rest[a]) * map.rest[j];
        offChain_.push_back({j, a < 0 ? kMaxChainJoints : map.chainOf[a], relative, glm::mat4(relative)});
        if (a < 0) offPlace_.push_back(offChain_.back());
        if (a >= 0) {
            offJoint_.push_back(static_cast<std::uint16_t>(j));
            offAnchorJoint_.push_back(static_cast<std::uint16_t>(a));
            offRelativeF_.push_back(glm::mat4(relative));
        }
    }
}

// Where fill() places each chain joint from: its nearest ancestor that a step turns (a spine
// joint, for the trunk; the trunk joint the limb hangs from, for a limb), or `place`. The
// joints in between keep their rest local transforms, so the rest transform relative to that
// ancestor is constant, and every joint is placed straight from it rather than parent by
// parent (no chain of dependent products).
void PoseSolver::anchorChains(const ChainMap& map) {
    const std::vector<SkeletonJoint>& joints = skeleton_.joints;
    std::vector<bool> isSpineTarget(joints.size(), false);
    for (int c : spineTargets_) isSpineTarget[chainJoint_[c]] = true;
    for (int c = 0; c < static_cast<int>(chainJoint_.size()); ++c) {
        const int j = chainJoint_[c];
        int a = joints[j].parent;
        while (a >= 0 && !(map.onTrunk[j] ? isSpineTarget[a] : map.onTrunk[a])) a = joints[a].parent;
        const Rigid& own = chainRestModel_[c];
        if (a < 0) {
            chainAnchor_.push_back(kMaxChainJoints);
            chainFromAnchor_.push_back(own);
        } else {
            const Rigid& anchor = chainRestModel_[map.chainOf[a]];
            const Quat back = glm::conjugate(anchor.rotation);
            chainAnchor_.push_back(map.chainOf[a]);
            chainFromAnchor_.push_back({glm::normalize(back * own.rotation), back * (own.position - anchor.position)});
        }
    }
    // The trunk joints no spine turn moves (anchored at `place`: the root down to the hips),
    // and whether both legs and the hips hang from them only.
    for (int c : trunkRest_)
        if (chainAnchor_[c] == kMaxChainJoints) trunkBelowSpine_.push_back(c);
    auto belowSpine = [&](int c) {
        return std::find(trunkBelowSpine_.begin(), trunkBelowSpine_.end(), c) != trunkBelowSpine_.end();
    };
    legsBeforeSpine_ = belowSpine(hips_) && belowSpine(chainAnchor_[limbs_[2][0]]) &&
                       belowSpine(chainAnchor_[limbs_[3][0]]);
    const Rigid& topRest = chainRestModel_[spineTargets_.back()];
    headInTop_ = glm::conjugate(topRest.rotation) * (chainRestModel_[head_].position - topRest.position);
}

// At the walk-in press the avatar stood in its T-pose where the offsets put it: the head's
// and hands' rotations relative to their devices are taken then, and the head centre in the
// head's frame.
void PoseSolver::tieToWalkin(const ChainMap& map, const Profile& profile, const TrackerOffsets& offsets) {
    if (!profile.walkin) throw InputError("profile: no walk-in (step 4) to tie the avatar to its devices");
    const Walkin& w = *profile.walkin;
    const Pose hips = compose(w.devices[index(BodyPart::Root)], inverse(offsets.root));
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), hips.position) * glm::mat4_cast(hips.rotation) *
                             glm::inverse(map.rest[boneJoint(HumanBone::Hips)]);
    auto jointAtWalkin = [&](HumanBone b) { return place * map.rest[boneJoint(b)]; };
    const glm::dmat4 head = jointAtWalkin(HumanBone::Head);
    const Pose& hmd = w.devices[index(BodyPart::Head)];
    headCentreInHmd_ = profile.headCenter;
    headCentreInHead_ = Vec3(glm::inverse(head) * glm::dvec4(transformPoint(hmd, profile.headCenter), 1.0));
    headFromHmd_ = glm::normalize(glm::conjugate(hmd.rotation) * rotationOf(head));
    // (The feet need nothing here: the foot offsets already give the ankles' rotations.)
    const BodyPart controllers[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    for (int s = 0; s < 2; ++s)
        handFromController_[s] = glm::normalize(glm::conjugate(w.devices[index(controllers[s])].rotation) *
                                                rotationOf(jointAtWalkin(kLimbBones[s][2])));
}

namespace {

// Turns the joints w[*first] .. w[*(last - 1)] about `pivot` by `rotation`: what a turn of an
// ancestor at `pivot` does to them.
template <typename W>
void turnAbout(W& w, const int* first, const int* last, const Quat& rotation, const Vec3& pivot) {
    for (const int* c = first; c != last; ++c) {
        w[*c].position = pivot + rotation * (w[*c].position - pivot);
        w[*c].rotation = rotation * w[*c].rotation;
    }
}

}  // namespace

// Places the chain joints `chain` rigidly to their anchors, as they stood at rest: no step has
// turned them yet. No renormalisation: a frame multiplies only a handful of unit quaternions.
FA_INLINE void PoseSolver::fill(Work& w, const std::vector<int>& chain) const {
    for (int c : chain) {
        const Rigid& anchor = w[chainAnchor_[c]];
        w[c].position = anchor.position + anchor.rotation * chainFromAnchor_[c].position;
        w[c].rotation = anchor.rotation * chainFromAnchor_[c].rotation;
    }
}

// The four limbs' IK jobs (left/right arm, left/right leg), each with the rotation its end
// joint takes from its device.
struct PoseSolver::LimbJobs {
    std::array<TwoBoneIkJob, 4> jobs;
    std::array<Quat, 4> endRotation;
};

namespace {
const BodyPart kLimbEnds[4] = {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot, BodyPart::RightFoot};
}  // namespace

// Hips from the root tracker (joint = tracker * offset^-1); `place` takes the rest pose
// (model space) there, the body following rigidly.
FA_INLINE void PoseSolver::placeAtHips(const PerBodyPart<Pose>& devices, Work& w) const {
    const Pose hips = compose(devices[index(BodyPart::Root)], hipsInRoot_);
    Rigid& place = w[kMaxChainJoints];
    place.rotation = hips.rotation * glm::conjugate(chainRestModel_[hips_].rotation);
    place.position = hips.position - place.rotation * chainRestModel_[hips_].position;
    for (int c : spineTargets_) {
        w[c].position = place.position + place.rotation * chainRestModel_[c].position;
        w[c].rotation = place.rotation * chainRestModel_[c].rotation;
    }
}

// c's turn from rest, on a model direction: unit to rounding, which is all the poles need
// (no normalisation to wait for before the arms' IK).
FA_INLINE Vec3 PoseSolver::turned(const Work& w, int c, const Vec3& modelDirection) const {
    return w[c].rotation * glm::conjugate(chainRestModel_[c].rotation) * modelDirection;
}

// Limb l's chain placed from its anchor, and its job set up for the device's target and `pole`.
FA_INLINE void PoseSolver::setUpLimb(const PerBodyPart<Pose>& devices, Work& w, int l, const Vec3& pole,
                                     LimbJobs& limbs) const {
    fill(w, limbs_[l]);
    const std::array<int, 3>& bones = limbBones_[l];
    TwoBoneIkJob& job = limbs.jobs[l];
    job.root = w[limbs_[l][bones[0]]].position;
    job.middle = w[limbs_[l][bones[1]]].position;
    job.end = w[limbs_[l][bones[2]]].position;
    job.pole = pole;
    const Pose& device = devices[index(kLimbEnds[l])];
    if (l < 2) {
        job.target = transformPoint(device, wristOffset_);
        limbs.endRotation[l] = glm::normalize(device.rotation * handFromController_[l]);
    } else {
        const Pose ankle = compose(device, ankleInFootTracker_[l - 2]);
        job.target = ankle.position;
        limbs.endRotation[l] = ankle.rotation;
    }
}

FA_INLINE void PoseSolver::setUpLegs(const PerBodyPart<Pose>& devices, Work& w, LimbJobs& limbs) const {
    const Vec3 hipsForward = turned(w, hips_, Vec3(0, 0, -1));
    for (int l = 2; l < 4; ++l) {
        const Quat ankle = glm::normalize(devices[index(kLimbEnds[l])].rotation * ankleInFootTracker_[l - 2].rotation);
        const Vec3 footForward = glm::normalize(ankle * glm::conjugate(footRestRotation_[l - 2]) * Vec3(0, 0, -1));
        setUpLimb(devices, w, l, 0.75 * footForward + 0.25 * hipsForward, limbs);
    }
}

// Spine FK (§3.2.2): the chain turns so the avatar's head centre meets the user's, C_head
// carried by the HMD; each spine joint takes an equal share of what is left, bottom up, so
// a user bending forward or to the side sees the avatar bend, not only tilt its head. Each
// pass first turns the head to the HMD. Only what the next turn needs is carried: the spine
// joints above it and the avatar's head centre (the head is rigid to the top spine joint,
// the joints between keeping their rest local transforms; fill() places those after).
FA_INLINE void PoseSolver::bendSpine(const PerBodyPart<Pose>& devices, Work& w) const {
    const size_t n = spineTargets_.size();
    const Pose& hmd = devices[index(BodyPart::Head)];
    const Vec3 userHeadCentre = transformPoint(hmd, headCentreInHmd_);
    const Quat headRotation = glm::normalize(hmd.rotation * headFromHmd_);
    // Within a pass the head centre is rigid to the top spine joint: it is carried by each turn
    // with the head's offset to it (headOffset, turned as the pass turns), and the next pass
    // starts from it with that offset put back as the HMD has it. Each turn's vectors wait only
    // on the turn's two scalars (engine/anim/pose_solver_turns.h); the joints' rotations, which no
    // later turn reads, follow off that chain.
    const int* spine = spineTargets_.data();
    const Rigid& top = w[spine[n - 1]];
    const Vec3 headOffset = headRotation * headCentreInHead_;
    Vec3 headCentre = top.position + top.rotation * headInTop_ + headOffset;
    for (int pass = 0; pass < 3; ++pass) {
        Vec3 carriedOffset = headOffset;
        for (size_t k = 0; k < n; ++k) {
            const Vec3 pivot = w[spine[k]].position;
            const Vec3 fromPivot = headCentre - pivot;
            const spine::Turn turn = spine::shareOfArc(fromPivot, userHeadCentre - pivot, int(n - k) - 1);
            w[spine[k]].rotation = turn.q * w[spine[k]].rotation;
            for (size_t j = k + 1; j < n; ++j) {
                w[spine[j]].position = pivot + turn.apply(w[spine[j]].position - pivot);
                w[spine[j]].rotation = turn.q * w[spine[j]].rotation;
            }
            headCentre = pivot + turn.apply(fromPivot);
            carriedOffset = turn.apply(carriedOffset);
        }
        headCentre += headOffset - carriedOffset;
    }
    w[head_].position = top.position + top.rotation * headInTop_;
    w[head_].rotation = headRotation;
    fill(w, trunkRest_);
}

// The solved jobs applied to the limbs' chains.
FA_INLINE void PoseSolver::turnLimbs(const LimbJobs& limbs, Work& w) const {
    for (int l = 0; l < 4; ++l) {
        const TwoBoneIkJob& job = limbs.jobs[l];
        const int* limb = limbs_[l].data();
        const std::array<int, 3>& bones = limbBones_[l];
        const int root = limb[bones[0]], middle = limb[bones[1]], end = limb[bones[2]];
        // The root turn carries the joints down to the end, the middle turn those below the
        // middle; the job has already worked out where they put the middle and the end.
        w[root].rotation = job.rootRotation * w[root].rotation;
        turnAbout(w, limb + bones[0] + 1, limb + bones[1], job.rootRotation, job.root);
        w[middle].rotation = job.middleRotation * (job.rootRotation * w[middle].rotation);
        turnAbout(w, limb + bones[1] + 1, limb + bones[2], job.rootRotation, job.root);
        turnAbout(w, limb + bones[1] + 1, limb + bones[2], job.middleRotation, job.solvedMiddle);
        w[middle].position = job.solvedMiddle;
        w[end].position = job.solvedEnd;
        w[end].rotation = limbs.endRotation[l];  // the last joint of the limb: nothing below it to carry
    }
}

FA_INLINE void PoseSolver::solveChains(const PerBodyPart<Pose>& devices, Work& w) const {
    placeAtHips(devices, w);
    // Arms: the wrists to the controllers' wrist points. Elbows bend down and back from the
    // chest, and a little outward, so they never flip across the reach. Legs: the ankles under
    // the foot trackers (joint = tracker * offset^-1), knees forward of the feet and the hips.
    // The four limbs share nothing; each limb's end takes its device's rotation at the end.
    LimbJobs limbs;
    // The legs hang from joints the spine never turns (in every humanoid: the hips), so their
    // chains can be placed before the spine's passes, which are one long chain of dependent
    // square roots and divisions: the processor works on the legs while the spine waits. Their
    // IK runs after, with the arms', the four side by side.
    if (legsBeforeSpine_) {
        fill(w, trunkBelowSpine_);
        setUpLegs(devices, w, limbs);
    }
    bendSpine(devices, w);
    const Vec3 forward = turned(w, chest_, Vec3(0, 0, -1)), down = turned(w, chest_, Vec3(0, -1, 0));
    const Vec3 right = turned(w, chest_, Vec3(1, 0, 0));
    for (int l = 0; l < 2; ++l) setUpLimb(devices, w, l, 0.6 * down - 0.6 * forward + 0.3 * (l ? 1.0 : -1.0) * right, limbs);
    if (!legsBeforeSpine_) setUpLegs(devices, w, limbs);
    runTwoBoneIkJobs(limbs.jobs);  // the four limbs side by side where the processor allows
    turnLimbs(limbs, w);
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
FA_INLINE void PoseSolver::writeModel(const Work& w, std::span<glm::mat<4, 4, T>> out) const {
    for (size_t c = 0; c < chainJoint_.size(); ++c) out[chainJoint_[c]] = matrixOf<T>(w[c].rotation, w[c].position);
    const glm::mat<4, 4, T> place = matrixOf<T>(w[kMaxChainJoints].rotation, w[kMaxChainJoints].position);
    if constexpr (std::is_same_v<T, float>) {
        // Those at `place` here (none in a humanoid), those hanging from a chain joint in one batch.
        for (const OffChain& o : offPlace_) out[o.joint] = affineProduct(place, o.relativeF);
        multiplyAffine(out.data(), offAnchorJoint_.data(), offRelativeF_.data(), out.data(), offJoint_.data(),
                       offJoint_.size());
    } else {
        for (const OffChain& o : offChain_) {
            const glm::dmat4& anchor = o.anchor == kMaxChainJoints ? place : out[chainJoint_[o.anchor]];
            out[o.joint] = affineProduct(anchor, o.relative);
        }
    }
}

template <typename T>
FA_INLINE void PoseSolver::solveInto(const PerBodyPart<Pose>& devices, std::span<glm::mat<4, 4, T>> out) const {
    Work w;
    solveChains(devices, w);
    writeModel<T>(w, out);
}

FA_KERNEL void PoseSolver::solvePortable(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out) const {
    solveInto<float>(devices, out);
}
FA_KERNEL void PoseSolver::solvePortable(const PerBodyPart<Pose>& devices, std::span<glm::dmat4> out) const {
    solveInto<double>(devices, out);
}
#if FA_HAS_X86_64_V3
FA_KERNEL void PoseSolver::solveX86_64_v3(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out) const {
    solveInto<float>(devices, out);
}
FA_KERNEL void PoseSolver::solveX86_64_v3(const PerBodyPart<Pose>& devices, std::span<glm::dmat4> out) const {
    solveInto<double>(devices, out);
}
#endif

void PoseSolver::solve(const PerBodyPart<Pose>& devices, std::span<glm::mat4> out_model) const {
    if (out_model.size() != jointCount()) throw std::logic_error("PoseSolver::solve: out_model is not jointCount() long");
#if FA_HAS_X86_64_V3
    if (cpu::current() != cpu::Path::Portable) return solveX86_64_v3(devices, out_model);
#endif
    solvePortable(devices, out_model);
}

void PoseSolver::solve(const PerBodyPart<Pose>& devices, std::vector<glm::dmat4>& out_world) const {
    out_world.resize(jointCount());
#if FA_HAS_X86_64_V3
    if (cpu::current() != cpu::Path::Portable) return solveX86_64_v3(devices, std::span<glm::dmat4>(out_world));
#endif
    solvePortable(devices, std::span<glm::dmat4>(out_world));
}

}  // namespace fa
