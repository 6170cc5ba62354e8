#pragma once
// The shoulder is no ball joint fixed in the torso: the shoulder girdle rises as the arm goes
// up and comes forward as it goes forward (the scapulohumeral rhythm), by a centimetre or two.
// A plain sphere fit of the arm circles then puts the centre where the shoulder was on
// average, pulled along the arm's axis where a cap determines it least. This fit models the
// centre as
//     c(u) = c0 + k_up * max(0, u·up) * up + k_forward * max(0, u·forward) * forward
// for an arm pointing along u, so c0 is the shoulder with the arm level and to the side: where
// it is in step 1's T-pose, the centre the paper asks for.
#include <span>

#include "sphere_fit.h"

namespace fa {

struct ShoulderFit {
    SphereFit sphere;        // centre = c0, radius = the arm's length, covariance of c0
    double riseUp = 0;       // k_up, metres of rise with the arm straight up
    double riseForward = 0;  // k_forward, metres forward with the arm straight forward
};

// up and forward: unit vectors of the user's frame from step 1. Throws InputError as fitSphere
// does. When the points do not reach above the horizontal or in front, the rise terms are held
// near zero by a weak prior and the fit is a sphere fit.
ShoulderFit fitShoulderSphere(std::span<const Vec3> points, const Vec3& up, const Vec3& forward);

// A point's geometric residual under the model: |p - c(u)| - radius, metres.
double shoulderResidual(const ShoulderFit& fit, const Vec3& p, const Vec3& up, const Vec3& forward);

}  // namespace fa
