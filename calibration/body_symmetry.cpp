#include "body_symmetry.h"

#include <cmath>
#include <optional>

namespace fa {

glm::dmat3 correlatedCovariance(const SphereFit& fit) {
    if (!(fit.centreStdError > 0) || !std::isfinite(fit.centreStdError) || !std::isfinite(fit.centreUncertainty))
        return glm::dmat3(0.0);
    const double gain = fit.centreUncertainty / fit.centreStdError;
    return fit.centreCovariance * (gain * gain);
}

namespace {

// A centre with no finite error (a fit that could not tell) is not "known exactly": then
// nothing says which centre is off, and neither moves.
bool known(const glm::dmat3& c) {
    const double trace = c[0][0] + c[1][1] + c[2][2];
    return trace > 0 && std::isfinite(trace);
}

// The constraint dot(a, left) + dot(b, right) = target, with `extra` variance beyond the
// centres' own, by weighted least squares: each centre moves by its covariance times its
// direction in the constraint, the limb's length with it (the limb's end stays). Returns the
// constraint's value before, minus the target.
double share(LimbCentre& left, LimbCentre& right, const Vec3& a, const Vec3& b, double target, double extra) {
    const double g = glm::dot(a, left.centre) + glm::dot(b, right.centre) - target;
    const Vec3 leftPull = left.covariance * a, rightPull = right.covariance * b;
    const double variance = glm::dot(a, leftPull) + glm::dot(b, rightPull) + extra;
    if (!(variance > 0) || !std::isfinite(variance) || !std::isfinite(g)) return g;
    const Vec3 moveLeft = -leftPull * (g / variance), moveRight = -rightPull * (g / variance);
    if (!isFinite(moveLeft) || !isFinite(moveRight)) return g;
    left.centre += moveLeft;
    right.centre += moveRight;
    // A centre moved toward the limb's end shortens the limb.
    left.limbLength -= glm::dot(moveLeft, left.limbDirection);
    right.limbLength -= glm::dot(moveRight, right.limbDirection);
    return g;
}

// Across the body, level: from the left centre to the right, or none.
std::optional<Vec3> acrossOf(const LimbCentre& left, const LimbCentre& right) {
    Vec3 across = right.centre - left.centre;
    across.y = 0;
    if (!(glm::length(across) > 1e-6)) return std::nullopt;
    return glm::normalize(across);
}

}  // namespace

ShoulderBalance balanceShouldersOnNeck(const LimbCentre& left, const LimbCentre& right, const Vec3& neck,
                                       const glm::dmat3& neckCovariance) {
    ShoulderBalance out{left, right};
    const std::optional<Vec3> across = acrossOf(left, right);
    if (!known(left.covariance) || !known(right.covariance) || !across || !isFinite(neck)) return out;
    // The two centres' signed distances from the neck across the body add to zero.
    const Vec3& a = *across;
    const double extra = kShoulderAsymmetry * kShoulderAsymmetry + 4.0 * glm::dot(a, neckCovariance * a);
    out.offSymmetric = 0.5 * share(out.left, out.right, a, a, 2.0 * glm::dot(a, neck), extra);
    out.moved[0] = glm::distance(out.left.centre, left.centre);
    out.moved[1] = glm::distance(out.right.centre, right.centre);
    return out;
}

HipBalance balanceHips(const LimbCentre& left, const LimbCentre& right, const Vec3& head) {
    HipBalance out{left, right};
    const std::optional<Vec3> across = acrossOf(left, right);
    if (!known(left.covariance) || !known(right.covariance) || !across || !isFinite(head)) return out;
    const Vec3 up(0, 1, 0);
    out.offLevel = share(out.left, out.right, up, -up, 0.0, kPelvisLevel * kPelvisLevel);
    const Vec3& a = *across;
    out.offSymmetric =
        0.5 * share(out.left, out.right, a, a, 2.0 * glm::dot(a, head), 4.0 * kHipsAboutHead * kHipsAboutHead);
    out.moved[0] = glm::distance(out.left.centre, left.centre);
    out.moved[1] = glm::distance(out.right.centre, right.centre);
    return out;
}

}  // namespace fa
