#include "body_symmetry.h"

#include <array>
#include <cmath>
#include <optional>

namespace fa {

glm::dmat3 correlatedCovariance(const SphereFit& fit) {
    if (!(fit.centreStdError > 0) || !std::isfinite(fit.centreStdError) || !std::isfinite(fit.centreUncertainty))
        return glm::dmat3(0.0);
    const double gain = fit.centreUncertainty / fit.centreStdError;
    return fit.centreCovariance * (gain * gain);
}

LimbCentre limbCentreIn(const Pose& frame, const SphereFit& fit, std::span<const Vec3> points, double limbLength) {
    const glm::dmat3 turn = glm::mat3_cast(frame.rotation);
    Vec3 mean(0.0);
    for (const Vec3& q : points) mean += q;
    Vec3 direction = points.empty() ? Vec3(0.0) : mean / static_cast<double>(points.size()) - fit.centre;
    direction = glm::length(direction) > 1e-9 ? glm::normalize(turn * direction) : Vec3(0.0);
    return {transformPoint(frame, fit.centre), limbLength, turn * correlatedCovariance(fit) * glm::transpose(turn),
            direction};
}

bool knownCovariance(const glm::dmat3& c) {
    const double trace = c[0][0] + c[1][1] + c[2][2];
    return trace > 0 && std::isfinite(trace);
}

namespace {

// A linear constraint on a pair: dot(a, left) + dot(b, right) = target, with `extra` variance
// beyond the centres' own (how far a body's pair is off it).
struct Constraint {
    Vec3 a, b;
    double target = 0, extra = 0;
};

// The constraints together, by weighted least squares: each centre moves by its covariance
// times its directions in the constraints, Δ = -Σ Jᵀ (J Σ Jᵀ + E)⁻¹ g, the limb's length with
// it (the limb's end stays). Together rather than one after the other, so that a second
// constraint does not undo what the first moved where a centre's covariance couples the two
// directions. Returns each constraint's value before, minus its target; none, and nothing
// moved, where the system cannot be solved.
template <size_t N>
std::optional<std::array<double, N>> share(LimbCentre& left, LimbCentre& right, const std::array<Constraint, N>& cs) {
    static_assert(N == 1 || N == 2);
    std::array<double, N> g{};
    std::array<Vec3, N> leftPull, rightPull;
    for (size_t k = 0; k < N; ++k) {
        g[k] = glm::dot(cs[k].a, left.centre) + glm::dot(cs[k].b, right.centre) - cs[k].target;
        leftPull[k] = left.covariance * cs[k].a;
        rightPull[k] = right.covariance * cs[k].b;
    }
    auto s = [&](size_t i, size_t j) {
        return glm::dot(cs[i].a, leftPull[j]) + glm::dot(cs[i].b, rightPull[j]) + (i == j ? cs[i].extra : 0.0);
    };
    std::array<double, N> lambda{};
    if constexpr (N == 1) {
        if (!(s(0, 0) > 0) || !std::isfinite(s(0, 0))) return std::nullopt;
        lambda[0] = g[0] / s(0, 0);
    } else {
        const double det = s(0, 0) * s(1, 1) - s(0, 1) * s(1, 0);
        if (!(std::abs(det) > 0) || !std::isfinite(det)) return std::nullopt;
        lambda[0] = (s(1, 1) * g[0] - s(0, 1) * g[1]) / det;
        lambda[1] = (s(0, 0) * g[1] - s(1, 0) * g[0]) / det;
    }
    Vec3 moveLeft(0.0), moveRight(0.0);
    for (size_t k = 0; k < N; ++k) {
        moveLeft -= leftPull[k] * lambda[k];
        moveRight -= rightPull[k] * lambda[k];
    }
    if (!isFinite(moveLeft) || !isFinite(moveRight)) return std::nullopt;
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
    if (!knownCovariance(left.covariance) || !knownCovariance(right.covariance) || !across || !isFinite(neck)) return out;
    // The two centres' signed distances from the neck across the body add to zero.
    const Vec3& a = *across;
    const double extra = kShoulderAsymmetry * kShoulderAsymmetry + 4.0 * glm::dot(a, neckCovariance * a);
    const auto off = share<1>(out.left, out.right, {Constraint{a, a, 2.0 * glm::dot(a, neck), extra}});
    if (!off) return out;
    out.applied = true;
    out.offSymmetric = 0.5 * (*off)[0];
    out.moved[0] = glm::distance(out.left.centre, left.centre);
    out.moved[1] = glm::distance(out.right.centre, right.centre);
    return out;
}

HipBalance balanceHips(const LimbCentre& left, const LimbCentre& right, const Vec3& head) {
    HipBalance out{left, right};
    const std::optional<Vec3> across = acrossOf(left, right);
    if (!knownCovariance(left.covariance) || !knownCovariance(right.covariance) || !across || !isFinite(head)) return out;
    const Vec3 up(0, 1, 0);
    const Vec3& a = *across;
    const auto off = share<2>(out.left, out.right,
                              {Constraint{up, -up, 0.0, kPelvisLevel * kPelvisLevel},
                               Constraint{a, a, 2.0 * glm::dot(a, head), 4.0 * kHipsAboutHead * kHipsAboutHead}});
    if (!off) return out;
    out.applied = true;
    out.offLevel = (*off)[0];
    out.offSymmetric = 0.5 * (*off)[1];
    out.moved[0] = glm::distance(out.left.centre, left.centre);
    out.moved[1] = glm::distance(out.right.centre, right.centre);
    return out;
}

}  // namespace fa
