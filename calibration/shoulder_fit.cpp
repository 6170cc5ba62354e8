#include "shoulder_fit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "linear_algebra.h"

namespace fa {
namespace {

// The prior on each rise term: with no evidence a rise stays within a few centimetres of zero.
// Expressed as a pseudo-observation weight on k against residuals of about a millimetre.
constexpr double kRisePrior = 0.05;
constexpr double kMaxRise = 0.06;  // metres: more than any shoulder shrugs

// How far the girdle has moved, as a fraction of its full rise, for an arm whose direction
// has this component along up (or forward).
double girdleLaw(double along) { return std::max(0.0, along); }

}  // namespace

ShoulderFit fitShoulderSphere(std::span<const Vec3> points, const Vec3& up, const Vec3& forward) {
    ShoulderFit out;
    out.sphere = fitSphere(points);  // the start, and all the checks on the input
    Vec3 c0 = out.sphere.centre;
    double radius = out.sphere.radius, kUp = 0, kForward = 0;
    const size_t n = points.size();

    MatN<6> jtj{};
    for (int iteration = 0; iteration < 40; ++iteration) {
        jtj = MatN<6>{};
        VecN<6> jtr{};
        for (const Vec3& p : points) {
            // The arm's direction from the level shoulder decides how far the girdle moved.
            const Vec3 u = glm::normalize(p - c0);
            const double hUp = girdleLaw(glm::dot(u, up));
            const double hForward = girdleLaw(glm::dot(u, forward));
            const Vec3 centre = c0 + kUp * hUp * up + kForward * hForward * forward;
            const Vec3 v = p - centre;
            const double len = glm::length(v);
            if (len < 1e-9) continue;
            const Vec3 dir = v / len;
            const double row[6] = {-dir.x, -dir.y, -dir.z, -1.0, -glm::dot(dir, up) * hUp,
                                   -glm::dot(dir, forward) * hForward};
            const double r = len - radius;
            for (int a = 0; a < 6; ++a) {
                for (int b = 0; b < 6; ++b) jtj[a][b] += row[a] * row[b];
                jtr[a] += row[a] * r;
            }
        }
        const double prior = kRisePrior * kRisePrior;
        jtj[4][4] += prior;
        jtj[5][5] += prior;
        jtr[4] += prior * kUp;
        jtr[5] += prior * kForward;
        for (double& v : jtr) v = -v;
        VecN<6> step{};
        if (!solveLinear<6>(jtj, jtr, step)) break;
        c0 += Vec3(step[0], step[1], step[2]);
        radius += step[3];
        kUp = std::clamp(kUp + step[4], -kMaxRise, kMaxRise);
        kForward = std::clamp(kForward + step[5], -kMaxRise, kMaxRise);
        double size = 0;
        for (double s : step) size += std::abs(s);
        if (size < 1e-10) break;
    }
    if (!(radius > 0) || !isFinite(c0)) return out;  // keep the sphere fit

    SphereFit& s = out.sphere;
    s.centre = c0;
    s.radius = radius;
    out.riseUp = kUp;
    out.riseForward = kForward;
    double sumSquares = 0;
    std::vector<double> residuals(n);
    for (size_t i = 0; i < n; ++i) {
        residuals[i] = shoulderResidual(out, points[i], up, forward);
        sumSquares += residuals[i] * residuals[i];
    }
    s.rms = std::sqrt(sumSquares / static_cast<double>(n));
    s.residualCorrelation = lagOneCorrelation(residuals);
    setFitUncertainty<6>(s, jtj, sumSquares, n);
    return out;
}

double shoulderResidual(const ShoulderFit& fit, const Vec3& p, const Vec3& up, const Vec3& forward) {
    const Vec3& c0 = fit.sphere.centre;
    const Vec3 u = glm::normalize(p - c0);
    const Vec3 centre = c0 + fit.riseUp * girdleLaw(glm::dot(u, up)) * up +
                        fit.riseForward * girdleLaw(glm::dot(u, forward)) * forward;
    return glm::length(p - centre) - fit.sphere.radius;
}

}  // namespace fa
