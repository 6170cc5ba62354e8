#include "skeleton_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "text.h"

namespace fa {
namespace {

// The rest pose as model-space joint positions that the chain operations move; each
// operation moves a joint together with everything it carries.
class RestPositions {
public:
    explicit RestPositions(const Skeleton& s) : skeleton_(s), children_(s.joints.size()) {
        const auto model = modelTransforms(s);
        for (size_t j = 0; j < s.joints.size(); ++j) {
            positions_.push_back(Vec3(model[j][3]));
            if (s.joints[j].parent >= 0) children_[s.joints[j].parent].push_back(static_cast<int>(j));
        }
    }
    Vec3 at(HumanBone b) const { return positions_[skeleton_.bone[index(b)]]; }
    Vec3 at(int joint) const { return positions_[joint]; }
    void moveWithSubtree(int joint, const Vec3& delta) {
        positions_[joint] += delta;
        for (int c : children_[joint]) moveWithSubtree(c, delta);
    }
    void moveTo(HumanBone b, const Vec3& target) {
        const int j = skeleton_.bone[index(b)];
        moveWithSubtree(j, target - positions_[j]);
    }
    const std::vector<Vec3>& all() const { return positions_; }

private:
    const Skeleton& skeleton_;
    std::vector<std::vector<int>> children_;
    std::vector<Vec3> positions_;
};

double chainLength(const RestPositions& p, HumanBone a, HumanBone b, HumanBone c) {
    return glm::distance(p.at(a), p.at(b)) + glm::distance(p.at(b), p.at(c));
}

// Stretches the chain a -> b -> c by f from a, keeping both bones' directions and ratio.
void stretchChain(RestPositions& p, HumanBone a, HumanBone b, HumanBone c, double f) {
    const Vec3 ab = p.at(b) - p.at(a), bc = p.at(c) - p.at(b);
    p.moveTo(b, p.at(a) + f * ab);
    p.moveTo(c, p.at(b) + f * bc);
}

// Local translations from the moved model positions; rotations and scales stay, so a
// parent's frame is its rest frame moved.
void writeBack(Skeleton& s, const std::vector<Vec3>& positions) {
    std::vector<glm::dmat4> model(s.joints.size());
    for (size_t j = 0; j < s.joints.size(); ++j) {
        SkeletonJoint& joint = s.joints[j];
        if (joint.parent >= 0) {
            joint.translation = Vec3(glm::inverse(model[joint.parent]) * glm::dvec4(positions[j], 1.0));
        } else {
            joint.translation = positions[j];
        }
        const glm::dmat4 local = glm::translate(glm::dmat4(1.0), joint.translation) * glm::mat4_cast(joint.rotation) *
                                 glm::scale(glm::dmat4(1.0), joint.scale);
        model[j] = joint.parent >= 0 ? model[joint.parent] * local : local;
    }
}


void checkInputs(const Skeleton& avatar, const Profile& profile) {
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (isRequiredBone(static_cast<HumanBone>(b)) && !avatar.has(static_cast<HumanBone>(b)))
            throw InputError(std::string("avatar has no ") + humanBoneName(static_cast<HumanBone>(b)) + " bone");
    if (!(avatar.eyeHeight > 0.1)) throw InputError("avatar: eye height " + centimetres(avatar.eyeHeight) + " is not plausible");
    const Measurements& m = profile.measurements;
    if (!(m.eyeHeight > 0.3)) throw InputError("profile: eye_height " + centimetres(m.eyeHeight) + " is not plausible");
}

const HumanBone kLegs[2][3] = {{HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot},
                               {HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot}};
const HumanBone kArms[2][3] = {{HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand},
                               {HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand}};

// What the chain steps share: the skeleton being fitted, its moving rest positions, and the
// positions before any chain moved (after the uniform scale), whose bone directions are kept.
struct Chains {
    FittedSkeleton& out;
    RestPositions& p;
    const std::vector<Vec3>& before;
    const Profile& profile;
    int bone(HumanBone b) const { return out.skeleton.bone[index(b)]; }
    // The bone from `from` to `to` stretched by f, along its direction before the chains moved.
    void stretch(HumanBone from, HumanBone to, double f) {
        const int j = bone(from);
        out.boneStretch[j] = f;
        out.boneAxis[j] = glm::normalize(before[bone(to)] - before[j]);
    }
};

// Legs. The paper resizes each leg chain (hip joint to ankle) to L_leg, the height of the root
// tracker above the foot trackers. But the root tracker sits on the lower back, some
// centimetres above the hip joints, and the foot trackers on the feet, near the ankles: legs
// fitted to L_leg put the hips (and the knees) that much too high. With step 2c's hip joint
// centres the hips are raised or lowered to the user's (the mean of the two: the pelvis is
// rigid in the rest pose) and each leg stretched so that its ankle stays where it was, the
// feet on the floor; without them, the paper's L_leg. Either way the result is what the rule
// asks for, so fitting it again changes nothing.
void fitLegs(Chains& c) {
    ChainReport reports[2];
    double targets[2];
    const bool fromHips = c.out.legsFromHipJoints;
    const double hipsTo = fromHips ? 0.5 * (c.profile.joints.leftHip->y + c.profile.joints.rightHip->y) : 0;
    const double hipsAt = 0.5 * (c.p.at(kLegs[0][0]).y + c.p.at(kLegs[1][0]).y);
    for (int side = 0; side < 2; ++side) {
        const auto& [hip, knee, ankle] = kLegs[side];
        const double length = chainLength(c.p, hip, knee, ankle);
        const double drop = c.p.at(hip).y - c.p.at(ankle).y;  // the chain's height in the T-pose
        if (!(length > 1e-4) || !(drop > 1e-4)) throw InputError("avatar: a leg of zero length");
        targets[side] = fromHips ? (drop + hipsTo - hipsAt) * length / drop : c.profile.measurements.legLength;
        if (!(targets[side] > 0.05)) throw InputError("profile: leg length " + centimetres(targets[side]) + " is not plausible");
        reports[side] = {side ? "right leg" : "left leg", length, targets[side], fromHips ? "hip joint height (step 2c)" : "L_leg (paper)"};
    }
    // The whole body rises or sinks with its legs, so the feet stay on the floor.
    double lift = fromHips ? hipsTo - hipsAt : 0;
    if (!fromHips)
        for (int side = 0; side < 2; ++side)
            lift += 0.5 * (targets[side] / reports[side].original - 1) * (c.p.at(kLegs[side][0]).y - c.p.at(kLegs[side][2]).y);
    c.p.moveWithSubtree(c.bone(HumanBone::Hips), Vec3(0, lift, 0));
    for (int side = 0; side < 2; ++side) {
        const double f = targets[side] / reports[side].original;
        stretchChain(c.p, kLegs[side][0], kLegs[side][1], kLegs[side][2], f);
        c.stretch(kLegs[side][0], kLegs[side][1], f);
        c.stretch(kLegs[side][1], kLegs[side][2], f);
        c.out.chains.push_back(reports[side]);
    }
}

// Hip width (beyond the paper, as step 2c is): with the user's hip joint centres, the avatar's
// two hip joints move along the axis through them until they are as far apart as the user's.
// Each knee moves by its share of the leg and the ankle stays (the thigh slopes in or out by a
// degree or less; the legs' stretch after it moves the ankle by a millimetre or two): the hip
// centres are measured, the stance and the knees are not. Chosen on the second family's tuning
// half and the first family: moving each leg whole, as the shoulder width moves the arms, took
// the tuning half's knees from 2.76 to 2.90 cm median and its ankles from 3.83 to 4.27 for the
// same hips (1.12 to 0.83); this, 2.82 and 3.86 (tests/bench/README.md, "The hip width"). The
// pelvis keeps its shape (its bone's stretch is the spine's). Without hip joints the avatar's
// own width stays: L_leg says nothing of it.
void fitHipWidth(Chains& c) {
    if (!c.out.legsFromHipJoints) return;
    const double d = glm::distance(*c.profile.joints.leftHip, *c.profile.joints.rightHip);
    const Vec3 l = c.p.at(HumanBone::LeftUpperLeg), r = c.p.at(HumanBone::RightUpperLeg);
    const double width = glm::distance(l, r);
    if (!(width > 1e-4)) throw InputError("avatar: both hip joints in one place");
    if (!(d > 0.04)) throw InputError("profile: hip joints " + centimetres(d) + " apart is not plausible");
    const Vec3 outward = (r - l) / width;  // to the right: the right hip moves along it
    for (int side = 0; side < 2; ++side) {
        const auto& [hip, knee, ankle] = kLegs[side];
        const Vec3 move = (side ? 0.5 : -0.5) * (d - width) * outward;
        const Vec3 h = c.p.at(hip), k = c.p.at(knee), a = c.p.at(ankle);
        const double share = glm::distance(k, a) / (glm::distance(h, k) + glm::distance(k, a));
        c.p.moveTo(hip, h + move);
        c.p.moveTo(knee, k + share * move);
        c.p.moveTo(ankle, a);
    }
    c.out.chains.push_back({"hip width", width, d, "hip joint centres (step 2c)"});
}

// Shoulder width: along the axis through both shoulder joints, to d. The clavicles, where the
// avatar has them, stretch to reach the moved shoulders.
void fitShoulderWidth(Chains& c) {
    const double d = c.profile.measurements.shoulderWidth;
    const Vec3 l = c.p.at(HumanBone::LeftUpperArm), r = c.p.at(HumanBone::RightUpperArm);
    const double width = glm::distance(l, r);
    if (!(width > 1e-4)) throw InputError("avatar: both shoulder joints in one place");
    if (!(d > 0.05)) throw InputError("profile: shoulder width " + centimetres(d) + " is not plausible");
    const Vec3 axis = (r - l) / width;
    const double half = 0.5 * (d - width);
    c.p.moveTo(HumanBone::LeftUpperArm, l - half * axis);
    c.p.moveTo(HumanBone::RightUpperArm, r + half * axis);
    const HumanBone clavicles[2][2] = {{HumanBone::LeftShoulder, HumanBone::LeftUpperArm},
                                       {HumanBone::RightShoulder, HumanBone::RightUpperArm}};
    for (const auto& [clavicle, arm] : clavicles) {
        if (!c.out.skeleton.has(clavicle)) continue;
        const int j = c.bone(clavicle);
        const double was = glm::distance(c.before[c.bone(arm)], c.before[j]);
        if (was < 1e-4) continue;
        c.stretch(clavicle, arm, glm::distance(c.p.at(arm), c.p.at(clavicle)) / was);
    }
    c.out.chains.push_back({"shoulder width", width, d, "d"});
}

// Spine: the chain hips -> spine -> chest (-> upperChest) stretched so the shoulder joints
// stand at h(C_shoulder). Everything above moves with the top of the chain.
void fitSpine(Chains& c) {
    std::vector<HumanBone> chain = {HumanBone::Hips, HumanBone::Spine, HumanBone::Chest};
    if (c.out.skeleton.has(HumanBone::UpperChest)) chain.push_back(HumanBone::UpperChest);
    const double shoulders = 0.5 * (c.p.at(HumanBone::LeftUpperArm).y + c.p.at(HumanBone::RightUpperArm).y);
    const double target = 0.5 * (c.profile.joints.leftShoulder.y + c.profile.joints.rightShoulder.y);
    const double rise = c.p.at(chain.back()).y - c.p.at(HumanBone::Hips).y;
    if (!(rise > 1e-3)) throw InputError("avatar: a spine of zero height");
    const double g = 1 + (target - shoulders) / rise;
    if (!(g > 0.2)) throw InputError("profile: shoulders at " + centimetres(target) + " are below the avatar's fitted hips");
    double length = 0;
    for (size_t k = 1; k < chain.size(); ++k) length += glm::distance(c.p.at(chain[k]), c.p.at(chain[k - 1]));
    for (size_t k = 1; k < chain.size(); ++k) {
        const Vec3 bone = c.before[c.bone(chain[k])] - c.before[c.bone(chain[k - 1])];
        c.p.moveTo(chain[k], c.p.at(chain[k - 1]) + g * bone);
    }
    c.out.chains.push_back({"spine", length, g * length, "h(C_shoulder)"});
    for (size_t k = 0; k + 1 < chain.size(); ++k) c.stretch(chain[k], chain[k + 1], g);
}

// Arms, each to its own L_arm: shoulder joint to wrist.
void fitArms(Chains& c) {
    for (int side = 0; side < 2; ++side) {
        const auto& [shoulder, elbow, wrist] = kArms[side];
        const double length = chainLength(c.p, shoulder, elbow, wrist);
        const double target = side ? c.profile.measurements.armLengthRight : c.profile.measurements.armLengthLeft;
        if (!(length > 1e-4)) throw InputError("avatar: an arm of zero length");
        if (!(target > 0.1)) throw InputError("profile: arm length " + centimetres(target) + " is not plausible");
        const double f = target / length;
        stretchChain(c.p, shoulder, elbow, wrist, f);
        c.stretch(shoulder, elbow, f);
        c.stretch(elbow, wrist, f);
        c.out.chains.push_back({side ? "right arm" : "left arm", length, target, side ? "L_arm right" : "L_arm left"});
    }
}

// Neck: the avatar's neck bone has no exact counterpart in the user (§3.3.2); the paper resizes
// neck and head so the eyes reach the user's eye height. Here only the neck bone changes, so
// the head keeps its shape and size; the eyes follow the head rigidly. The neck keeps at least
// a quarter of its length. Returns how far above the eyes would stand with that quarter
// (negative where the neck reaches).
double fitNeck(Chains& c, double eyesBefore) {
    const Measurements& m = c.profile.measurements;
    const int head = c.bone(HumanBone::Head), neck = c.bone(HumanBone::Neck);
    const double eyes = eyesBefore + (c.p.at(head).y - c.before[head].y);
    const Vec3 bone = c.p.at(head) - c.p.at(neck);
    if (!(bone.y > 1e-4)) throw InputError("avatar: a neck of zero height");
    constexpr double kShortest = 0.25;
    const double aboveWithShortest = eyes + (kShortest - 1) * bone.y - m.eyeHeight;
    double q = 1 + (m.eyeHeight - eyes) / bone.y;
    std::string target = "eye height h(T_HMD)";
    if (q < kShortest) {
        q = kShortest;
        target += ", eyes " + centimetres(aboveWithShortest) + " above it: the head is large for the neck";
    }
    c.p.moveTo(HumanBone::Head, c.p.at(neck) + q * bone);
    c.out.chains.push_back({"neck", glm::length(bone), q * glm::length(bone), target});
    c.out.boneStretch[neck] = q;
    c.out.boneAxis[neck] = glm::normalize(bone);
    return aboveWithShortest;
}

struct ChainFit {
    FittedSkeleton out;
    double eyesAboveWithShortestNeck = 0;  // > 0: the neck could not bring the eyes down
};

// §3.3.1's uniform scale by `scale`, then (fitted) §3.3.2's chains.
ChainFit fitChains(const Skeleton& avatar, const Profile& profile, ScalingMethod method, double scale) {
    ChainFit fit;
    FittedSkeleton& out = fit.out;
    out.skeleton = avatar;
    Skeleton& s = out.skeleton;
    out.boneStretch.assign(s.joints.size(), 1.0);
    out.boneAxis.assign(s.joints.size(), Vec3(0, 1, 0));
    // Scaling every local translation scales every model-space position by the same factor,
    // about the model origin on the floor.
    out.uniformScale = scale;
    for (SkeletonJoint& j : s.joints) j.translation *= scale;
    s.eyeHeight = avatar.eyeHeight * scale;
    if (method == ScalingMethod::Uniform) return fit;

    RestPositions p(s);
    const std::vector<Vec3> before = p.all();
    out.legsFromHipJoints = profile.joints.leftHip && profile.joints.rightHip;
    Chains chains{out, p, before, profile};
    // The hip width first, so that the legs' stretch is along the legs as they end up: fitting
    // the result again then changes nothing.
    fitHipWidth(chains);
    fitLegs(chains);
    // The reports keep the paper's order after the hip width: legs, shoulder width, spine,
    // arms, neck.
    fitShoulderWidth(chains);
    fitSpine(chains);
    fitArms(chains);
    fit.eyesAboveWithShortestNeck = fitNeck(chains, s.eyeHeight);

    writeBack(s, p.all());
    const int head = chains.bone(HumanBone::Head);
    s.eyeHeight = avatar.eyeHeight * scale + (p.at(head).y - before[head].y);
    // Each stretched bone scales its own vertices along itself: directions into the joint's
    // rest frame.
    const auto model = modelTransforms(s);
    for (size_t j = 0; j < s.joints.size(); ++j) out.boneAxis[j] = glm::normalize(glm::inverse(glm::dmat3(model[j])) * out.boneAxis[j]);
    return fit;
}

}  // namespace

const char* scalingMethodName(ScalingMethod method) {
    return method == ScalingMethod::Uniform ? "uniform" : "fitted";
}

FittedSkeleton fitSkeleton(const Skeleton& avatar, const Profile& profile, ScalingMethod method) {
    checkInputs(avatar, profile);
    const double paperScale = profile.measurements.eyeHeight / avatar.eyeHeight;
    ChainFit fit = fitChains(avatar, profile, method, paperScale);
    if (method == ScalingMethod::Uniform || fit.eyesAboveWithShortestNeck <= 0) return std::move(fit.out);
    // A head large for its body (a cartoon, a voxel figure): even a quarter of the neck leaves
    // the eyes above the headset. Every chain is fitted to a length of its own, so the uniform
    // scale sizes only the head, hands and feet and the bones' offsets from the chains; the
    // eyes' height is linear in it, and one secant step finds the scale that brings them down
    // to h(T_HMD). The result then satisfies step 3 exactly, so step 3 run again on it (an
    // exported avatar) changes nothing.
    const double trial = 0.9 * paperScale;
    const ChainFit smaller = fitChains(avatar, profile, method, trial);
    const double slope = (fit.eyesAboveWithShortestNeck - smaller.eyesAboveWithShortestNeck) / (paperScale - trial);
    const double scale = paperScale - fit.eyesAboveWithShortestNeck / slope;
    if (!(slope > 0) || !(scale > 0.5 * paperScale)) {
        fit.out.chains.back().target += "; the head is too large for the avatar to be scaled down to the eyes";
        return std::move(fit.out);
    }
    ChainFit scaled = fitChains(avatar, profile, method, scale);
    char why[160];
    std::snprintf(why, sizeof why, "; the head is large for the body: the whole avatar scaled %.3f, not %.3f, for the eyes to reach it",
                  scale, paperScale);
    scaled.out.chains.back().target = "eye height h(T_HMD), a quarter of the neck" + std::string(why);
    return std::move(scaled.out);
}

}  // namespace fa
