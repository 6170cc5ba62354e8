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

}  // namespace

const char* scalingMethodName(ScalingMethod method) {
    return method == ScalingMethod::Uniform ? "uniform" : "fitted";
}

FittedSkeleton fitSkeleton(const Skeleton& avatar, const Profile& profile, ScalingMethod method) {
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (isRequiredBone(static_cast<HumanBone>(b)) && !avatar.has(static_cast<HumanBone>(b)))
            throw InputError(std::string("avatar has no ") + humanBoneName(static_cast<HumanBone>(b)) + " bone");
    if (!(avatar.eyeHeight > 0.1)) throw InputError("avatar: eye height " + centimetres(avatar.eyeHeight) + " is not plausible");
    const Measurements& m = profile.measurements;
    if (!(m.eyeHeight > 0.3)) throw InputError("profile: eye_height " + centimetres(m.eyeHeight) + " is not plausible");

    FittedSkeleton out;
    out.skeleton = avatar;
    Skeleton& s = out.skeleton;
    const size_t n = s.joints.size();
    out.boneStretch.assign(n, 1.0);
    out.boneAxis.assign(n, Vec3(0, 1, 0));

    // §3.3.1: uniform scale by h(T_HMD) / h(J_eye). Scaling every local translation scales
    // every model-space position by the same factor, about the model origin on the floor.
    out.uniformScale = m.eyeHeight / avatar.eyeHeight;
    for (SkeletonJoint& j : s.joints) j.translation *= out.uniformScale;
    s.eyeHeight = m.eyeHeight;
    if (method == ScalingMethod::Uniform) return out;

    RestPositions p(s);
    const std::vector<Vec3> before = p.all();
    const int hips = s.bone[index(HumanBone::Hips)];

    // Legs. The paper resizes each leg chain (hip joint to ankle) to L_leg, the height of the
    // root tracker above the foot trackers. But the root tracker sits on the lower back, some
    // centimetres above the hip joints, and the foot trackers on the feet, near the ankles:
    // legs fitted to L_leg put the hips (and the knees) that much too high. With step 2c's
    // hip joint centres the chain is fitted so the avatar's hip joints stand at the user's,
    // over the avatar's own ankles; without them, the paper's L_leg.
    const HumanBone legs[2][3] = {{HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot},
                                  {HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot}};
    out.legsFromHipJoints = profile.joints.leftHip && profile.joints.rightHip;
    double legStretch[2], lift = 0;
    for (int side = 0; side < 2; ++side) {
        const auto& [hip, knee, ankle] = legs[side];
        const double length = chainLength(p, hip, knee, ankle);
        const double drop = p.at(hip).y - p.at(ankle).y;  // the chain's height in the T-pose
        if (!(length > 1e-4) || !(drop > 1e-4)) throw InputError("avatar: a leg of zero length");
        double target;
        if (out.legsFromHipJoints) {
            const double userHip = side ? profile.joints.rightHip->y : profile.joints.leftHip->y;
            target = (userHip - p.at(ankle).y) * length / drop;
        } else {
            target = m.legLength;
        }
        if (!(target > 0.05)) throw InputError("profile: leg length " + centimetres(target) + " is not plausible");
        legStretch[side] = target / length;
        lift += 0.5 * (legStretch[side] - 1) * drop;
        out.chains.push_back({side ? "right leg" : "left leg", length, target,
                              out.legsFromHipJoints ? "hip joint height (step 2c)" : "L_leg (paper)"});
    }
    // The whole body rises or sinks with its legs, so the feet stay on the floor.
    p.moveWithSubtree(hips, Vec3(0, lift, 0));
    for (int side = 0; side < 2; ++side) stretchChain(p, legs[side][0], legs[side][1], legs[side][2], legStretch[side]);

    // Shoulder width: along the axis through both shoulder joints, to d.
    {
        const Vec3 l = p.at(HumanBone::LeftUpperArm), r = p.at(HumanBone::RightUpperArm);
        const double width = glm::distance(l, r);
        if (!(width > 1e-4)) throw InputError("avatar: both shoulder joints in one place");
        if (!(m.shoulderWidth > 0.05)) throw InputError("profile: shoulder width " + centimetres(m.shoulderWidth) + " is not plausible");
        const Vec3 axis = (r - l) / width;
        const double half = 0.5 * (m.shoulderWidth - width);
        p.moveTo(HumanBone::LeftUpperArm, l - half * axis);
        p.moveTo(HumanBone::RightUpperArm, r + half * axis);
        // The clavicles, where the avatar has them, stretch to reach the moved shoulders.
        const HumanBone clavicles[2][2] = {{HumanBone::LeftShoulder, HumanBone::LeftUpperArm},
                                           {HumanBone::RightShoulder, HumanBone::RightUpperArm}};
        for (const auto& [clavicle, arm] : clavicles) {
            if (!s.has(clavicle)) continue;
            const int j = s.bone[index(clavicle)];
            const double was = glm::distance(before[s.bone[index(arm)]], before[j]);
            if (was < 1e-4) continue;
            out.boneStretch[j] = glm::distance(p.at(arm), p.at(clavicle)) / was;
            out.boneAxis[j] = glm::normalize(before[s.bone[index(arm)]] - before[j]);
        }
        out.chains.push_back({"shoulder width", width, m.shoulderWidth, "d"});
    }

    // Spine: the chain hips -> spine -> chest (-> upperChest) stretched so the shoulder
    // joints stand at h(C_shoulder). Everything above moves with the top of the chain.
    {
        std::vector<HumanBone> chain = {HumanBone::Hips, HumanBone::Spine, HumanBone::Chest};
        if (s.has(HumanBone::UpperChest)) chain.push_back(HumanBone::UpperChest);
        const double shoulders = 0.5 * (p.at(HumanBone::LeftUpperArm).y + p.at(HumanBone::RightUpperArm).y);
        const double target = 0.5 * (profile.joints.leftShoulder.y + profile.joints.rightShoulder.y);
        const double rise = p.at(chain.back()).y - p.at(HumanBone::Hips).y;
        if (!(rise > 1e-3)) throw InputError("avatar: a spine of zero height");
        const double g = 1 + (target - shoulders) / rise;
        if (!(g > 0.2)) throw InputError("profile: shoulders at " + centimetres(target) + " are below the avatar's fitted hips");
        double length = 0;
        for (size_t k = 1; k < chain.size(); ++k) length += glm::distance(p.at(chain[k]), p.at(chain[k - 1]));
        for (size_t k = 1; k < chain.size(); ++k) {
            const Vec3 bone = before[s.bone[index(chain[k])]] - before[s.bone[index(chain[k - 1])]];
            p.moveTo(chain[k], p.at(chain[k - 1]) + g * bone);
        }
        out.chains.push_back({"spine", length, g * length, "h(C_shoulder)"});
        for (size_t k = 0; k + 1 < chain.size(); ++k) {
            const int j = s.bone[index(chain[k])];
            out.boneStretch[j] = g;
            out.boneAxis[j] = glm::normalize(before[s.bone[index(chain[k + 1])]] - before[j]);
        }
    }

    // Arms, each to its own L_arm: shoulder joint to wrist.
    const HumanBone arms[2][3] = {{HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand},
                                  {HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand}};
    double armStretch[2];
    for (int side = 0; side < 2; ++side) {
        const double length = chainLength(p, arms[side][0], arms[side][1], arms[side][2]);
        const double target = side ? m.armLengthRight : m.armLengthLeft;
        if (!(length > 1e-4)) throw InputError("avatar: an arm of zero length");
        if (!(target > 0.1)) throw InputError("profile: arm length " + centimetres(target) + " is not plausible");
        armStretch[side] = target / length;
        stretchChain(p, arms[side][0], arms[side][1], arms[side][2], armStretch[side]);
        out.chains.push_back({side ? "right arm" : "left arm", length, target, side ? "L_arm right" : "L_arm left"});
    }

    // Neck: the avatar's neck bone has no exact counterpart in the user (§3.3.2); the paper
    // resizes neck and head so the eyes reach the user's eye height. Here only the neck bone
    // changes, so the head keeps its shape and size; the eyes follow the head rigidly.
    {
        const int head = s.bone[index(HumanBone::Head)], neck = s.bone[index(HumanBone::Neck)];
        const double eyes = avatar.eyeHeight * out.uniformScale + (p.at(head).y - before[head].y);
        const Vec3 bone = p.at(head) - p.at(neck);
        if (!(bone.y > 1e-4)) throw InputError("avatar: a neck of zero height");
        double q = 1 + (m.eyeHeight - eyes) / bone.y;
        // An avatar whose head is large for its body (a cartoon, a voxel figure) may need more
        // than its whole neck to bring the eyes down: the neck keeps a quarter of its length
        // and the eyes stay higher, as the chain report says.
        std::string target = "eye height h(T_HMD)";
        if (q < 0.25) {
            q = 0.25;
            const double above = eyes + (q - 1) * bone.y - m.eyeHeight;
            target += ", eyes " + centimetres(above) + " above it: the head is large for the neck";
        }
        p.moveTo(HumanBone::Head, p.at(neck) + q * bone);
        out.chains.push_back({"neck", glm::length(bone), q * glm::length(bone), target});
        out.boneStretch[neck] = q;
        out.boneAxis[neck] = glm::normalize(bone);
    }

    // Each stretched bone scales its own vertices along itself (directions in model space
    // here; turned into the joint's rest frame below).
    auto stretch = [&](HumanBone from, HumanBone to, double f) {
        const int j = s.bone[index(from)];
        out.boneStretch[j] = f;
        out.boneAxis[j] = glm::normalize(before[s.bone[index(to)]] - before[j]);
    };
    for (int side = 0; side < 2; ++side) {
        stretch(legs[side][0], legs[side][1], legStretch[side]);
        stretch(legs[side][1], legs[side][2], legStretch[side]);
        stretch(arms[side][0], arms[side][1], armStretch[side]);
        stretch(arms[side][1], arms[side][2], armStretch[side]);
    }

    writeBack(s, p.all());
    s.eyeHeight = avatar.eyeHeight * out.uniformScale + (p.at(s.bone[index(HumanBone::Head)]).y - before[s.bone[index(HumanBone::Head)]].y);
    const auto model = modelTransforms(s);
    for (size_t j = 0; j < n; ++j) out.boneAxis[j] = glm::normalize(glm::inverse(glm::dmat3(model[j])) * out.boneAxis[j]);
    return out;
}

}  // namespace fa
