#include "profile_adjustment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "avatar_coupling.h"
#include "error.h"
#include "text.h"

namespace fa {
namespace {

std::string signedCentimetres(double metres) { return formatText("%+.1f cm", metres * 100.0); }

bool isZero(const AdjustmentChange& c) { return c == AdjustmentChange{}; }

// The body fields of `p` set back to what calibration measured.
void restoreMeasured(Profile& p, const MeasuredBody& m) {
    p.measurements = m.measurements;
    p.joints = m.joints;
    p.headCenter = m.headCenter;
    p.hips = m.hips;
    if (p.walkin) p.walkin->standingOff = m.standingOff;
    p.offsets = m.offsets;
    p.adjustments.reset();
}

}  // namespace

const char* adjustedLengthKey(AdjustedLength length) {
    switch (length) {
        case AdjustedLength::ArmLengthLeft: return "arm_length_left";
        case AdjustedLength::ArmLengthRight: return "arm_length_right";
        case AdjustedLength::LegLength: return "leg_length";
        case AdjustedLength::TorsoLength: return "torso_length";
        case AdjustedLength::ShoulderWidth: return "shoulder_width";
    }
    return "?";
}

double& lengthChange(AdjustmentChange& c, AdjustedLength length) {
    switch (length) {
        case AdjustedLength::ArmLengthLeft: return c.armLengthLeft;
        case AdjustedLength::ArmLengthRight: return c.armLengthRight;
        case AdjustedLength::LegLength: return c.legLength;
        case AdjustedLength::TorsoLength: return c.torsoLength;
        case AdjustedLength::ShoulderWidth: return c.shoulderWidth;
    }
    throw std::logic_error("lengthChange: not a length");
}

double lengthChange(const AdjustmentChange& c, AdjustedLength length) {
    return lengthChange(const_cast<AdjustmentChange&>(c), length);
}

double measuredLength(const Measurements& m, AdjustedLength length) {
    switch (length) {
        case AdjustedLength::ArmLengthLeft: return m.armLengthLeft;
        case AdjustedLength::ArmLengthRight: return m.armLengthRight;
        case AdjustedLength::LegLength: return m.legLength;
        case AdjustedLength::TorsoLength: return m.torsoLength;
        case AdjustedLength::ShoulderWidth: return m.shoulderWidth;
    }
    throw std::logic_error("measuredLength: not a length");
}

double lengthChangeBound(const Measurements& measured, AdjustedLength length) {
    return std::min(kMaxLengthChange, kMaxLengthChangeFraction * std::abs(measuredLength(measured, length)));
}

std::optional<AdjustmentFault> findAdjustmentFault(const AdjustmentChange& change, const Measurements& measured) {
    for (int k = 0; k < kAdjustedLengthCount; ++k) {
        const auto length = static_cast<AdjustedLength>(k);
        const double d = lengthChange(change, length), bound = lengthChangeBound(measured, length);
        if (!std::isfinite(d)) return AdjustmentFault{adjustedLengthKey(length), "not a finite number"};
        if (std::abs(d) > bound)
            return AdjustmentFault{adjustedLengthKey(length),
                                   formatText("%s is beyond the bound of %.1f cm (the smaller of %.0f cm and %.0f %% "
                                              "of the measured %s)",
                                              signedCentimetres(d).c_str(), bound * 100, kMaxLengthChange * 100,
                                              kMaxLengthChangeFraction * 100,
                                              centimetres(measuredLength(measured, length)).c_str())};
    }
    for (int axis = 0; axis < 3; ++axis) {
        const double d = change.headCenter[axis];
        if (!std::isfinite(d)) return AdjustmentFault{"head_center", "not a finite number"};
        if (std::abs(d) > kMaxHeadCentreChange)
            return AdjustmentFault{"head_center", formatText("%s along %c is beyond the bound of %.1f cm",
                                                             signedCentimetres(d).c_str(), "xyz"[axis],
                                                             kMaxHeadCentreChange * 100)};
    }
    return std::nullopt;
}

MeasuredBody measuredBody(const Profile& p) {
    if (p.adjustments) return p.adjustments->measured;
    return MeasuredBody{p.measurements, p.joints, p.headCenter, p.hips,
                        p.walkin ? p.walkin->standingOff : std::nullopt, p.offsets};
}

Profile measuredProfile(const Profile& profile) {
    Profile p = profile;
    restoreMeasured(p, measuredBody(profile));
    return p;
}

Profile adjustProfile(const Profile& profile, const AdjustmentChange& change, const Skeleton* avatar) {
    const MeasuredBody measured = measuredBody(profile);
    if (const auto fault = findAdjustmentFault(change, measured.measurements))
        throw InputError("adjustments." + fault->field + ": " + fault->message);
    Profile p = measuredProfile(profile);
    if (isZero(change)) return p;

    Measurements& m = p.measurements;
    JointCentres& j = p.joints;
    m.armLengthLeft += change.armLengthLeft;
    m.armLengthRight += change.armLengthRight;

    // Shoulder width: each shoulder joint half the change outward along the line through both,
    // so their mean (h(C_shoulder), and with it L_torso) stays.
    const Vec3 across = j.rightShoulder - j.leftShoulder;
    if (!(glm::length(across) > 1e-6)) throw InputError("profile: joints: both shoulders in one place");
    const Vec3 axis = glm::normalize(across);
    j.leftShoulder -= 0.5 * change.shoulderWidth * axis;
    j.rightShoulder += 0.5 * change.shoulderWidth * axis;
    m.shoulderWidth += change.shoulderWidth;

    // Torso: the shoulders rise, the neck centre stays (L_neck = h(C_neck) - h(C_shoulder)).
    j.leftShoulder.y += change.torsoLength;
    j.rightShoulder.y += change.torsoLength;
    m.torsoLength += change.torsoLength;
    m.neckLength -= change.torsoLength;

    // Legs: L_leg, and the hip joint centres where step 2c measured them, which step 3 fits the
    // legs to. The root tracker stays where it was worn, so the hips move in its frame too.
    m.legLength += change.legLength;
    if (j.leftHip) j.leftHip->y += change.legLength;
    if (j.rightHip) j.rightHip->y += change.legLength;
    if (p.hips) {
        p.hips->leftLegLength += change.legLength;
        p.hips->rightLegLength += change.legLength;
        // Without a T-pose record the hips in the root's frame are used by nothing (walkin_offsets.h).
        if (p.tpose && j.leftHip && j.rightHip) {
            const Pose& root = p.tpose->devices[index(BodyPart::Root)];
            p.hips->leftInRoot = inverseTransformPoint(root, *j.leftHip);
            p.hips->rightInRoot = inverseTransformPoint(root, *j.rightHip);
        }
    }

    p.headCenter += change.headCenter;

    if (p.offsets) {
        if (!avatar) throw std::logic_error("adjustProfile: the profile has offsets and no avatar was given");
        const ScalingMethod method = p.offsets->method == "uniform" ? ScalingMethod::Uniform : ScalingMethod::Fitted;
        const WalkinMode mode = p.tpose ? WalkinMode::Measured : WalkinMode::Paper;
        const std::string name = p.offsets->avatar;
        coupleAvatar(p, *avatar, name, method, mode);
    }
    p.adjustments = Adjustments{change, measured};
    return p;
}

std::string describeChange(const AdjustmentChange& change) {
    std::string out;
    auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
    for (int k = 0; k < kAdjustedLengthCount; ++k) {
        const auto length = static_cast<AdjustedLength>(k);
        if (lengthChange(change, length) != 0)
            add(formatText("%s %+.1f cm", adjustedLengthKey(length), lengthChange(change, length) * 100.0));
    }
    const Vec3& c = change.headCenter;
    if (c != Vec3(0.0)) add(formatText("head_center (%+.1f, %+.1f, %+.1f) cm", c.x * 100.0, c.y * 100.0, c.z * 100.0));
    return out.empty() ? "no change" : out;
}

CarriedAdjustment carryAdjustment(const Profile& redone, const Profile& before, const Skeleton* avatar) {
    if (!before.adjustments || isZero(before.adjustments->change)) return {redone, std::nullopt, std::nullopt};
    const AdjustmentChange& change = before.adjustments->change;
    if (auto fault = findAdjustmentFault(change, measuredBody(redone).measurements))
        return {redone, std::nullopt, std::move(fault)};
    try {
        return {adjustProfile(redone, change, avatar), change, std::nullopt};
    } catch (const InputError& e) {
        // Step 3 cannot fit the adjusted body: the new measurement stays, as measured.
        return {redone, std::nullopt, AdjustmentFault{"change", e.what()}};
    }
}

}  // namespace fa
