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
    // The fitted rule's spacing of captured points (0: d). Its rule looks at the fit, not at
    // a count, so points closer than Algorithm 2's d only help: a small cone of circles lies
    // on one track, where points d apart run out.
    double fittedD = 0;  // metres
    double minCapDeg = 25;          // effective half-angle of the captured cap, both ways
    // How the cap's narrower direction is measured. false: twice its RMS angle (a filled cap
    // of half-angle theta counts theta), for movements that fill a cap (circles). true: the
    // angle it spans there, end to end, leaving out the one point furthest at each end, for
    // movements made of arcs (leg swings: a long arc forward and back and a short one out to
    // the side, whose few points the RMS hardly sees though they fix the centre).
    bool capByExtent = false;
    double maxCentreStdError = 0.003;  // metres
    int stableOver = 10;            // points over which the centre must hold still...
    double stableWithin = 0.004;    // ...within this many metres
    // Extra acceptance of a fit whatever the rule (leg swings, session-flow.md): a fit
    // counts only below this RMS and when the limb swept at least this angle. 0 disables.
    double maxRms = 0;
    double minSweepDeg = 0;
    // The fitted rule's sweep instead of minSweepDeg (negative: minSweepDeg), where its own
    // tests of the centre say more than a sweep angle does (the leg swings).
    double fittedMinSweepDeg = -1;
    // The fitted rule finishes no sooner than the limb has gone this many times round the
    // cap's axis (arm circles): the first circle is the arm easing in from the T-pose, and a
    // cap one circle wide can pass every test of the fit with its centre a centimetre off.
    // Counted in circles, not seconds, so that it holds at any pace. 0 disables.
    double minTurns = 0;
    // The fitted rule's use of a fit its exercise ended before it converged (the leg swings: a
    // recording's press, a skip) instead of its fallback (the hips: L_leg): taken where the
    // centre's uncertainty with the residuals' correlation (SphereFit::centreUncertainty) is
    // at most this, the fit having the points the rule needs and an acceptable RMS. 0: never.
    double unfinishedMaxUncertainty = 0;  // metres
    // The fitted rule leaves out the points its residuals call outliers.
    OutlierRule outliers{};
};

// What stands in for a hip whose leg swings ended before its fit converged, and how far each
// is off: with neither hip, the paper's L_leg, which leaves the avatar's hip joints kLLegHipError
// from the person's at the walk-in (median; the root tracker sits centimetres above and behind
// the hips); beside a converged hip, that one mirrored across the body's middle,
// kMirroredHipError. An unfinished fit's centre is off by at most kHipErrorPerUncertainty times
// its uncertainty with the residuals' correlation, for fits known to a few centimetres. All
// three measured on the second family's tuning half (calibration/README.md, "A hip from the fit
// as it stands"); an unfinished fit is taken where that bound beats the fallback's error.
constexpr double kLLegHipError = 0.045;       // metres
constexpr double kMirroredHipError = 0.0075;  // metres
constexpr double kHipErrorPerUncertainty = 5.0;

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
    // The user's frame from step 1 without the girdle (the head rotations): what the capture
    // asks for can then name the movement the cap lacks (`nod the head more`).
    void useBodyFrame(const Vec3& up, const Vec3& forward);

    // Offers one limb-end position, seconds after the exercise started. Returns true when
    // this point completed the capture. Points after convergence are ignored.
    bool offer(const Vec3& point, double secondsIntoExercise);

    const CaptureParams& params() const { return params_; }
    bool converged() const { return converged_; }
    // Not converged, but its fit as it stands may stand in for the fallback once the exercise
    // has ended (CaptureParams::unfinishedMaxUncertainty): the fitted rule, the points the rule
    // needs, an acceptable RMS, the cap the rule needs, and the centre's uncertainty under the bound.
    // `bound` (metres) in place of unfinishedMaxUncertainty where the fallback is another
    // (a hip beside a converged one: the mirror).
    bool usableUnfinished() const { return usableUnfinished(params_.unfinishedMaxUncertainty); }
    bool usableUnfinished(double bound) const;
    // The fit the capture would stand on unfinished: of the fits so far that had the points and
    // the cap the rule needs and an acceptable RMS, the one whose centre was known best (its
    // uncertainty with the residuals' correlation). A capture left running after its limb's own
    // movement (a hip while the other leg swings, the walk) gathers points off its sphere, and
    // its latest fit is then worse than one it had. Empty before such a fit.
    const std::optional<SphereFit>& unfinishedFit() const { return best_; }
    int unfinishedPoints() const { return bestPoints_; }
    // The points in the fit: captured and not outliers.
    int points() const;
    // Captured points the fit leaves out (fitted rule, outlier_rule.h).
    int outliers() const { return points_.empty() ? 0 : static_cast<int>(points_.size()) - points(); }
    // The points the rule needs before it looks at the fit: n, or fittedMinPoints.
    int requiredPoints() const { return rule_ == StoppingRule::Paper ? params_.n : params_.fittedMinPoints; }
    // The spacing of captured points this rule uses, metres.
    double spacing() const { return rule_ == StoppingRule::Fitted && params_.fittedD > 0 ? params_.fittedD : params_.d; }
    // Every captured point, outliers too; outlierFlags()[i] says which.
    const std::vector<Vec3>& capturedPoints() const { return points_; }
    const std::vector<char>& outlierFlags() const { return outlier_; }
    // The latest fit (empty before 4 points); after convergence, the final one.
    const std::optional<SphereFit>& fit() const { return fit_; }
    double secondsToConverge() const { return seconds_; }
    // 0..1, for a progress bar.
    double progress() const;
    // The captured points the fit keeps (outliers left out), in the order they came.
    std::vector<Vec3> inlierPoints() const;
    // What the user still has to do, in words ("circle wider"); empty once converged.
    std::string missing() const;
    // Effective half-angle of the captured cap in its narrower direction, degrees.
    double capDegrees() const { return capDeg_; }
    double sweepDegrees() const;
    // The sweep this rule requires, degrees (0: none).
    double requiredSweep() const;
    // Times the limb has gone round the captured cap's axis so far (every point offered).
    double turns() const;
    // Seconds into the exercise of the latest point offered (captured or not).
    double secondsOffered() const { return lastSeconds_; }

