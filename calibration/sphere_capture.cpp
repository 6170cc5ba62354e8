#include "sphere_capture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "linear_algebra.h"
#include "shoulder_fit.h"

namespace fa {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

}  // namespace

std::optional<SphereFit> SphereCapture::fitPoints() const {
    if (points_.size() < 4) return std::nullopt;
    try {
        if (girdle_ && points_.size() > 6) return fitShoulderSphere(points_, up_, forward_).sphere;
        return fitSphere(points_);
    } catch (const InputError&) {
        return std::nullopt;  // not yet determined (a first arc is nearly planar): keep capturing
    }
}

void SphereCapture::useShoulderGirdle(const Vec3& up, const Vec3& forward) {
    girdle_ = true;
    up_ = up;
    forward_ = forward;
}

const char* stoppingRuleName(StoppingRule rule) {
    return rule == StoppingRule::Paper ? "paper" : "fitted";
}

CaptureParams shoulderCaptureParams() {
    CaptureParams p;
    p.exercise = "arm circles";
    p.n = 70; p.d = 0.05; p.tau = 0.02;  // §3.2.1
    p.fittedMinPoints = 50;
    p.minCapDeg = 34; p.maxCentreStdError = 0.003; p.stableOver = 10; p.stableWithin = 0.008;
    p.minSeconds = 8;  // 3.5 to 5.5 circles at the simulated users' 0.45-0.7 Hz
    return p;
}

CaptureParams neckCaptureParams() {
    CaptureParams p;
    p.exercise = "head rotations";
    p.n = 60; p.d = 0.015; p.tau = 0.02;  // §3.2.2
    p.fittedMinPoints = 40;
    p.minCapDeg = 15; p.maxCentreStdError = 0.003; p.stableOver = 10; p.stableWithin = 0.004;
    return p;
}

CaptureParams hipCaptureParams() {
    CaptureParams p;
    p.exercise = "leg swings";
    p.n = 50; p.d = 0.03; p.tau = 0.01;  // session-flow.md
    p.fittedMinPoints = 50;
    p.minCapDeg = 12; p.maxCentreStdError = 0.004; p.stableOver = 10; p.stableWithin = 0.005;
    p.maxRms = 0.015; p.minSweepDeg = 40;
    return p;
}

SphereCapture::SphereCapture(CaptureParams params, StoppingRule rule) : params_(params), rule_(rule) {}

bool SphereCapture::offer(const Vec3& point, double secondsIntoExercise) {
    if (converged_ || !isFinite(point)) return false;
    lastSeconds_ = secondsIntoExercise;
    // The fit was ready but the exercise too short: once it has lasted minSeconds, any point
    // finishes it. By then the cap is often full, every new position within d of a captured
    // one, so waiting for a captured point could take a minute.
    if (readyButForTime_ && secondsIntoExercise >= params_.minSeconds) {
        converged_ = true;
        seconds_ = secondsIntoExercise;
        return true;
    }
    // Algorithm 2, line 2: only points at least d from every captured point.
    for (const Vec3& p : points_)
        if (glm::distance(p, point) < params_.d) return false;

    const std::optional<SphereFit> before = fit_;
    points_.push_back(point);  // line 3: P' = P ∪ {p}
    fit_ = fitPoints();
    if (fit_) centreHistory_.push_back(fit_->centre);
    if (fit_) capDeg_ = capOf(*fit_);
    const int minimum = requiredPoints();
    if (static_cast<int>(points_.size()) < minimum || !fit_) return false;  // line 4

    const bool done = rule_ == StoppingRule::Paper
                          ? (before && paperConverged(*before, *fit_))
                          : fittedConverged(*fit_);
    readyButForTime_ = false;
    if (done && acceptable(*fit_)) {
        if (rule_ == StoppingRule::Fitted && secondsIntoExercise < params_.minSeconds) {
            readyButForTime_ = true;
            return false;
        }
        converged_ = true;
        seconds_ = secondsIntoExercise;
    }
    return converged_;
}

bool SphereCapture::paperConverged(const SphereFit& before, const SphereFit& after) const {
    // Lines 5-7: the centre moved less than tau when the new point was added.
    return glm::distance(before.centre, after.centre) < params_.tau;
}

