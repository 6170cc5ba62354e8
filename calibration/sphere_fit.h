#pragma once
// Least-squares sphere through points: the centre of rotation of a limb end (§3.2). An
// algebraic fit (linear in centre and r^2 - |c|^2) gives the start; Gauss-Newton on the
// orthogonal distances refines it, which removes the algebraic fit's bias toward small spheres
// on a partial cap, and gives the covariance of the centre that the stopping rule of
// sphere_capture uses.
#include <span>

#include "pose.h"

namespace fa {

struct SphereFit {
    Vec3 centre{0.0};
    double radius = 0;
    double rms = 0;                // RMS of |p - c| - r, metres
    glm::dmat3 centreCovariance{0.0};  // m^2, from the residuals (sigma^2 (J^T J)^-1)
    double centreStdError = 0;     // metres: sqrt of the largest eigenvalue of centreCovariance
    double radiusStdError = 0;     // metres
};

// Throws InputError for fewer than 4 points, non-finite points, or points that do not
// determine a sphere (identical, collinear or coplanar).
SphereFit fitSphere(std::span<const Vec3> points);

}  // namespace fa
