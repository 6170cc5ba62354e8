#pragma once
// A body's joints come in pairs, and each pair sits as a body does: the shoulders either side
// of the neck, the hip joints either side of the pelvis's middle and at one height. A sphere
// fit knows each centre least along its limb (a cap of 30 to 50 degrees), where a drift of
// millimetres between the devices, or a girdle or sway the model does not have, moves it
// three to ten times as far, and on each side by its own amount. So where a pair is not as a
// body is, the difference says how far one or both are off, and it is shared between them by
// how well each is known: a soft linear constraint on the two centres, weighted least squares
// with each centre's covariance. What it cannot see is an error both share (both shoulders
// inward); the measured width keeps that.
#include <span>

#include "pose.h"
#include "sphere_fit.h"

namespace fa {

// How far a person's shoulder joints may sit off symmetric about the neck, metres: the body's
// own asymmetry (the simulated families have none; a real person's shoulders differ by about
// a centimetre), not a figure fitted to a simulator.
constexpr double kShoulderAsymmetry = 0.01;
// How well an unconverged neck (the default, or a fit with the default as a prior) is known
// from side to side, metres: the HMD sits on the head's middle, and the default neck 9 cm
// behind the eyes moves a centimetre across for a head turned 6 degrees at the T-pose.
constexpr double kUnconvergedNeckAcross = 0.01;

// How far a person's hip joints may sit off one height standing (legs of lengths a centimetre
// apart are common), and off symmetric about the HMD at the T-pose (standing straight with the
// arms out, the head is over the pelvis's middle within about that), metres: the body's.
constexpr double kPelvisLevel = 0.01;
constexpr double kHipsAboutHead = 0.01;

struct LimbCentre {
    Vec3 centre{0.0};
    double limbLength = 0;          // the sphere's radius, metres
    glm::dmat3 covariance{0.0};     // m^2, of the centre, residual correlation included
    Vec3 limbDirection{0.0};        // unit, from the centre toward the captured points
};

struct ShoulderBalance {
    LimbCentre left, right;         // after: centres moved, arm lengths with them (the wrists stay)
    double offSymmetric = 0;        // metres, how far the centres' middle was from the neck, across
    double moved[2] = {0, 0};       // metres each centre moved (left, right)
    bool applied = false;           // false: a centre or the neck not known (knownCovariance), nothing moved
};

struct HipBalance {
    LimbCentre left, right;         // after: centres moved, leg lengths with them (the feet stay)
    double offLevel = 0;            // metres, the left hip above the right
    double offSymmetric = 0;        // metres, the hips' middle from the HMD, across
    double moved[2] = {0, 0};
    bool applied = false;           // as ShoulderBalance's
};

// The centre covariance with the residuals' correlation: centreCovariance scaled by
// (centreUncertainty / centreStdError)^2; zero for a fit with no finite error, which the
// balance then leaves where it is.
glm::dmat3 correlatedCovariance(const SphereFit& fit);
// Whether a covariance says anything: a positive, finite trace. A centre with no finite error
// (a fit that could not tell) is not "known exactly": then nothing says which centre is off,
// and neither moves.
bool knownCovariance(const glm::dmat3& c);

// A fit made in `frame` (the root tracker's pose for the hips; none for the shoulders, fitted
// in the frame of step 1 already) as a LimbCentre in the frame of step 1: its centre carried,
// its correlated covariance turned (R C Rᵀ), the limb's direction from the centre toward the
// mean of the points it was fitted through.
LimbCentre limbCentreIn(const Pose& frame, const SphereFit& fit, std::span<const Vec3> points, double limbLength);

// neckCovariance: the neck centre's, m^2. All in the frame of step 1 (the T-pose), stage up +Y.
ShoulderBalance balanceShouldersOnNeck(const LimbCentre& left, const LimbCentre& right, const Vec3& neck,
                                       const glm::dmat3& neckCovariance);

// The hip joint centres at one height, then either side of the HMD at step 1 (`head`), in the
// frame of step 1, stage up +Y. Two hips fitted each on its own; a hip mirrored from the other
// already is both.
HipBalance balanceHips(const LimbCentre& left, const LimbCentre& right, const Vec3& head);

}  // namespace fa
