#include "sphere_capture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "error.h"
#include "linear_algebra.h"
#include "outlier_rule.h"
#include "shoulder_fit.h"

namespace fa {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

}  // namespace

std::optional<SphereFit> SphereCapture::fitOnce(std::span<const Vec3> points, ShoulderFit& out_girdle) const {
    if (points.size() < 4) return std::nullopt;
    try {
        if (girdle_ && points.size() > 6) {
            out_girdle = fitShoulderSphere(points, up_, forward_);
            return out_girdle.sphere;
        }
        out_girdle = ShoulderFit{fitSphere(points)};
        return out_girdle.sphere;
    } catch (const InputError&) {
        return std::nullopt;  // not yet determined (a first arc is nearly planar): keep capturing
    }
}

// With the fitted rule the fit leaves out the points its own residuals call outliers (a jump
// the jump filter did not catch: one after a dropout, one slower than a sample): fit all,
// flag, fit the rest, flag again against that fit, until the flags hold. Every point is
// flagged afresh each time, so a point flagged while the fit was still poor comes back.
std::optional<SphereFit> SphereCapture::fitPoints() {
    outlier_.assign(points_.size(), 0);
    ShoulderFit model;
    std::optional<SphereFit> fit = fitOnce(points_, model);
    if (!fit || rule_ == StoppingRule::Paper || static_cast<int>(points_.size()) < kRobustFrom) return fit;
    std::vector<double> residuals(points_.size());
    std::vector<char> flags;
    for (int round = 0; round < 4; ++round) {
        for (size_t i = 0; i < points_.size(); ++i) residuals[i] = shoulderResidual(model, points_[i], up_, forward_);
        flagOutliers(residuals, params_.outliers, flags);
        if (flags == outlier_) break;
        outlier_ = flags;
        const std::vector<Vec3> kept = inlierPoints();
        ShoulderFit refit;
        const std::optional<SphereFit> again = fitOnce(kept, refit);
        if (!again) break;  // keep the last fit that could be made
        fit = again;
        model = refit;
    }
    fit->outliers = static_cast<int>(std::count(outlier_.begin(), outlier_.end(), 1));
    return fit;
}

std::vector<Vec3> SphereCapture::inlierPoints() const {
    std::vector<Vec3> kept;
    kept.reserve(points_.size());
    for (size_t i = 0; i < points_.size(); ++i)
        if (i >= outlier_.size() || !outlier_[i]) kept.push_back(points_[i]);
    return kept;
}

int SphereCapture::points() const {
    return static_cast<int>(points_.size()) - static_cast<int>(std::count(outlier_.begin(), outlier_.end(), 1));
}

void SphereCapture::useBodyFrame(const Vec3& up, const Vec3& forward) {
    up_ = up;
    forward_ = forward;
    bodyFrame_ = true;
}

void SphereCapture::useShoulderGirdle(const Vec3& up, const Vec3& forward) {
    girdle_ = true;
    useBodyFrame(up, forward);
}

const char* stoppingRuleName(StoppingRule rule) {
    return rule == StoppingRule::Paper ? "paper" : "fitted";
}

// The fitted rule's constants were chosen on the tuning half of the second family of
// simulated people (engine/cohort/README.md; tests/bench/cohort_accuracy.cpp --half tuning),
// never on the people tests/bench/README.md reports (its testing half, and the first family);
// calibration/README.md ("The fitted rule") says what each choice cost and bought there.
CaptureParams shoulderCaptureParams() {
    return {.exercise = "arm circles",
            .n = 70, .d = 0.05, .tau = 0.02,  // §3.2.1
            .fittedMinPoints = 20, .fittedD = 0.03,
            .minCapDeg = 28, .maxCentreStdError = 0.004, .stableOver = 10, .stableWithin = 0.008,
            .minTurns = 4};
}

CaptureParams neckCaptureParams() {
    return {.exercise = "head rotations",
            .n = 60, .d = 0.015, .tau = 0.02,  // §3.2.2
            .fittedMinPoints = 40, .fittedD = 0.008,
            .minCapDeg = 10, .maxCentreStdError = 0.005, .stableOver = 10, .stableWithin = 0.004};
}

