// The body's pairs at the end of step 2: with the fitted rule (body_symmetry.h) the shoulder
// centres shared out about the neck and two hips to one height and either side of the head,
// each pair in the frame of step 1, the limbs' lengths moving with the centres, and said; and a
// lone hip mirrored across the body's middle.
#include "calibration_flow.h"
#include "text.h"

namespace fa {
namespace {

// A capture's fit as body_symmetry.h takes it (limbCentreIn), its points its fit's inliers.
LimbCentre limbCentre(const SphereCapture& capture, const SphereFit& fit, double limbLength, const Pose& frame) {
    return limbCentreIn(frame, fit, capture.inlierPoints(), limbLength);
}

}  // namespace

// The fitted rule: the shoulder centres shared out about the neck, their arm lengths with
// them, into p and the arms (finishStep2).
void CalibrationFlow::balanceShoulders(Profile& p, double& armLeft, double& armRight) const {
    // The neck as this session fitted it (a full calibration); else a previous profile's (a
    // redo of 2a) by its fit's largest uncertainty, all that the profile keeps; else, and for a
    // fitted neck with no finite error (not exact), one no fit converged on (the default, a
    // prior's fit): known across to kUnconvergedNeckAcross.
    const glm::dmat3 fitted = neck_.converged() && !redo_ ? correlatedCovariance(*neck_.fit()) : glm::dmat3(0.0);
    const auto& kept = p.fit[static_cast<int>(FitName::Neck)];
    const double across = redo_ && kept && kept->centreUncertainty ? *kept->centreUncertainty : kUnconvergedNeckAcross;
    const glm::dmat3 neckCovariance = knownCovariance(fitted) ? fitted : glm::dmat3(across * across);
    const Pose stage{};  // the shoulders are fitted in the frame of step 1 already
    const ShoulderBalance b = balanceShouldersOnNeck(
        limbCentre(leftShoulder_, *leftShoulder_.fit(), leftShoulder_.fit()->radius, stage),
        limbCentre(rightShoulder_, *rightShoulder_.fit(), rightShoulder_.fit()->radius, stage), p.joints.neck,
        neckCovariance);
    if (!b.applied) {
        say("step 2, shoulders about the neck: not shared out (a shoulder centre with no finite uncertainty); each "
            "stays as its fit found it");
        return;
    }
    p.joints.leftShoulder = b.left.centre;
    p.joints.rightShoulder = b.right.centre;
    armLeft = b.left.limbLength;
    armRight = b.right.limbLength;
    for (int side : {0, 1}) {
        auto& fit = p.fit[static_cast<int>(side == 0 ? FitName::LeftShoulder : FitName::RightShoulder)];
        if (fit) fit->movedBySymmetry = b.moved[side];
    }
    say(formatText("step 2, shoulders about the neck: their middle was %.1f cm off the neck across the body; "
                   "left centre moved %.1f cm, right %.1f cm, by how well each is known",
                   b.offSymmetric * 100, b.moved[0] * 100, b.moved[1] * 100));
}

// The fitted rule: two hips fitted each on its own, shared out to one height and either side of
// the HMD at step 1; into hips, and said.
std::optional<HipBalance> CalibrationFlow::balanceHipsInRoot(HipsInRoot& hips, const SphereFit& leftFit,
                                                             const SphereFit& rightFit) const {
    if (options_.stopping != StoppingRule::Fitted) return std::nullopt;
    const Pose& root = tpose_[index(BodyPart::Root)];
    const HipBalance b = balanceHips(limbCentre(leftHip_, leftFit, hips.leftLegLength, root),
                                     limbCentre(rightHip_, rightFit, hips.rightLegLength, root),
                                     tpose_[index(BodyPart::Head)].position);
    if (!b.applied) {
        say("step 2c, hips at one height and either side of the head: not shared out (a hip centre with no finite "
            "uncertainty); each stays as its fit found it");
        return b;
    }
    hips.leftInRoot = inverseTransformPoint(root, b.left.centre);
    hips.rightInRoot = inverseTransformPoint(root, b.right.centre);
    hips.leftLegLength = b.left.limbLength;
    hips.rightLegLength = b.right.limbLength;
    say(formatText("step 2c, hips at one height and either side of the head: the left was %.1f cm above the right "
                   "and their middle %.1f cm off the head across the body; left centre moved %.1f cm, right %.1f cm, "
                   "by how well each is known",
                   b.offLevel * 100, b.offSymmetric * 100, b.moved[0] * 100, b.moved[1] * 100));
    return b;
}

// A hip joint mirrored across the body's middle, in the root tracker's frame: the vertical
// plane through the HMD at step 1's T-pose, square to the line from the left hand to the
// right. Standing straight with the arms out, the head is over the pelvis's middle within
// about a centimetre (kHipsAboutHead), nearer than the feet (a stance is seldom even) or the root tracker (worn where
// the strap sits). A leg swing that only one leg finished (a recording that went on before
// the other converged) then still gives both hips, rather than L_leg for both.
Vec3 CalibrationFlow::mirroredHip(const Vec3& hipInRoot) const {
    const Pose& root = tpose_[index(BodyPart::Root)];
    Vec3 across = tpose_[index(BodyPart::RightHand)].position - tpose_[index(BodyPart::LeftHand)].position;
    across.y = 0;
    const Vec3 middle = tpose_[index(BodyPart::Head)].position;
    const Vec3 hip = transformPoint(root, hipInRoot);
    const Vec3 n = glm::length(across) > 1e-6 ? glm::normalize(across) : Vec3(1, 0, 0);
    return inverseTransformPoint(root, hip - 2.0 * glm::dot(hip - middle, n) * n);
}

}  // namespace fa