private:
    bool paperConverged(const SphereFit& before, const SphereFit& after) const;
    void countTurns(const Vec3& point);
    bool fittedConverged(const SphereFit& after);
    bool acceptable(const SphereFit& fit) const;
    double capOf(const SphereFit& fit, Vec3* narrower = nullptr) const;
    // The head rotations' cap too narrow: which movement would widen it, in words.
    std::string headMovementMissing() const;
    // A wider movement of this exercise, asked for: "turn the head further", "circle wider".
    const char* widerAsk() const;

    // Outliers are looked for once a fit has this many points: fewer give no residual scale.
    static constexpr int kRobustFrom = 12;
    std::optional<SphereFit> fitOnce(std::span<const Vec3> points, ShoulderFit& out_girdle) const;
    std::optional<SphereFit> fitPoints();

    CaptureParams params_;
    StoppingRule rule_;
    bool girdle_ = false;
    bool bodyFrame_ = false;  // up_ and forward_ are the user's (useBodyFrame, useShoulderGirdle)
    Vec3 up_{0, 1, 0}, forward_{0, 0, -1};
    std::vector<Vec3> points_;
    std::vector<char> outlier_;  // parallel to points_
    std::optional<SphereFit> fit_;
    std::optional<SphereFit> best_;  // unfinishedFit()
    int bestPoints_ = 0;
    std::vector<Vec3> centreHistory_;  // centre after each accepted point (fitted rule)
    bool converged_ = false;
    bool readyButForTurns_ = false;  // the fitted rule passed at the last captured point, but before minTurns
    double seconds_ = 0;
    double lastSeconds_ = 0;
    double lastCapturedSeconds_ = 0;  // seconds into the exercise of the latest captured point
    // Offered points and none captured for this long: the movement repeats its path
    // (missing() asks for a wider one).
    static constexpr double kStalledSeconds = 3.0;
    // Every point offered, captured or not, where a sweep is required (minSweepDeg): a swing's
    // turning points are seldom captured (a point within d of a captured one is not), and
    // the captured points alone under-read a 40 degree swing by a degree or two.
    std::vector<Vec3> offered_;
    double capDeg_ = 0;
    Vec3 narrower_{0.0};  // the cap's narrower tangent direction at capDeg_'s fit (unit)
    double turnedRadians_ = 0, lastAzimuth_ = 0;
    bool haveAzimuth_ = false;
};

}  // namespace fa
