#include "walkin_offsets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "error.h"
#include "linear_algebra.h"

namespace fa {
namespace {

Pose jointPose(const std::vector<glm::dmat4>& model, int joint) {
    return {Vec3(model[joint][3]), glm::normalize(glm::quat_cast(glm::dmat3(model[joint])))};
}

// The yaw and floor translation that best lay the avatar's joints onto the user's
// (two-dimensional Procrustes on the floor plane; heights are step 3's business).
Pose fitPlacement(const std::vector<Vec3>& avatar, const std::vector<Vec3>& user) {
    glm::dvec2 ca(0.0), cu(0.0);
    for (size_t i = 0; i < avatar.size(); ++i) {
        ca += glm::dvec2(avatar[i].x, avatar[i].z);
        cu += glm::dvec2(user[i].x, user[i].z);
    }
    ca /= double(avatar.size());
    cu /= double(user.size());
    double sinSum = 0, cosSum = 0;
    for (size_t i = 0; i < avatar.size(); ++i) {
        const glm::dvec2 a = glm::dvec2(avatar[i].x, avatar[i].z) - ca, u = glm::dvec2(user[i].x, user[i].z) - cu;
        // A rotation about +Y by yaw takes (x, z) to (x cos + z sin, -x sin + z cos).
        cosSum += a.x * u.x + a.y * u.y;
        sinSum += a.y * u.x - a.x * u.y;
    }
    const double yaw = std::atan2(sinSum, cosSum);
    const Quat r = glm::angleAxis(yaw, Vec3(0, 1, 0));
    const Vec3 rotatedCentre = r * Vec3(ca.x, 0, ca.y);
    return {Vec3(cu.x - rotatedCentre.x, 0, cu.y - rotatedCentre.z), r};
}

// The angle (radians, about stage up) by which the left foot tracker is turned from the right
// one at the press. Two trackers strapped to the feet the same way (the same physical device on
// each instep) differ by exactly the turn between the feet, whatever way the strap holds them:
// tracker = foot * M with one M for both, so left * right^-1 = footLeft * footRight^-1. With
// both feet flat on the floor that turn is a yaw: the user's toe-out, both feet together.
double footSplay(const Pose& leftTracker, const Pose& rightTracker) {
    const Quat relative = leftTracker.rotation * glm::conjugate(rightTracker.rotation);
    // The twist about +Y of the swing-twist split.
    return 2.0 * std::atan2(relative.y, relative.w);
}

// A turn by `angle` about `axis` through `pivot`, as a model-space transform.
glm::dmat4 turnAbout(const Vec3& pivot, double angle, const Vec3& axis) {
    return glm::translate(glm::dmat4(1.0), pivot) * glm::mat4_cast(glm::angleAxis(angle, axis)) *
           glm::translate(glm::dmat4(1.0), -pivot);
}

bool descendsFrom(const Skeleton& s, int joint, int ancestor) {
    for (int j = joint; j >= 0; j = s.joints[j].parent)
        if (j == ancestor) return true;
    return false;
}

// People stand with their feet wider than their hips, the legs a few degrees out; an avatar's
// rest pose has them straight down. A foot tracker sits on the instep, over the foot's middle
// line, ahead of the ankle: the ankle is on the line back from the tracker along the foot,
// turned out by toeOut (outward: +1 for the right foot, at +X, -1 for the left). Where that
// line passes the avatar's ankle from front to back is how far out the user's ankle is, and
// the leg is turned out about the hip, in the avatar's frontal plane, until its ankle is
// there. The foot keeps its rest orientation (flat), only moving with the ankle. Returns the
// angle, radians, positive out.
double turnLegToStance(const Skeleton& s, HumanBone upperLeg, HumanBone foot, const Vec3& trackerInModel,
                       double toeOut, double outward, std::vector<glm::dmat4>& model) {
    const int hipJoint = s.bone[index(upperLeg)], footJoint = s.bone[index(foot)];
    const int middleJoint = s.bone[index(HumanBone::Hips)];
    if (hipJoint < 0 || footJoint < 0 || middleJoint < 0 || !descendsFrom(s, footJoint, hipJoint)) return 0.0;
    const Vec3 hip(model[hipJoint][3]), ankle(model[footJoint][3]);
    const Vec3 v = ankle - hip;
    const double reach = std::hypot(v.x, v.y);
    if (!(reach > 1e-6) || !isFinite(trackerInModel)) return 0.0;
    const Vec3 along(outward * std::sin(toeOut), 0.0, -std::cos(toeOut));  // the foot, heel to toes
    const double back = (trackerInModel.z - ankle.z) / along.z;             // tracker to ankle, metres
    const double ankleOut = trackerInModel.x - back * along.x;
    // About +Z (the avatar faces -Z) a positive angle takes a leg hanging down toward +X.
    const double now = std::atan2(v.x, -v.y);
    const double wanted = std::asin(std::clamp((ankleOut - hip.x) / reach, -1.0, 1.0));
    // Further out than kMaxStanceTurn, or in past the body's middle, is a tracker off the
    // instep (or a pose no one stands in), not a stance: the leg stays as the avatar stands.
    const double turn = wanted - now;
    if (!std::isfinite(turn) || std::abs(turn) > kMaxStanceTurn || outward * (ankleOut - model[middleJoint][3].x) <= 0)
        return 0.0;
    const glm::dmat4 about = turnAbout(hip, turn, Vec3(0, 0, 1));
    const Vec3 moved = Vec3(about * glm::dvec4(ankle, 1.0)) - ankle;
    // The turn is about the hip's own centre: the upper leg turns in place, the knee with it.
    for (size_t j = 0; j < model.size(); ++j) {
        const int joint = static_cast<int>(j);
        if (descendsFrom(s, joint, footJoint)) model[j] = glm::translate(glm::dmat4(1.0), moved) * model[j];
        else if (descendsFrom(s, joint, hipJoint)) model[j] = about * model[j];
    }
    return outward * turn;
}

// The user's torso as they stood at the press: people lean a few degrees forward or back, and
// an avatar stands straight, so its shoulders are over its hips where the user's are not. Laid
// onto both at once, the placement splits the difference (the second family's tuning half: the
// hips half a centimetre ahead of the user's on average, the shoulders as far behind). The
// avatar's upper body (the spine and all above it) is turned about its hips joint until its
// shoulders' middle lies on the line that leans from its hip joints' middle as the user's
// shoulders' middle does from theirs, each in its own frame (across: the hips, left to right;
// up: the stage's). The pivot is the hips joint (the spine's parent), which sits centimetres
// above the hip joints' middle, so the turn is solved for that pivot rather than taken as the
// angle between the two lines (which leans the shoulders a tenth short). A rig whose legs hang
// from its spine is left straight (turning the spine would swing its feet). Returns the angle,
// radians, positive forward.
double leanTorsoToUser(const Skeleton& s, const JointsAtWalkin& user, std::vector<glm::dmat4>& model) {
    const int hips = s.bone[index(HumanBone::Hips)], spine = s.bone[index(HumanBone::Spine)];
    const int left = s.bone[index(HumanBone::LeftUpperArm)], right = s.bone[index(HumanBone::RightUpperArm)];
    const int leftLeg = s.bone[index(HumanBone::LeftUpperLeg)], rightLeg = s.bone[index(HumanBone::RightUpperLeg)];
    if (hips < 0 || spine < 0 || left < 0 || right < 0 || leftLeg < 0 || rightLeg < 0 || !user.leftHip ||
        !user.rightHip)
        return 0.0;
    if (descendsFrom(s, leftLeg, spine) || descendsFrom(s, rightLeg, spine) || !descendsFrom(s, left, spine) ||
        !descendsFrom(s, right, spine))
        return 0.0;
    // The user's lean in their frame, as model-space coordinates (+X their right, -Z ahead).
    Vec3 across = *user.rightHip - *user.leftHip;
    across.y = 0;
    if (!(glm::length(across) > 1e-6)) return 0.0;
    across = glm::normalize(across);
    const Vec3 up(0, 1, 0), ahead = glm::cross(up, across);
    const Vec3 leaned = 0.5 * (user.leftShoulder + user.rightShoulder) - 0.5 * (*user.leftHip + *user.rightHip);
    // Forward and back only: from side to side the shoulders' middle is as good as the shoulder
    // centres along the arms, where the arm circles fix them least.
    const Vec3 userLean(0.0, glm::dot(leaned, up), -glm::dot(leaned, ahead));
    // In the avatar's sagittal plane, as (y, z): about +X a positive angle takes +Y toward +Z
    // (back), adding to atan2(z, y). With p from the legs' middle to the pivot and q from the
    // pivot to the shoulders' middle, p + R(angle) q is to lie along the user's lean u:
    // cross(u, p) + |q| sin(angle of q + angle - angle of u) = 0.
    const Vec3 pivot(model[hips][3]);
    const Vec3 legs = 0.5 * (Vec3(model[leftLeg][3]) + Vec3(model[rightLeg][3]));
    const Vec3 shoulders = 0.5 * (Vec3(model[left][3]) + Vec3(model[right][3]));
    const glm::dvec2 u(userLean.y, userLean.z), p(pivot.y - legs.y, pivot.z - legs.z),
        q(shoulders.y - pivot.y, shoulders.z - pivot.z);
    if (!(glm::length(u) > 1e-6) || !(glm::length(q) > 1e-6) || !isFinite(userLean) || !isFinite(pivot)) return 0.0;
    const glm::dvec2 along = glm::normalize(u);
    const double off = along.x * p.y - along.y * p.x;  // cross(u, p), metres
    const double raw = std::atan2(u.y, u.x) - std::atan2(q.y, q.x) + std::asin(std::clamp(-off / glm::length(q), -1.0, 1.0));
    const double angle = std::clamp(std::remainder(raw, 2.0 * std::numbers::pi), -kMaxTorsoLean, kMaxTorsoLean);
    if (!std::isfinite(angle)) return 0.0;
    const glm::dmat4 about = turnAbout(pivot, angle, Vec3(1, 0, 0));
    for (size_t j = 0; j < model.size(); ++j)
        if (descendsFrom(s, static_cast<int>(j), spine)) model[j] = about * model[j];
    return -angle;
}

}  // namespace

double toeOutAtWalkin(const Profile& profile) {
    if (!profile.walkin) return 0.0;
    const auto& d = profile.walkin->devices;
    double splay = footSplay(d[index(BodyPart::LeftFoot)], d[index(BodyPart::RightFoot)]);
    if (splay > std::numbers::pi) splay -= 2 * std::numbers::pi;
    if (splay < -std::numbers::pi) splay += 2 * std::numbers::pi;
    const double each = 0.5 * splay;
    // Feet turned in, or out beyond what people stand with, say the straps differ between the
    // feet rather than the feet: the avatar's feet then stay as it stands.
    if (!(each >= 0.0 && each <= kMaxToeOut)) return 0.0;  // NaN too
    return each;
}

const char* walkinModeName(WalkinMode mode) { return mode == WalkinMode::Paper ? "paper" : "measured"; }

Pose placementAtSpot(const WalkinSpot& spot) {
    return {Vec3(spot.x, 0, spot.z), glm::angleAxis(spot.yawDeg * std::numbers::pi / 180.0, Vec3(0, 1, 0))};
}

JointsAtWalkin jointsAtWalkin(const Profile& p) {
    if (!p.tpose || !p.walkin) throw InputError("profile: no T-pose or walk-in record to carry the joints with");
    const Pose& root0 = p.tpose->devices[index(BodyPart::Root)];
    const Pose& hmd0 = p.tpose->devices[index(BodyPart::Head)];
    const Pose& root1 = p.walkin->devices[index(BodyPart::Root)];
    const Pose& hmd1 = p.walkin->devices[index(BodyPart::Head)];
    auto carried = [](const Pose& from, const Pose& to, const Vec3& point) {
        return transformPoint(to, inverseTransformPoint(from, point));
    };
    JointsAtWalkin j;
    j.leftShoulder = carried(root0, root1, p.joints.leftShoulder);
    j.rightShoulder = carried(root0, root1, p.joints.rightShoulder);
    j.neck = carried(hmd0, hmd1, p.joints.neck);
    if (p.hips) {
        j.leftHip = transformPoint(root1, p.hips->leftInRoot);
        j.rightHip = transformPoint(root1, p.hips->rightInRoot);
    }
    return j;
}

WalkinResult computeWalkinOffsets(const Profile& profile, const FittedSkeleton& fitted, const std::string& avatarName,
                                  ScalingMethod method, WalkinMode mode) {
    if (!profile.walkin) throw InputError("profile: no walk-in (step 4) to take the offsets from");
    const Skeleton& s = fitted.skeleton;
    std::vector<glm::dmat4> model = modelTransforms(s);
    auto at = [&](HumanBone b) { return Vec3(model[s.bone[index(b)]][3]); };

    WalkinResult out;
    const Pose spot = placementAtSpot(profile.walkin->spot);
    out.placement = spot;

    // The user's joints at the press against the avatar's, for standing_off and placement:
    // the shoulders, and the hips where 2c measured them.
    std::optional<JointsAtWalkin> user;
    std::vector<Vec3> avatarJoints, userJoints;
    auto avatarJointsNow = [&] {
        std::vector<Vec3> joints = {at(HumanBone::LeftUpperArm), at(HumanBone::RightUpperArm)};
        if (userJoints.size() == 4) {
            joints.push_back(at(HumanBone::LeftUpperLeg));
            joints.push_back(at(HumanBone::RightUpperLeg));
        }
        return joints;
    };
    if (profile.tpose) {
        user = jointsAtWalkin(profile);
        userJoints = {user->leftShoulder, user->rightShoulder};
        if (user->leftHip && user->rightHip) {
            userJoints.push_back(*user->leftHip);
            userJoints.push_back(*user->rightHip);
        }
        avatarJoints = avatarJointsNow();
        double sum = 0;
        for (size_t i = 0; i < avatarJoints.size(); ++i)
            sum += glm::distance(transformPoint(spot, avatarJoints[i]), userJoints[i]);
        out.standingOff = sum / double(avatarJoints.size());
    } else if (mode == WalkinMode::Measured) {
        throw InputError("profile: no T-pose record (tpose) to carry the measured joints; use --walkin paper");
    }
    const double toeOut = mode == WalkinMode::Measured ? toeOutAtWalkin(profile) : 0.0;
    if (mode == WalkinMode::Measured) {
        out.torsoLean = leanTorsoToUser(s, *user, model);  // Measured has thrown above without a T-pose
        out.placement = fitPlacement(avatarJointsNow(), userJoints);
        const Pose toModel = inverse(out.placement);
        const auto& d = profile.walkin->devices;
        out.stanceTurn[0] = turnLegToStance(s, HumanBone::LeftUpperLeg, HumanBone::LeftFoot,
                                            transformPoint(toModel, d[index(BodyPart::LeftFoot)].position), toeOut,
                                            -1.0, model);
        out.stanceTurn[1] = turnLegToStance(s, HumanBone::RightUpperLeg, HumanBone::RightFoot,
                                            transformPoint(toModel, d[index(BodyPart::RightFoot)].position), toeOut,
                                            1.0, model);
    }
    out.model = model;

    // Each tracker's pose in its joint's frame: offset = joint^-1 * tracker.
    // Measured: the avatar's feet are turned out as far as the user's (toeOutAtWalkin), each
    // about its own ankle, before the feet's offsets are taken. Then the avatar's feet, and the
    // knees that bend over them, follow the user's toes through a squat; with straight feet the
    // knees would bend straight ahead while the user's go out over their toes.
    auto offsetOf = [&](HumanBone joint, BodyPart tracker, double turnOut) {
        Pose j = compose(out.placement, jointPose(model, s.bone[index(joint)]));
        j.rotation = glm::angleAxis(turnOut, Vec3(0, 1, 0)) * j.rotation;
        return compose(inverse(j), profile.walkin->devices[index(tracker)]);
    };
    out.offsets.avatar = avatarName;
    out.offsets.method = scalingMethodName(method);
    out.toeOut = toeOut;
    out.offsets.root = offsetOf(HumanBone::Hips, BodyPart::Root, 0.0);
    // A rotation about +Y by a positive angle turns the left foot's toes to the left (out).
    out.offsets.leftFoot = offsetOf(HumanBone::LeftFoot, BodyPart::LeftFoot, toeOut);
    out.offsets.rightFoot = offsetOf(HumanBone::RightFoot, BodyPart::RightFoot, -toeOut);
    return out;
}

}  // namespace fa
