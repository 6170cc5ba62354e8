#pragma once
// Least-squares sphere through points: the centre of rotation of a limb end (§3.2). An
// algebraic fit (linear in centre and r^2 - |c|^2) gives the start; Gauss-Newton on the
// orthogonal distances refines it, which removes the algebraic fit's bias toward small spheres
// on a partial cap, and gives the covariance of the centre that the stopping rule of
// sphere_capture uses.
#include <algorithm>
#include <span>

#include "linear_algebra.h"
#include "pose.h"

namespace fa {

struct SphereFit {
    Vec3 centre{0.0};
    double radius = 0;
    double rms = 0;                // RMS of |p - c| - r, metres
    glm::dmat3 centreCovariance{0.0};  // m^2, from the residuals (sigma^2 (J^T J)^-1)
    double centreStdError = 0;     // metres: sqrt of the largest eigenvalue of centreCovariance
    double radiusStdError = 0;     // metres
    // The standard error assumes residuals independent from point to point, as tracking jitter
    // is. Residuals that come from the body not following the model (a girdle or a sway the
    // model does not have, an elbow bending with the arm's height) are smooth along the
    // limb's path, and averaging them over more points does not make the centre any better
    // known: the standard error then tells the variance but not the bias. The lag-one
    // correlation rho of the residuals in capture order (neighbours on the path) measures
    // that; for such an AR(1) series the variance of a mean grows by (1 + rho) / (1 - rho),
    // and the centre's uncertainty with it. rho 0 (jitter alone): the standard error; rho
    // near 1 (one smooth systematic error): up to the worst-case gain of the residuals'
    // whole length onto the centre.
    double residualCorrelation = 0;  // lag-one, of the residuals in the order the points came
    double centreUncertainty = 0;    // metres: centreStdError * sqrt((1 + rho) / (1 - rho))
    int outliers = 0;              // points left out of the fit (outlier_rule.h)
};

// The covariance of a least-squares fit's centre and radius from its Gauss-Newton normal
// matrix J^T J (unknowns: centre x, y, z, radius, then any others) and residual sum of
// squares: sigma^2 (J^T J)^-1 with sigma^2 = RSS / (n - N). Infinite errors when the fit is
// exactly determined or its information singular: the centre is then not constrained.
// The lag-one correlation of residuals in their order: sum r_i r_(i+1) / sum r_i^2.
double lagOneCorrelation(std::span<const double> residuals);

// Needs fit.residualCorrelation set first.
template <int N>
void setFitUncertainty(SphereFit& fit, const MatN<N>& jtj, double sumSquares, size_t n) {
    MatN<N> inverse{};
    if (n > static_cast<size_t>(N) && invertLinear<N>(jtj, inverse)) {
        const double sigma2 = sumSquares / static_cast<double>(n - N);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) fit.centreCovariance[c][r] = sigma2 * inverse[r][c];
        const SymmetricEigen3 e = eigenSymmetric(fit.centreCovariance);
        fit.centreStdError = std::sqrt(std::max(0.0, e.values[2]));
        fit.radiusStdError = std::sqrt(std::max(0.0, sigma2 * inverse[3][3]));
        // rho at most (n - N - 1) / (n - N + 1): the factor never exceeds sqrt(n - N), the
        // gain of the whole residual vector onto the centre when it is all one error.
        const double most = (static_cast<double>(n - N) - 1) / (static_cast<double>(n - N) + 1);
        const double rho = std::clamp(fit.residualCorrelation, 0.0, most);
        fit.centreUncertainty = fit.centreStdError * std::sqrt((1 + rho) / (1 - rho));
    } else {
        fit.centreStdError = INFINITY;
        fit.radiusStdError = INFINITY;
        fit.centreUncertainty = INFINITY;
    }
}

// Throws InputError for fewer than 4 points, non-finite points, or points that do not
// determine a sphere (identical, collinear or coplanar).
SphereFit fitSphere(std::span<const Vec3> points);

// A sphere through points that may not determine it (a small cap: the centre is known across
// the limb but hardly along it), with a prior on the centre: the maximum a posteriori centre
// under residuals of the fit's own RMS (at least kNoiseFloor) and an isotropic Gaussian prior
// of standard deviation priorStdDev around priorCentre. Where the points fix a direction the
// prior hardly moves it; where they do not, the prior decides. Throws InputError for fewer
// than 4 or non-finite points, or a non-positive prior deviation.
SphereFit fitSphereNear(std::span<const Vec3> points, const Vec3& priorCentre, double priorStdDev);

}  // namespace fa
