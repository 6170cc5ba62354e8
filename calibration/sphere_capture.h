#pragma once
// Algorithm 2: incremental capture of a limb end's positions until the sphere's centre is
// known, for the shoulders (arm circles), the neck (head rotations) and the hips (leg swings).
#include <optional>
#include <string>
#include <vector>

#include "outlier_rule.h"
#include "shoulder_fit.h"
#include "sphere_fit.h"

namespace fa {

enum class StoppingRule {
    // Algorithm 2 as published: n points at least d apart, then finish as soon as adding a
    // point moves the centre less than tau. It can finish while the points still cover a
    // small cap, and the centre is then biased by centimetres.
    Paper,
    // Ours: the same capture, but finish only when the fit itself says the centre is well
    // determined: the cap is wide in both directions, the centre's standard error is small,
    // and the centre has stopped moving over the last points.
    Fitted,
};

const char* stoppingRuleName(StoppingRule rule);  // "paper", "fitted"

struct CaptureParams {
    const char* exercise = "";  // for messages: "arm circles"
    int n = 70;                 // minimum points
    double d = 0.05;            // minimum spacing between captured points, metres
    double tau = 0.02;          // Algorithm 2's convergence threshold, metres
    // The fitted rule's criteria. It may finish with fewer than n points: a child's head
    // sweeps a smaller sphere, with room for fewer points d apart.
    int fittedMinPoints = 70;
    double minCapDeg = 25;          // effective half-angle of the captured cap, both ways
    double maxCentreStdError = 0.003;  // metres
    int stableOver = 10;            // points over which the centre must hold still...
    double stableWithin = 0.004;    // ...within this many metres
    // Extra acceptance of a fit whatever the rule (leg swings, session-flow.md): a fit
    // counts only below this RMS and when the limb swept at least this angle. 0 disables.
    double maxRms = 0;
    double minSweepDeg = 0;
    // The fitted rule finishes no sooner than this many seconds into the exercise. Arm
    // circles start small and grow, and the girdle rises with them: a fit of only the first
    // few circles can pass every test above while its centre still sits a centimetre inward
    // (README, "Accuracy"). 0 disables.
    double minSeconds = 0;
    // The fitted rule's bound on the centre's uncertainty allowing for residuals correlated
    // along the path (SphereFit::centreUncertainty): what the body does that the model does
    // not is a bias, which more points of the same movement do not average away. 0 disables.
    double maxCentreUncertainty = 0;  // metres
    // The fitted rule leaves out the points its residuals call outliers.
    OutlierRule outliers;
};

// Algorithm 2's parameters for each exercise (§3.2.1, §3.2.2, session-flow.md).
CaptureParams shoulderCaptureParams();
CaptureParams neckCaptureParams();
CaptureParams hipCaptureParams();

class SphereCapture {
public:
    SphereCapture(CaptureParams params, StoppingRule rule);

    // Fit the shoulder-girdle model of shoulder_fit.h instead of a plain sphere (the arms,
    // with the fitted rule), in the user's frame from step 1.
    void useShoulderGirdle(const Vec3& up, const Vec3& forward);

    // Offers one limb-end position, seconds after the exercise started. Returns true when
    // this point completed the capture. Points after convergence are ignored.
    bool offer(const Vec3& point, double secondsIntoExercise);

    const CaptureParams& params() const { return params_; }
    bool converged() const { return converged_; }
    // The points in the fit: captured and not outliers.
    int points() const;
    // Captured points the fit leaves out (fitted rule, outlier_rule.h).
    int outliers() const { return points_.empty() ? 0 : static_cast<int>(points_.size()) - points(); }
    // The points the rule needs before it looks at the fit: n, or fittedMinPoints.
    int requiredPoints() const { return rule_ == StoppingRule::Paper ? params_.n : params_.fittedMinPoints; }
    // Every captured point, outliers too; outlierFlags()[i] says which.
    const std::vector<Vec3>& capturedPoints() const { return points_; }
    const std::vector<char>& outlierFlags() const { return outlier_; }
    // The latest fit (empty before 4 points); after convergence, the final one.
    const std::optional<SphereFit>& fit() const { return fit_; }
    double secondsToConverge() const { return seconds_; }
    // 0..1, for a progress bar.
    double progress() const;
    // What the user still has to do, in words ("circle wider"); empty once converged.
    std::string missing() const;
    // Effective half-angle of the captured cap in its narrower direction, degrees.
    double capDegrees() const { return capDeg_; }
    double sweepDegrees() const;
    // Seconds into the exercise of the latest point offered (captured or not).
    double secondsOffered() const { return lastSeconds_; }

private:
    bool paperConverged(const SphereFit& before, const SphereFit& after) const;
    bool fittedConverged(const SphereFit& after);
    bool acceptable(const SphereFit& fit) const;
    double capOf(const SphereFit& fit) const;

    // Outliers are looked for once a fit has this many points: fewer give no residual scale.
    static constexpr int kRobustFrom = 12;
    std::optional<SphereFit> fitOnce(std::span<const Vec3> points, ShoulderFit& out_girdle) const;
    std::optional<SphereFit> fitPoints();
    std::vector<Vec3> inlierPoints() const;

    CaptureParams params_;
    StoppingRule rule_;
    bool girdle_ = false;
    Vec3 up_{0, 1, 0}, forward_{0, 0, -1};
    std::vector<Vec3> points_;
    std::vector<char> outlier_;  // parallel to points_
    std::optional<SphereFit> fit_;
    std::vector<Vec3> centreHistory_;  // centre after each accepted point (fitted rule)
    bool converged_ = false;
    bool readyButForTime_ = false;  // the fitted rule passed at the last captured point, but before minSeconds
    double seconds_ = 0;
    double lastSeconds_ = 0;
    double capDeg_ = 0;
};

}  // namespace fa