CaptureParams hipCaptureParams() {
    return {.exercise = "leg swings",
            .n = 50, .d = 0.03, .tau = 0.01,  // session-flow.md
            .fittedMinPoints = 20, .fittedD = 0.01,
            // A swing forward and back hardly to the side is a thin band: 3 degrees in the
            // narrower direction is what a 10 degree sideways swing gives; under it the band is
            // an arc, and an arc lies on a whole line of spheres.
            .minCapDeg = 6, .capByExtent = true,
            .maxCentreStdError = 0.006, .stableOver = 10, .stableWithin = 0.01,
            .maxRms = 0.015, .minSweepDeg = 40,  // session-flow.md, as published
            // The fitted rule asks for no sweep angle: its own tests (the cap's narrower
            // direction, the centre's standard error, the centre holding still, the RMS) say
            // when the centre is known, and a 36 degree swing forward and back with a little to
            // the side fixes a hip as well as a 40 degree one. A walk or a bent knee is refused
            // by the RMS and, in the flow, by the root tracker travelling (calibration/README.md,
            // "The fitted rule").
            .fittedMinSweepDeg = 0,
            // Where the leg swings end (a recording's press, a skip) before a hip converged, its
            // fit as it stands is better than L_leg when even its error bound is under L_leg's
            // error.
            .unfinishedMaxUncertainty = kLLegHipError / kHipErrorPerUncertainty};
}

SphereCapture::SphereCapture(CaptureParams params, StoppingRule rule) : params_(params), rule_(rule) {}

bool SphereCapture::offer(const Vec3& point, double secondsIntoExercise) {
    if (converged_ || !isFinite(point)) return false;
    lastSeconds_ = secondsIntoExercise;
    if (params_.minSweepDeg > 0) offered_.push_back(point);
    countTurns(point);
    // The fit was ready but the limb had not gone round often enough: once it has, any point
    // finishes it. By then the cap is often full, every new position within d of a captured
    // one, so waiting for a captured point could take a minute.
    if (readyButForTurns_ && turns() >= params_.minTurns) {
        converged_ = true;
        seconds_ = secondsIntoExercise;
        return true;
    }
    // Algorithm 2, line 2: only points at least d from every captured point (an outlier
    // holds no place: the point beside it may be the good one).
    for (size_t i = 0; i < points_.size(); ++i)
        if ((i >= outlier_.size() || !outlier_[i]) && glm::distance(points_[i], point) < spacing()) return false;

    const std::optional<SphereFit> before = fit_;
    points_.push_back(point);  // line 3: P' = P ∪ {p}
    lastCapturedSeconds_ = secondsIntoExercise;
    outlier_.push_back(0);
    fit_ = fitPoints();
    if (fit_) centreHistory_.push_back(fit_->centre);
    if (fit_) capDeg_ = capOf(*fit_, &narrower_);
    const int minimum = requiredPoints();
    if (points() < minimum || !fit_) return false;  // line 4
    if (rule_ == StoppingRule::Fitted && capDeg_ >= params_.minCapDeg && acceptable(*fit_) &&
        (!best_ || fit_->centreUncertainty < best_->centreUncertainty)) {
        best_ = fit_;
        bestPoints_ = points();
    }

    const bool done = rule_ == StoppingRule::Paper
                          ? (before && paperConverged(*before, *fit_))
                          : fittedConverged(*fit_);
    readyButForTurns_ = false;
    if (done && acceptable(*fit_)) {
        if (rule_ == StoppingRule::Fitted && turns() < params_.minTurns) {
            readyButForTurns_ = true;
            return false;
        }
        converged_ = true;
        seconds_ = secondsIntoExercise;
    }
    return converged_;
}

