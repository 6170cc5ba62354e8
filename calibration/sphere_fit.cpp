#include "sphere_fit.h"

#include <cmath>
#include <string>
#include <vector>

#include "error.h"
#include "linear_algebra.h"

namespace fa {
namespace {

// Algebraic fit on points relative to their mean (for conditioning): 2 p·c + e = |p|^2 with
// e = r^2 - |c|^2, solved by the normal equations.
bool algebraicFit(std::span<const Vec3> points, const Vec3& mean, Vec3& out_centre, double& out_radius) {
    Mat4 ata{};
    Vec4 atb{};
    for (const Vec3& q : points) {
        const Vec3 p = q - mean;
        const double row[4] = {2 * p.x, 2 * p.y, 2 * p.z, 1.0};
        const double rhs = glm::dot(p, p);
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) ata[r][c] += row[r] * row[c];
            atb[r] += row[r] * rhs;
        }
    }
    Vec4 x{};
    if (!solve4(ata, atb, x)) return false;
    const Vec3 c(x[0], x[1], x[2]);
    const double r2 = x[3] + glm::dot(c, c);
    if (!(r2 > 0)) return false;
    out_centre = c + mean;
    out_radius = std::sqrt(r2);
    return true;
}

void checkPoints(std::span<const Vec3> points) {
    if (points.size() < 4) throw InputError("sphere fit needs at least 4 points, got " + std::to_string(points.size()));
    for (size_t i = 0; i < points.size(); ++i)
        if (!isFinite(points[i]))
            throw InputError("sphere fit: point " + std::to_string(i) + " is not finite");
}

}  // namespace

double lagOneCorrelation(std::span<const double> residuals) {
    double lagged = 0, squares = 0;
    for (size_t i = 0; i < residuals.size(); ++i) {
        squares += residuals[i] * residuals[i];
        if (i + 1 < residuals.size()) lagged += residuals[i] * residuals[i + 1];
    }
    return squares > 0 ? lagged / squares : 0.0;
}

namespace {

// The fit's residuals, RMS, their lag-one correlation and the centre's uncertainty, from the
// last Gauss-Newton normal matrix.
void finishFit(std::span<const Vec3> points, const Mat4& jtj, SphereFit& fit) {
    const size_t n = points.size();
    double sumSquares = 0;
    std::vector<double> residuals(n);
    for (size_t i = 0; i < n; ++i) {
        residuals[i] = glm::length(points[i] - fit.centre) - fit.radius;
        sumSquares += residuals[i] * residuals[i];
    }
    fit.rms = std::sqrt(sumSquares / static_cast<double>(n));
    fit.residualCorrelation = lagOneCorrelation(residuals);
    setFitUncertainty<4>(fit, jtj, sumSquares, n);
}

}  // namespace

SphereFit fitSphere(std::span<const Vec3> points) {
    checkPoints(points);

    const Scatter s = scatterOf(points);
    const SymmetricEigen3 spread = eigenSymmetric(s.matrix);
    // Points on a plane (a single circle, a line, one point) lie on infinitely many spheres.
    // The threshold is relative, so only exact degeneracy is refused; a nearly flat cap is
    // fitted, and its large centre covariance says how little it tells.
    if (!(spread.values[2] > 1e-12) || spread.values[0] <= 1e-14 * spread.values[2])
        throw InputError("sphere fit: the points are identical, collinear or coplanar; no sphere is defined");

    SphereFit fit;
    if (!algebraicFit(points, s.mean, fit.centre, fit.radius))
        throw InputError("sphere fit: the points do not determine a sphere");

    // Gauss-Newton on r_i = |p_i - c| - R. Unknowns (c, R).
    Mat4 jtj{};
    for (int iteration = 0; iteration < 50; ++iteration) {
        jtj = Mat4{};
        Vec4 jtr{};
        for (const Vec3& p : points) {
            const Vec3 d = p - fit.centre;
            const double len = glm::length(d);
            if (len < 1e-12) continue;  // a point at the centre has no gradient
            const Vec3 u = d / len;
            const double row[4] = {-u.x, -u.y, -u.z, -1.0};
            const double r = len - fit.radius;
            for (int a = 0; a < 4; ++a) {
                for (int b = 0; b < 4; ++b) jtj[a][b] += row[a] * row[b];
                jtr[a] += row[a] * r;
            }
        }
        Vec4 step{};
        for (double& v : jtr) v = -v;
        if (!solve4(jtj, jtr, step)) break;  // keep the algebraic estimate
        fit.centre += Vec3(step[0], step[1], step[2]);
        fit.radius += step[3];
        if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) + std::abs(step[3]) < 1e-10) break;
    }
    if (!(fit.radius > 0) || !isFinite(fit.centre))
        throw InputError("sphere fit: the points do not determine a sphere");

    finishFit(points, jtj, fit);
    return fit;
}

SphereFit fitSphereNear(std::span<const Vec3> points, const Vec3& priorCentre, double priorStdDev) {
    const size_t n = points.size();
    checkPoints(points);
    if (!(priorStdDev > 0) || !isFinite(priorCentre))
        throw InputError("sphere fit: the prior's centre and deviation must be finite and the deviation positive");
    // Tracking jitter is a fraction of a millimetre; a residual scale below this would let a
    // near-perfect fit overrule the prior in directions it does not determine.
    constexpr double kNoiseFloor = 0.0005;

    SphereFit fit;
    fit.centre = priorCentre;
    double mean = 0;
    for (const Vec3& p : points) mean += glm::length(p - fit.centre);
    fit.radius = mean / static_cast<double>(n);
    double sigma = kNoiseFloor * 4;  // a first scale; the fit's own RMS replaces it
    Mat4 jtj{};
    for (int iteration = 0; iteration < 50; ++iteration) {
        jtj = Mat4{};
        Vec4 jtr{};
        double sumSquares = 0;
        for (const Vec3& p : points) {
            const Vec3 d = p - fit.centre;
            const double len = glm::length(d);
            if (len < 1e-12) continue;
            const Vec3 u = d / len;
            const double row[4] = {-u.x, -u.y, -u.z, -1.0};
            const double r = len - fit.radius;
            sumSquares += r * r;
            for (int a = 0; a < 4; ++a) {
                for (int b = 0; b < 4; ++b) jtj[a][b] += row[a] * row[b];
                jtr[a] += row[a] * r;
            }
        }
        // The prior as pseudo-observations on the centre, in units of the residuals' scale.
        const double w = (sigma / priorStdDev) * (sigma / priorStdDev);
        for (int a = 0; a < 3; ++a) {
            jtj[a][a] += w;
            jtr[a] += w * (fit.centre[a] - priorCentre[a]);
        }
        Vec4 step{};
        for (double& v : jtr) v = -v;
        if (!solve4(jtj, jtr, step)) break;
        fit.centre += Vec3(step[0], step[1], step[2]);
        fit.radius += step[3];
        sigma = std::max(kNoiseFloor, std::sqrt(sumSquares / static_cast<double>(n)));
        if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) + std::abs(step[3]) < 1e-10) break;
    }
    if (!(fit.radius > 0) || !isFinite(fit.centre))
        throw InputError("sphere fit: the points do not determine a sphere, even with the prior");
    finishFit(points, jtj, fit);
    return fit;
}

}  // namespace fa
