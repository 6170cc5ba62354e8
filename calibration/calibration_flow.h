#pragma once
// The calibration flow of session-flow.md, one frame at a time, so a live session and
// `calibrate` on its recording run the same code and reach the same profile. It advances on
// what the devices do and on `skip` events, never on the clock.
#include <array>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "body_symmetry.h"
#include "head_centre.h"
#include "jump_filter.h"
#include "profile.h"
#include "recording.h"
#include "root_window.h"
#include "sphere_capture.h"
#include "tracker_identification.h"
#include "trigger_press.h"

namespace fa {

enum class CalibrationStep { TPose, ArmCircles, HeadRotations, LegSwings, WalkIn, Done };

// "1, T-pose identification", "2a, arm circles", ... as messages name them.
const char* calibrationStepLabel(CalibrationStep step);

// Whether an avatar stood at the walk-in spot when the trigger was pressed. A headless live
// session shows none (its spot is the format's default), so the spot and the distance from the
// avatar's joints to the user mean nothing there and are not said; the offsets do not depend
// on them.
enum class WalkinSpotShown { Yes, No };

struct CalibrationOptions {
    StoppingRule stopping = StoppingRule::Fitted;
    WalkinSpotShown spotShown = WalkinSpotShown::Yes;  // only what the walk-in's line says
    // Each exercise's capture: the defaults are the tuned ones (sphere_capture.h); the tuning
    // command (tests/bench/cohort_tuning.cpp) tries others.
    CaptureParams shoulders = shoulderCaptureParams();
    CaptureParams neck = neckCaptureParams();
    CaptureParams hips = hipCaptureParams();
};

using CalibrationLog = std::function<void(const std::string&)>;

// The fitted rule's body sway at `height` (stage metres) for the arm circles: the displacement
// since step 1's T-pose (root0, hmd0) of the body there, interpolated with height between the
// root tracker and the default neck pivot the HMD carries (CalibrationFlow::swayAt).
Vec3 swayAtHeight(const Pose& root0, const Pose& hmd0, const Pose& root, const Pose& hmd, double height);

class CalibrationFlow {
public:
    // The leg swings' root frame is averaged over this much either side of each foot sample
    // (root_window.h); chosen on the second family's tuning half.
    static constexpr double kRootHalfWindowSeconds = 0.05;
    CalibrationFlow(std::vector<RecordedDevice> devices, Vec3 wristOffset, CalibrationOptions options,
                    CalibrationLog log = {});

    void addFrame(const Frame& frame);
    // `skip 2b|2c` ends that step with its defaults (or the step, when it comes, at once);
    // `walkin_spot` moves the walk-in avatar; `pause [WHY]` ... `resume`: a device dropped out
    // and the session waited for it: the frames between do not count, the steps' seconds leave
    // the pause out, and a controller's first row after it is not a press. Unknown events are
    // ignored.
    void addEvent(const RecordingEvent& event);
    bool paused() const { return paused_; }

    // Redo one step of an earlier calibration (session --redo), before the first frame. For
    // 1, 2a, 2b or 2c the flow runs step 1 (a new T-pose) and then only that exercise; the
    // other measurements come from `previous`, its joint centres carried from its T-pose to the
    // new one in the frames of the devices that moved with them (shoulders and hips the root
    // tracker's, the neck the HMD's), and the measurements are recomputed. For WalkIn it waits
    // for the walk-in press alone, with `previous`'s roles. Throws InputError when `previous`
    // lacks what that needs (no T-pose record, a role's device not among the devices), or for
    // a step without an exercise.
    void redo(const Profile& previous, CalibrationStep step);
    void setWalkinSpot(const WalkinSpot& spot) { walkinSpot_ = spot; }

    CalibrationStep step() const { return step_; }
    bool done() const { return step_ == CalibrationStep::Done; }
    // Where the flow stands, for progress displays and the "recording ended during" error.
    std::string status() const;

    // After step 2: the profile with roles, measurements, joints, head centre, hips, fits,
    // and after step 4 the walk-in. Throws std::logic_error before step 2 has ended.
    const Profile& profile() const;

    // For displays (the point clouds of Fig. 5) and tests.
    const SphereCapture& shoulderCapture(bool left) const { return left ? leftShoulder_ : rightShoulder_; }
    const SphereCapture& neckCapture() const { return neck_; }
    const SphereCapture& hipCapture(bool left) const { return left ? leftHip_ : rightHip_; }
    const std::optional<TrackerIdentification>& identification() const { return identification_; }
    double tposeTime() const { return tposeTime_; }

private:
    struct LatestPose {
        Pose pose;
        double time = -1e300;  // never seen
    };
    // A device's tracking jumps (jump_filter.h): the filter, and what this step has seen.
    struct DeviceJumps {
        JumpFilter filter;
        bool now = false;            // the latest sample was a jump
        double nowSize = 0;          // ...this far from where the device was going, metres
        int inStep = 0;              // jumps that began since the step started
        double largestInStep = 0;    // metres
        bool wasInJump = false;
    };
    Frame withoutJumps(const Frame& frame);
    std::string jumpsInStep(std::initializer_list<BodyPart> parts) const;
    std::string pressJumps(double time) const;
    FitSummary summary(const SphereCapture& capture, FitName name) const;
    static std::string fitQuality(const SphereCapture& capture);
    static std::string fitQuality(const SphereFit& fit, int outliers);
    int jumpCount(std::initializer_list<BodyPart> parts) const;

