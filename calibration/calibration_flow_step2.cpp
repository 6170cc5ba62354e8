// The end of step 2: the measurements from what the arm circles, head rotations and leg
// swings fitted (or, with --redo, what the previous profile had for the steps not redone),
// the hips from the leg swings, and the neck from head rotations too small to converge.
#include <cmath>

#include "calibration_flow.h"
#include "error.h"
#include "measurements.h"
#include "text.h"

namespace fa {

void CalibrationFlow::finishStep2(double time) {
    Profile& p = profile_;
    for (int part = 0; part < kBodyPartCount; ++part) p.roles[part] = devices_[identification_->device[part]].id;
    p.tpose = TPoseRecord{tposeTime_, tpose_};

    const Pose& hmd = tpose_[index(BodyPart::Head)];
    // What each step measured, or with --redo, what the previous profile had for the others.
    const bool all = !redo_;
    double armLeft = previous_.measurements.armLengthLeft, armRight = previous_.measurements.armLengthRight;
    if (redo_) carryPrevious(p);
    if (all || *redo_ == CalibrationStep::ArmCircles) {
        const SphereFit& left = *leftShoulder_.fit();
        const SphereFit& right = *rightShoulder_.fit();
        p.joints.leftShoulder = left.centre;
        p.joints.rightShoulder = right.centre;
        armLeft = left.radius;
        armRight = right.radius;
        p.fit[static_cast<int>(FitName::LeftShoulder)] = summary(leftShoulder_, FitName::LeftShoulder);
        p.fit[static_cast<int>(FitName::RightShoulder)] = summary(rightShoulder_, FitName::RightShoulder);
    }
    if (all || *redo_ == CalibrationStep::HeadRotations) {
        p.fit[static_cast<int>(FitName::Neck)].reset();
        if (neck_.converged()) {
            p.joints.neck = neck_.fit()->centre;
            // The fitted rule: the neck's centre as the HMD saw it (HeadCentreGrid::onPlane).
            p.headCenter = options_.stopping == StoppingRule::Fitted ? headGrid_.onPlane(neck_.fit()->centre)
                                                                     : headGrid_.headCentre();
            p.fit[static_cast<int>(FitName::Neck)] = summary(neck_, FitName::Neck);
        } else {
            // The head centre as with a converged neck, from the neck the rotations gave; with no
            // such neck, both defaults.
            const std::optional<Vec3> neck = neckFromTooLittle();
            p.joints.neck = neck ? *neck : defaultNeckCentre(hmd);
            p.headCenter = neck ? headGrid_.onPlane(*neck) : defaultHeadCentre(hmd.position.y);
        }
    }
    if (options_.stopping == StoppingRule::Fitted && (all || *redo_ == CalibrationStep::ArmCircles))
        balanceShoulders(p, armLeft, armRight);
    const TPoseHeights heights{hmd.position.y, tpose_[index(BodyPart::Root)].position.y,
                               tpose_[index(BodyPart::LeftFoot)].position.y,
                               tpose_[index(BodyPart::RightFoot)].position.y};
    p.measurements = computeMeasurements(heights, p.joints.leftShoulder, p.joints.rightShoulder, p.joints.neck, armLeft,
                                         armRight);

    if (all || *redo_ == CalibrationStep::LegSwings) hipsFromLegSwings(p);
    haveProfile_ = true;

    const Measurements& m = p.measurements;
    say(formatText("step 2, measurements: eye height %.3f m, arms %.3f / %.3f m (left / right), leg %.3f m, "
               "torso %.3f m, neck %.3f m, eyes %.3f m, shoulder width %.3f m",
               m.eyeHeight, m.armLengthLeft, m.armLengthRight, m.legLength, m.torsoLength, m.neckLength,
               m.eyesLength, m.shoulderWidth));
    // Step 3 resizes an avatar's skeleton from these; it needs an avatar, which this flow
    // does not hold (the avatar issue adds it to `calibrate --avatar`).
    step_ = CalibrationStep::WalkIn;
    stepStart_ = time;
    lastRefusal_.clear();
}

// The hips 2c measured, into p (finishStep2).
void CalibrationFlow::hipsFromLegSwings(Profile& p) {
    // Leg swings redone without a hip keep the hips the profile had. A hip is its converged
    // fit or, with the fitted rule, its best fit where that beats the fallback
    // (hipFromUnfinished); one such hip gives the other by mirroring.
    const bool beside[2] = {rightHip_.converged(), leftHip_.converged()};  // the fallback is the mirror
    const bool use[2] = {leftHip_.converged() || hipFromUnfinished(0, beside[0]),
                         rightHip_.converged() || hipFromUnfinished(1, beside[1])};
    const bool oneHip = use[0] != use[1] && options_.stopping == StoppingRule::Fitted;
    if ((use[0] && use[1]) || oneHip) {
        const bool left = use[0];
        // One hip found gives the other by mirroring, with the found leg's length.
        auto hipFit = [](const SphereCapture& c) { return c.converged() ? &*c.fit() : &*c.unfinishedFit(); };
        const SphereFit* leftFit = left ? hipFit(leftHip_) : nullptr;
        const SphereFit* rightFit = use[1] ? hipFit(rightHip_) : nullptr;
        HipsInRoot hips;
        hips.leftInRoot = leftFit ? leftFit->centre : mirroredHip(rightFit->centre);
        hips.rightInRoot = rightFit ? rightFit->centre : mirroredHip(leftFit->centre);
        hips.leftLegLength = (leftFit ? leftFit : rightFit)->radius;
        hips.rightLegLength = (rightFit ? rightFit : leftFit)->radius;
        std::optional<HipBalance> balance;
        if (leftFit && rightFit) balance = balanceHipsInRoot(hips, *leftFit, *rightFit);
        const Pose& root = tpose_[index(BodyPart::Root)];
        p.joints.leftHip = transformPoint(root, hips.leftInRoot);
        p.joints.rightHip = transformPoint(root, hips.rightInRoot);
        p.hips = hips;
        if (use[0]) p.fit[static_cast<int>(FitName::LeftHip)] = summary(leftHip_, FitName::LeftHip);
        if (use[1]) p.fit[static_cast<int>(FitName::RightHip)] = summary(rightHip_, FitName::RightHip);
        if (balance && balance->applied) {
            p.fit[static_cast<int>(FitName::LeftHip)]->movedBySymmetry = balance->moved[0];
            p.fit[static_cast<int>(FitName::RightHip)]->movedBySymmetry = balance->moved[1];
        }
        if (oneHip)
            say(formatText("step 2c, leg swings: the %s hip is the %s one mirrored across the body's middle (its own "
                           "fit: %s); repeat step 2c for both: fitted-avatars session --profile PROFILE --redo 2c",
                           left ? "right" : "left", left ? "left" : "right",
                           (left ? rightHip_ : leftHip_).missing().c_str()));
    }
}

// The neck when 2b ended before its fit converged (skipped, or a recording gone on to the leg
// swings): with the fitted rule and at least kNeckPriorPoints captured, the head rotations so
// far with the documented default as a prior of kNeckPriorStdDev (adults' neck pivots differ
// from the eye-height-scaled default by a centimetre or two each way); the default alone
// otherwise. Small head rotations fix the neck across the head's path but hardly along it;
// the prior fills in only what they leave open.
std::optional<Vec3> CalibrationFlow::neckFromTooLittle() {
    constexpr double kNeckPriorStdDev = 0.02;
    if (!neckPriorPossible()) return std::nullopt;
    const Vec3 fallback = defaultNeckCentre(tpose_[index(BodyPart::Head)]);
    try {
        const std::vector<Vec3> points = neck_.inlierPoints();
        const SphereFit fit = fitSphereNear(points, fallback, kNeckPriorStdDev);
        say(formatText("step 2b, head rotations: the neck from %d points of too little movement, with the default "
                       "as a prior: %.1f cm from the default, rms %.1f mm",
                       static_cast<int>(points.size()), glm::distance(fit.centre, fallback) * 100, fit.rms * 1000));
        return fit.centre;
    } catch (const InputError&) {
        return std::nullopt;
    }
}

// Said where 2b ends unconverged: what neckFromTooLittle will make of it.
const char* CalibrationFlow::neckLeftTo() const {
    return neckPriorPossible()
               ? "the neck from its rotations so far with the default as a prior, the head centre from that neck"
               : "neck and head centre take their defaults";
}

}  // namespace fa
