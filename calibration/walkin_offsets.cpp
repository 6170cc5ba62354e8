#include "walkin_offsets.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "error.h"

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
    if (each < 0.0 || each > kMaxToeOut) return 0.0;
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
    const auto model = modelTransforms(s);
    auto at = [&](HumanBone b) { return Vec3(model[s.bone[index(b)]][3]); };

    WalkinResult out;
    const Pose spot = placementAtSpot(profile.walkin->spot);
    out.placement = spot;

    // The user's joints at the press against the avatar's, for standing_off and placement.
    std::vector<Vec3> avatarJoints, userJoints;
    if (profile.tpose) {
        const JointsAtWalkin user = jointsAtWalkin(profile);
        avatarJoints = {at(HumanBone::LeftUpperArm), at(HumanBone::RightUpperArm)};
        userJoints = {user.leftShoulder, user.rightShoulder};
        if (user.leftHip && user.rightHip) {
            avatarJoints.push_back(at(HumanBone::LeftUpperLeg));
            avatarJoints.push_back(at(HumanBone::RightUpperLeg));
            userJoints.push_back(*user.leftHip);
            userJoints.push_back(*user.rightHip);
        }
        double sum = 0;
        for (size_t i = 0; i < avatarJoints.size(); ++i)
            sum += glm::distance(transformPoint(spot, avatarJoints[i]), userJoints[i]);
        out.standingOff = sum / double(avatarJoints.size());
    } else if (mode == WalkinMode::Measured) {
        throw InputError("profile: no T-pose record (tpose) to carry the measured joints; use --walkin paper");
    }
    if (mode == WalkinMode::Measured) out.placement = fitPlacement(avatarJoints, userJoints);

    // Each tracker's pose in its joint's frame: offset = joint^-1 * tracker.
    // Measured: the avatar's feet are turned out as far as the user's (toeOutAtWalkin), each
    // about its own ankle, before the feet's offsets are taken. Then the avatar's feet, and the
    // knees that bend over them, follow the user's toes through a squat; with straight feet the
    // knees would bend straight ahead while the user's go out over their toes.
    const double toeOut = mode == WalkinMode::Measured ? toeOutAtWalkin(profile) : 0.0;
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
