#pragma once
// Least-squares sphere through points: the centre of rotation of a limb end (§3.2). An
// algebraic fit (linear in centre and r^2 - |c|^2) gives the start; Gauss-Newton on the
// orthogonal distances refines it, which removes the algebraic fit's bias toward small spheres
// on a partial cap, and gives the covariance of the centre that the stopping rule of
// sphere_capture uses.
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
};

// The covariance of a least-squares fit's centre and radius from its Gauss-Newton normal
// matrix J^T J (unknowns: centre x, y, z, radius, then any others) and residual sum of
// squares: sigma^2 (J^T J)^-1 with sigma^2 = RSS / (n - N). Infinite errors when the fit is
// exactly determined or its information singular: the centre is then not constrained.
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
    } else {
        fit.centreStdError = INFINITY;
        fit.radiusStdError = INFINITY;
    }
}

// Throws InputError for fewer than 4 points, non-finite points, or points that do not
// determine a sphere (identical, collinear or coplanar).
SphereFit fitSphere(std::span<const Vec3> points);

}  // namespace fa