    void tryTPose(double time);
    void armCircles(const Frame& frame);
    void headRotations(const Frame& frame);
    void legSwings(const Frame& frame);
    void offerFoot(BodyPart foot, const Vec3& inRoot, double time);
    bool footStanding(BodyPart foot, double time, const Vec3& position);
    // The root tracker has travelled over the floor lately (a walk), legSwings.
    bool walking(double time, const Vec3& rootPosition);
    bool movedOnToLegSwings(const Frame& frame);
    bool movedOnFromArmCircles(const Frame& frame);
    Vec3 mirroredHip(const Vec3& hipInRoot) const;
    bool hipFromUnfinished(int side, bool otherConverged);
    // The neck fitted with the default as a prior, or nothing (then the default stands).
    std::optional<Vec3> neckFromTooLittle();
    // What 2b's end leaves the neck and the head centre, in words (the neck from too little or
    // the defaults).
    const char* neckLeftTo() const;
    static constexpr int kNeckPriorPoints = 20;  // head rotation points for neckFromTooLittle
    bool neckPriorPossible() const {
        return options_.stopping == StoppingRule::Fitted && neck_.points() >= kNeckPriorPoints;
    }
    void tryWalkIn(double time);
    void enter(CalibrationStep step, double time);
    void finishStep2(double time);
    void hipsFromLegSwings(Profile& p);
    void carryPrevious(Profile& p);
    const DeviceSample* sampleOf(const Frame& frame, BodyPart part) const;
    Vec3 swayAt(const Frame& frame, double height, bool useHmd, bool& out_present) const;
    void say(const std::string& message) const;
    void balanceShoulders(Profile& p, double& armLeft, double& armRight) const;
    std::optional<HipBalance> balanceHipsInRoot(HipsInRoot& hips, const SphereFit& leftFit,
                                                const SphereFit& rightFit) const;

    std::vector<RecordedDevice> devices_;
    Vec3 wristOffset_;
    CalibrationOptions options_;
    CalibrationLog log_;
    TriggerPressDetector presses_;
    std::vector<LatestPose> latest_;       // the latest pose that was not a jump
    std::vector<DeviceJumps> jumps_;
    std::array<int, kFitCount> fitJumps_{};
    std::array<std::deque<std::pair<double, Vec3>>, 2> footRecent_;
    std::array<std::deque<std::pair<double, Vec3>>, 2> handRecent_;  // wrist points (2a moved on)
    std::deque<std::pair<double, Vec3>> rootRecent_;
    RootWindow rootWindow_{kRootHalfWindowSeconds};  // the leg swings' root frame (fitted rule)
    std::array<std::string, 2> shoulderUnfinished_;  // 2a ended before this shoulder converged: what it lacked  // the root tracker's recent positions (walking)
    std::array<std::string, 2> hipUnfinished_;  // 2c ended before this hip converged, its fit taken: what it lacked
    std::array<double, 2> footOffSince_{-1, -1};  // when each foot last left the floor (2b), -1: standing
    bool movedOn_ = false;  // 2b ended by the leg swings (movedOnToLegSwings)
    WalkinSpot walkinSpot_;

    CalibrationStep step_ = CalibrationStep::TPose;
    double stepStart_ = 0;
    std::string lastRefusal_;
    bool skip2b_ = false, skip2c_ = false;

    std::optional<TrackerIdentification> identification_;
    double tposeTime_ = 0;
    PerBodyPart<Pose> tpose_;
    SphereCapture leftShoulder_, rightShoulder_, neck_, leftHip_, rightHip_;
    HeadCentreGrid headGrid_;
    bool neckSkipped_ = false;
    bool paused_ = false;
    double pausedSince_ = 0;
    std::optional<CalibrationStep> redo_;
    Profile previous_;
    Profile profile_;
    bool haveProfile_ = false;
};

// Runs the flow over a whole recording; events apply after every frame whose time is at most
// their own. Throws InputError when the recording ends before the flow does
// ("recording ended during 2b, head rotations: 41 of 60 points").
Profile calibrateRecording(const Recording& recording, CalibrationOptions options, CalibrationLog log = {});

// The same, also telling when each step ended: the time of the frame (or event) after which
// the flow had moved past it; a step that never ran (2c skipped) ends when the one before it.
using StepEndLog = std::function<void(CalibrationStep ended, double time)>;
Profile calibrateRecording(const Recording& recording, CalibrationOptions options, CalibrationLog log,
                           StepEndLog stepEnds);
// The same, handing over the flow itself at each step's end, for what only the flow holds
// (the captured point clouds of Fig. 5, for the session's pictures).
using StepEndView = std::function<void(CalibrationStep ended, double time, const CalibrationFlow& flow)>;
Profile calibrateRecording(const Recording& recording, CalibrationOptions options, CalibrationLog log,
                           StepEndView stepEnds);

}  // namespace fa