// Turns of the limb around the captured cap's axis (from the fit's centre to the points'
// mean direction), from every point offered, captured or not: the azimuth's changes, each
// taken the short way round, added up whatever their sense, so that circles reversed halfway
// count in full. The axis settles within the first turn; until there is a fit there is
// nothing to turn around.
void SphereCapture::countTurns(const Vec3& point) {
    if (!fit_ || points() < 4) return;
    Vec3 mean(0.0);
    for (const Vec3& p : inlierPoints()) mean += p;
    const Vec3 axisVector = mean / static_cast<double>(points()) - fit_->centre;
    const Vec3 toPoint = point - fit_->centre;
    if (glm::length(axisVector) < 1e-9 || glm::length(toPoint) < 1e-9) return;
    const Vec3 axis = glm::normalize(axisVector);
    const Vec3 helper = std::abs(axis.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
    const Vec3 u = glm::normalize(glm::cross(axis, helper)), v = glm::cross(axis, u);
    const Vec3 d = glm::normalize(toPoint);
    if (glm::length(glm::cross(axis, d)) < 0.02) return;  // on the axis: no azimuth
    const double azimuth = std::atan2(glm::dot(d, v), glm::dot(d, u));
    if (haveAzimuth_) {
        double step = azimuth - lastAzimuth_;
        while (step > std::numbers::pi) step -= 2 * std::numbers::pi;
        while (step < -std::numbers::pi) step += 2 * std::numbers::pi;
        turnedRadians_ += std::abs(step);
    }
    lastAzimuth_ = azimuth;
    haveAzimuth_ = true;
}

double SphereCapture::turns() const { return turnedRadians_ / (2 * std::numbers::pi); }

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

double SphereCapture::requiredSweep() const {
    return rule_ == StoppingRule::Fitted && params_.fittedMinSweepDeg >= 0 ? params_.fittedMinSweepDeg : params_.minSweepDeg;
}

bool SphereCapture::usableUnfinished(double bound) const {
    // best_ had the points, an acceptable RMS and the cap: a cap thinner than the rule's lies
    // near a whole line of spheres, where the covariance, linear about the fit, understates the
    // error several times over (an arc forward and back).
    if (rule_ != StoppingRule::Fitted || converged_ || !best_ || !(bound > 0)) return false;
    return best_->centreUncertainty <= bound;
}

bool SphereCapture::acceptable(const SphereFit& fit) const {
    if (params_.maxRms > 0 && !(fit.rms < params_.maxRms)) return false;
    if (requiredSweep() > 0 && sweepDegrees() < requiredSweep()) return false;
    return true;
}

// The cap's spread: the directions from the centre, projected onto the plane tangent to
// their mean, and their scatter there. For a filled cap of half-angle theta each tangent
// direction has variance theta^2/4, so the effective half-angle is 2 sqrt(lambda). The
// narrower of the two tangent directions counts: a thin band (the arm moving only up and
// down, even along a long arc) determines the centre in one direction only.
double SphereCapture::capOf(const SphereFit& fit, Vec3* narrower) const {
    std::vector<Vec3> directions;
    directions.reserve(points_.size());
    Vec3 mean(0.0);
    for (const Vec3& p : inlierPoints()) {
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
    if (narrower) *narrower = e.vectors[1];
    if (params_.capByExtent) {
        std::vector<double> along;
        along.reserve(directions.size());
        for (const Vec3& d : directions) along.push_back(glm::dot(d, e.vectors[1]));
        std::sort(along.begin(), along.end());
        const size_t n = along.size();
        return std::asin(std::clamp(along[n - 2] - along[1], -1.0, 1.0)) * kDegrees;
    }
    const double lambda = std::max(0.0, e.values[1]) / static_cast<double>(directions.size());
    return 2.0 * std::sqrt(lambda) * kDegrees;
}

double SphereCapture::sweepDegrees() const {
    if (!fit_) return 0;
    double widest = 0;
    const std::vector<Vec3> kept = inlierPoints();
    Vec3 mean(0.0);
    for (size_t i = 0; i < kept.size(); ++i) {
        const Vec3 a = glm::normalize(kept[i] - fit_->centre);
        mean += a;
        for (size_t j = i + 1; j < kept.size(); ++j) {
            const Vec3 b = glm::normalize(kept[j] - fit_->centre);
            widest = std::max(widest, std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
        }
    }
    if (offered_.empty() || glm::length(mean) < 1e-9) return widest * kDegrees;
    // The offered points on the sphere (within maxRms of it, or 1.5 cm), as angles about the
    // centre along the captured points' wider tangent direction: the swing's whole range.
    mean = glm::normalize(mean);
    std::vector<Vec3> tangents;
    tangents.reserve(kept.size());
    for (const Vec3& p : kept) {
        const Vec3 d = glm::normalize(p - fit_->centre);
        tangents.push_back(d - glm::dot(d, mean) * mean);
    }
    const Vec3 along = eigenSymmetric(scatterOf(tangents).matrix).vectors[2];
    const double onSphere = params_.maxRms > 0 ? params_.maxRms : 0.015;
    double lowest = INFINITY, highest = -INFINITY;
    for (const Vec3& p : offered_) {
        const Vec3 d = p - fit_->centre;
        if (!(std::abs(glm::length(d) - fit_->radius) < onSphere)) continue;
        const double angle = std::atan2(glm::dot(d, along), glm::dot(d, mean));
        lowest = std::min(lowest, angle);
        highest = std::max(highest, angle);
    }
    if (highest > lowest) widest = std::max(widest, highest - lowest);
    return widest * kDegrees;
}

double SphereCapture::progress() const {
    if (converged_) return 1.0;
    const int minimum = requiredPoints();
    double p = std::min(1.0, points() / static_cast<double>(minimum));
    if (rule_ == StoppingRule::Fitted && params_.minCapDeg > 0)
        p = std::min(p, capDeg_ / params_.minCapDeg);
    if (rule_ == StoppingRule::Fitted && params_.minTurns > 0) p = std::min(p, turns() / params_.minTurns);
    return std::min(p, 0.99);
}

std::string SphereCapture::missing() const {
    if (converged_) return "";
    char text[160];
    const int minimum = requiredPoints();
    // Head rotations that repeat one narrow path add few points 8 mm apart: once half are in,
    // the movement they lack is the more useful thing to say, and it brings new points too.
    if (rule_ == StoppingRule::Fitted && params_.exercise[0] == 'h' && bodyFrame_ && fit_ &&
        2 * points() >= minimum && capDeg_ < params_.minCapDeg)
        return headMovementMissing();
    // A movement that repeats its path gives no point d from the ones it gave: more of it will
    // not bring the rest, a wider one will.
    if (rule_ == StoppingRule::Fitted && points() < minimum && !points_.empty() &&
        lastSeconds_ - lastCapturedSeconds_ > kStalledSeconds) {
        std::snprintf(text, sizeof text, "%s: %d of %d points, none new for %.0f s", widerAsk(), points(), minimum,
                      std::floor(lastSeconds_ - lastCapturedSeconds_));
        return text;
    }
    if (points() < minimum) {
        std::snprintf(text, sizeof text, "keep going: %d of %d points", points(), minimum);
        return text;
    }
    if (rule_ == StoppingRule::Fitted && capDeg_ < params_.minCapDeg) {
        if (params_.exercise[0] == 'h' && bodyFrame_) return headMovementMissing();
        std::snprintf(text, sizeof text, "%s: the movement covers %.0f of %.0f degrees",
                      params_.exercise[0] == 'h'   ? "turn the head wider"
                      : params_.exercise[0] == 'l' ? "swing the leg further out to the side"
                                                   : "circle wider",
                      std::floor(capDeg_), params_.minCapDeg);  // floored: never "6 of 6" while short of 6
        return text;
    }
    if (rule_ == StoppingRule::Fitted && turns() < params_.minTurns) {
        std::snprintf(text, sizeof text, "keep circling: %.1f of %.0f circles", turns(), params_.minTurns);
        return text;
    }
    if (fit_ && params_.maxRms > 0 && !(fit_->rms < params_.maxRms))
        return "keep the leg straight: the points do not lie on a sphere";
    if (requiredSweep() > 0 && sweepDegrees() < requiredSweep()) {
        std::snprintf(text, sizeof text, "swing the leg further: it swept %.0f of %.0f degrees",
                      std::floor(sweepDegrees()), requiredSweep());
        return text;
    }
    if (rule_ == StoppingRule::Fitted && fit_) {
        // What the fit cannot yet tell: the centre's standard error. A wider movement is what
        // lowers it fastest (the error along the limb falls with the cap's width, and more of
        // the same only slowly), so that is what the user is asked for.
        const double error = fit_->centreStdError, bound = params_.maxCentreStdError;
        if (!(error <= bound)) {
            std::snprintf(text, sizeof text, "%s: the centre is known to %.1f of %.1f mm", widerAsk(), error * 1000,
                          bound * 1000);
            return text;
        }
    }
    return "keep going: the centre is still moving";
}

const char* SphereCapture::widerAsk() const {
    return params_.exercise[0] == 'h' ? "turn the head further" : params_.exercise[0] == 'l' ? "swing the leg further"
                                                                                             : "circle wider";
}

// Head rotations whose cap is narrow in one direction lack one kind of movement, and turning
// further the same way never widens it: shaking (a turn about the vertical) and tilting (about
// the forward axis) both move the headset sideways, so a person who only shakes and tilts has
// a cap narrow up and down, however far they turn, and is asked to nod more (one who does not
// nod at all, to nod); one who only nods is asked to turn more from side to side. The narrower
// direction lies in the plane tangent to the cap; nearer the body's side axis than 45 degrees
// it is sideways.
std::string SphereCapture::headMovementMissing() const {
    const Vec3 side = glm::normalize(glm::cross(forward_, up_));
    const bool narrowSideways = std::abs(glm::dot(narrower_, side)) >= std::sqrt(0.5);
    char text[160];
    std::snprintf(text, sizeof text, "%s: the movement covers %.0f of %.0f degrees %s",
                  narrowSideways ? "turn the head more from side to side" : "nod the head more", std::floor(capDeg_),
                  params_.minCapDeg, narrowSideways ? "sideways" : "up and down");
    return text;
}

}  // namespace fa