bool SphereCapture::fittedConverged(const SphereFit& after) {
    if (capDeg_ < params_.minCapDeg) return false;
    if (!(after.centreStdError <= params_.maxCentreStdError)) return false;
    const int k = params_.stableOver;
    if (static_cast<int>(centreHistory_.size()) <= k) return false;
    const auto last = centreHistory_.end() - 1;
    for (auto it = last - k; it != last; ++it)
        if (glm::distance(*it, after.centre) > params_.stableWithin) return false;
    return true;
}

bool SphereCapture::acceptable(const SphereFit& fit) const {
    if (params_.maxRms > 0 && !(fit.rms < params_.maxRms)) return false;
    if (params_.minSweepDeg > 0 && sweepDegrees() < params_.minSweepDeg) return false;
    return true;
}

// The cap's spread: the directions from the centre, projected onto the plane tangent to
// their mean, and their scatter there. For a filled cap of half-angle theta each tangent
// direction has variance theta^2/4, so the effective half-angle is 2 sqrt(lambda). The
// narrower of the two tangent directions counts: a thin band (the arm moving only up and
// down, even along a long arc) determines the centre in one direction only.
double SphereCapture::capOf(const SphereFit& fit) const {
    std::vector<Vec3> directions;
    directions.reserve(points_.size());
    Vec3 mean(0.0);
    for (const Vec3& p : points_) {
        const Vec3 d = p - fit.centre;
        const double len = glm::length(d);
        if (len > 1e-9) {
            directions.push_back(d / len);
            mean += d / len;
        }
    }
    if (directions.size() < 3 || glm::length(mean) < 1e-9) return 0;
    mean = glm::normalize(mean);
    for (Vec3& d : directions) d -= glm::dot(d, mean) * mean;
    const SymmetricEigen3 e = eigenSymmetric(scatterOf(directions).matrix);
    // values[0] is the (near-zero) spread along the mean; values[1] the narrower tangent one.
    const double lambda = std::max(0.0, e.values[1]) / static_cast<double>(directions.size());
    return 2.0 * std::sqrt(lambda) * kDegrees;
}

double SphereCapture::sweepDegrees() const {
    if (!fit_) return 0;
    double widest = 0;
    for (size_t i = 0; i < points_.size(); ++i) {
        const Vec3 a = glm::normalize(points_[i] - fit_->centre);
        for (size_t j = i + 1; j < points_.size(); ++j) {
            const Vec3 b = glm::normalize(points_[j] - fit_->centre);
            widest = std::max(widest, std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
        }
    }
    return widest * kDegrees;
}

double SphereCapture::progress() const {
    if (converged_) return 1.0;
    const int minimum = requiredPoints();
    double p = std::min(1.0, points() / static_cast<double>(minimum));
    if (rule_ == StoppingRule::Fitted && params_.minCapDeg > 0)
        p = std::min(p, capDeg_ / params_.minCapDeg);
    if (rule_ == StoppingRule::Fitted && params_.minSeconds > 0) p = std::min(p, lastSeconds_ / params_.minSeconds);
    return std::min(p, 0.99);
}

std::string SphereCapture::missing() const {
    if (converged_) return "";
    char text[160];
    const int minimum = requiredPoints();
    if (points() < minimum) {
        std::snprintf(text, sizeof text, "keep going: %d of %d points", points(), minimum);
        return text;
    }
    if (rule_ == StoppingRule::Fitted && capDeg_ < params_.minCapDeg) {
        std::snprintf(text, sizeof text, "%s wider: the movement covers %.0f of %.0f degrees",
                      params_.exercise[0] == 'h' ? "turn the head" : "circle", capDeg_,
                      params_.minCapDeg);
        return text;
    }
    if (rule_ == StoppingRule::Fitted && lastSeconds_ < params_.minSeconds) {
        std::snprintf(text, sizeof text, "keep going: %.0f of %.0f seconds", std::floor(lastSeconds_), params_.minSeconds);
        return text;
    }
    if (fit_ && params_.maxRms > 0 && !(fit_->rms < params_.maxRms))
        return "keep the leg straight: the points do not lie on a sphere";
    if (params_.minSweepDeg > 0 && sweepDegrees() < params_.minSweepDeg)
        return "swing the leg further";
    return "keep going: the centre is still moving";
}

}  // namespace fa
