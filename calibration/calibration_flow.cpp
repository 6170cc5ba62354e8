#include "calibration_flow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "error.h"
#include "measurements.h"
#include "profile_adjustment.h"
#include "recording_playback.h"
#include "text.h"

namespace fa {
namespace {

// A device must have reported within this long before a press for its pose to count
// (session-flow.md, step 1).
constexpr double kFreshSeconds = 1.0;
}  // namespace

const char* calibrationStepLabel(CalibrationStep step) {
    switch (step) {
        case CalibrationStep::TPose: return "1, T-pose identification";
        case CalibrationStep::ArmCircles: return "2a, arm circles";
        case CalibrationStep::HeadRotations: return "2b, head rotations";
        case CalibrationStep::LegSwings: return "2c, leg swings";
        case CalibrationStep::WalkIn: return "4, walk-in";
        case CalibrationStep::Done: return "done";
    }
    return "?";
}

CalibrationFlow::CalibrationFlow(std::vector<RecordedDevice> devices, Vec3 wristOffset,
                                 CalibrationOptions options, CalibrationLog log)
    : devices_(std::move(devices)),
      wristOffset_(wristOffset),
      options_(options),
      log_(std::move(log)),
      presses_(static_cast<int>(devices_.size())),
      latest_(devices_.size()),
      jumps_(devices_.size()),
      leftShoulder_(options.shoulders, options.stopping),
      rightShoulder_(options.shoulders, options.stopping),
      neck_(options.neck, options.stopping),
      leftHip_(options.hips, options.stopping),
      rightHip_(options.hips, options.stopping),
      // The published grid's cells only where its pick is used (--stopping paper).
      headGrid_(options.stopping == StoppingRule::Paper) {}

void CalibrationFlow::say(const std::string& message) const {
    if (log_) log_(message);
}

const DeviceSample* CalibrationFlow::sampleOf(const Frame& frame, BodyPart part) const {
    const int device = identification_->device[index(part)];
    for (const DeviceSample& s : frame.samples)
        if (s.device == device) return &s;
    return nullptr;
}

void CalibrationFlow::addFrame(const Frame& frame) {
    if (paused_) return;
    for (const DeviceSample& s : frame.samples) {
        if (s.device < 0 || s.device >= static_cast<int>(latest_.size())) continue;
        DeviceJumps& j = jumps_[s.device];
        j.now = j.filter.isJump(s.pose.position, frame.time);
        if (j.now) {
            j.nowSize = glm::distance(s.pose.position, latest_[s.device].pose.position);
            if (!j.wasInJump) ++j.inStep;
            j.largestInStep = std::max(j.largestInStep, j.nowSize);
        } else {
            latest_[s.device] = {s.pose, frame.time};
        }
        j.wasInJump = j.now;
    }
    const bool pressed = presses_.pressedAt(frame, devices_);
    const Frame kept = withoutJumps(frame);
    switch (step_) {
        case CalibrationStep::TPose:
            if (pressed) tryTPose(frame.time);
            break;
        case CalibrationStep::ArmCircles: armCircles(kept); break;
        case CalibrationStep::HeadRotations: headRotations(kept); break;
        case CalibrationStep::LegSwings:
            if (pressed) {
                const bool one = leftHip_.converged() != rightHip_.converged() && options_.stopping == StoppingRule::Fitted;
                say(formatText("step 2c, leg swings: ended by a trigger press at %.2f s, %s (%s)", frame.time,
                               one ? "with one hip joint converged" : "without hip joints converged",
                               status().substr(std::string(calibrationStepLabel(step_)).size() + 2).c_str()));
                finishStep2(frame.time);
                tryWalkIn(frame.time);
            } else {
                legSwings(kept);
            }
            break;
        case CalibrationStep::WalkIn:
            if (pressed) tryWalkIn(frame.time);
            break;
        case CalibrationStep::Done: break;
    }
}

void CalibrationFlow::addEvent(const RecordingEvent& event) {
    if (event.name == "walkin_spot") {
        double x, z, yaw;
        if (std::sscanf(event.args.c_str(), "%lf,%lf,%lf", &x, &z, &yaw) == 3) walkinSpot_ = {x, z, yaw};
        return;
    }
    if (event.name == "pause" && !paused_) {
        paused_ = true;
        pausedSince_ = event.time;
        say(formatText("%s: paused at %.2f s%s%s", calibrationStepLabel(step_), event.time, event.args.empty() ? "" : ": ",
                       event.args.c_str()));
        return;
    }
    if (event.name == "resume" && paused_) {
        paused_ = false;
        stepStart_ += event.time - pausedSince_;  // the exercise's seconds leave the pause out
        presses_ = TriggerPressDetector(static_cast<int>(devices_.size()));
        // The devices moved while the session waited: no motion to predict a jump from.
        for (DeviceJumps& j : jumps_) {
            j.filter = JumpFilter();
            j.now = j.wasInJump = false;
        }
        say(formatText("%s: resumed at %.2f s after %.1f s", calibrationStepLabel(step_), event.time,
                       event.time - pausedSince_));
        return;
    }
    if (event.name != "skip") return;
    if (event.args == "2b") {
        skip2b_ = true;
        if (step_ == CalibrationStep::HeadRotations) enter(CalibrationStep::LegSwings, event.time);
    } else if (event.args == "2c") {
        skip2c_ = true;
        if (step_ == CalibrationStep::LegSwings) finishStep2(event.time);
    }
}

void CalibrationFlow::redo(const Profile& previous, CalibrationStep step) {
    if (step == CalibrationStep::Done) throw InputError("--redo: 'done' is not a step");
    // The steps not redone keep what calibration measured, not a fine adjustment made since
    // (profile_adjustment.h): the redone profile is a measured one.
    previous_ = measuredProfile(previous);
    if (step == CalibrationStep::WalkIn) {
        TrackerIdentification id;
        for (int part = 0; part < kBodyPartCount; ++part) {
            int found = -1;
            for (size_t d = 0; d < devices_.size(); ++d)
                if (devices_[d].id == previous.roles[part]) found = static_cast<int>(d);
            if (found < 0)
                throw InputError(formatText("profile: roles.%s: device '%s' is not among this session's devices",
                                            bodyPartName(static_cast<BodyPart>(part)), previous.roles[part].c_str()));
            id.device[part] = found;
        }
        identification_ = id;
        if (previous.tpose) {
            tposeTime_ = previous.tpose->time;
            tpose_ = previous.tpose->devices;
        }
        profile_ = previous_;  // as measured: an adjustment is made again after the redo (carryAdjustment)
        profile_.walkin.reset();
        profile_.offsets.reset();
        haveProfile_ = true;
        redo_ = step;
        step_ = CalibrationStep::WalkIn;
        return;
    }
    if (!previous.tpose)
        throw InputError(formatText("profile: tpose: missing (a profile from an older version); redoing step %s needs "
                                    "it to carry the other measurements: calibrate again without --redo",
                                    calibrationStepLabel(step)));
    redo_ = step;
}

// The measurements of the steps not redone, from the previous profile: joint centres carried
// from its T-pose to this one as jointsAtWalkin carries them (walkin_offsets.h).
void CalibrationFlow::carryPrevious(Profile& p) {
    const Profile& old = previous_;
    const PerBodyPart<Pose>& then = old.tpose->devices;
    auto byRoot = [&](const Vec3& x) {
        return transformPoint(tpose_[index(BodyPart::Root)], inverseTransformPoint(then[index(BodyPart::Root)], x));
    };
    auto byHmd = [&](const Vec3& x) {
        return transformPoint(tpose_[index(BodyPart::Head)], inverseTransformPoint(then[index(BodyPart::Head)], x));
    };
    p.joints.leftShoulder = byRoot(old.joints.leftShoulder);
    p.joints.rightShoulder = byRoot(old.joints.rightShoulder);
    p.joints.neck = byHmd(old.joints.neck);
    p.headCenter = old.headCenter;
    p.hips = old.hips;
    p.joints.leftHip = p.joints.rightHip = std::nullopt;
    if (old.hips) {
        p.joints.leftHip = transformPoint(tpose_[index(BodyPart::Root)], old.hips->leftInRoot);
        p.joints.rightHip = transformPoint(tpose_[index(BodyPart::Root)], old.hips->rightInRoot);
    }
    p.fit = old.fit;
}

void CalibrationFlow::enter(CalibrationStep step, double time) {
    // Redoing one exercise: the others are passed over, keeping what the profile had.
    if (redo_ && step != *redo_) {
        step_ = step;
        if (step == CalibrationStep::ArmCircles) return enter(CalibrationStep::HeadRotations, time);
        if (step == CalibrationStep::HeadRotations) return enter(CalibrationStep::LegSwings, time);
        if (step == CalibrationStep::LegSwings) return finishStep2(time);
    }
    if (step_ == CalibrationStep::HeadRotations && step != CalibrationStep::HeadRotations && !neck_.converged() &&
        (!redo_ || *redo_ == CalibrationStep::HeadRotations)) {
        neckSkipped_ = true;
        if (!movedOn_)
            say(formatText("step 2b, head rotations: skipped at %.2f s; %s", time, neckLeftTo()));
    }
    step_ = step;
    stepStart_ = time;
    lastRefusal_.clear();
    rootWindow_.clear();
    for (DeviceJumps& j : jumps_) {
        j.inStep = 0;
        j.largestInStep = 0;
    }
    if (step == CalibrationStep::HeadRotations && skip2b_) return enter(CalibrationStep::LegSwings, time);
    if (step == CalibrationStep::LegSwings && skip2c_) {
        say(formatText("step 2c, leg swings: skipped at %.2f s; legs use L_leg", time));
        return finishStep2(time);
    }
}

void CalibrationFlow::tryTPose(double time) {
    std::vector<DeviceInTPose> devices;
    for (size_t i = 0; i < devices_.size(); ++i) {
        if (time - latest_[i].time > kFreshSeconds) {
            lastRefusal_ = formatText("device '%s' not seen in the last second", devices_[i].id.c_str());
            say(formatText("step 1, T-pose: press at %.2f s refused: %s", time, lastRefusal_.c_str()));
            return;
        }
        devices.push_back({static_cast<int>(i), devices_[i].kind, latest_[i].pose});
    }
    try {
        identification_ = identifyTrackers(devices);
    } catch (const InputError& e) {
        lastRefusal_ = e.what();
        say(formatText("step 1, T-pose: press at %.2f s refused: %s", time, e.what()));
        return;
    }
    tposeTime_ = time;
    for (int p = 0; p < kBodyPartCount; ++p) tpose_[p] = latest_[identification_->device[p]].pose;
    std::string roles;
    for (int p = 0; p < kBodyPartCount; ++p)
        roles += formatText("%s%s %s", p ? ", " : "", bodyPartName(static_cast<BodyPart>(p)),
                        devices_[identification_->device[p]].id.c_str());
    say(formatText("step 1, T-pose identification at %.2f s: %s%s", time, roles.c_str(), pressJumps(time).c_str()));
    if (options_.stopping == StoppingRule::Fitted) {
        leftShoulder_.useShoulderGirdle(identification_->frame.up, identification_->frame.forward);
        rightShoulder_.useShoulderGirdle(identification_->frame.up, identification_->frame.forward);
        neck_.useBodyFrame(identification_->frame.up, identification_->frame.forward);
    }
    enter(CalibrationStep::ArmCircles, time);
}

// A standing body sways by millimetres, and on a cap of 40 degrees a drift along the arm's
// axis moves the fitted centre four times as far. With the fitted rule, points are taken back
// to where the body stood at step 1's T-pose, by the displacement since then of the body at
// the limb's height, read from devices that move with the body but not with the limb. Sway
// pivots low (ankles, hips), so a displacement that grows linearly with height between the
// root tracker and the neck captures both the body's lean and the torso's; the arms use it at
// the hands' T-pose height, which is the shoulders'. The neck is the default pivot carried by
// the HMD: the HMD itself moves a millimetre or two with every small turn of the head, and on
// the arms' cap that would come back as centimetres. The head rotations use the root tracker
// alone, since the HMD is what moves. The paper's rule takes the raw points, as published.
Vec3 CalibrationFlow::swayAt(const Frame& frame, double height, bool useHmd, bool& out_present) const {
    out_present = true;
    if (options_.stopping == StoppingRule::Paper) return Vec3(0.0);
    const DeviceSample* root = sampleOf(frame, BodyPart::Root);
    const DeviceSample* hmd = useHmd ? sampleOf(frame, BodyPart::Head) : nullptr;
    if (!root || (useHmd && !hmd)) {
        out_present = false;
        return Vec3(0.0);
    }
    const Pose& root0 = tpose_[index(BodyPart::Root)];
    if (!useHmd) return root->pose.position - root0.position;
    return swayAtHeight(root0, tpose_[index(BodyPart::Head)], root->pose, hmd->pose, height);
}

Vec3 swayAtHeight(const Pose& root0, const Pose& hmd0, const Pose& root, const Pose& hmd, double height) {
    const Vec3 rootMoved = root.position - root0.position;
    const Vec3 neckInHmd = defaultNeckInHmd(hmd0.position.y);
    const Vec3 neck0 = transformPoint(hmd0, neckInHmd);
    const Vec3 neckMoved = transformPoint(hmd, neckInHmd) - neck0;
    const double span = neck0.y - root0.position.y;  // tens of centimetres, step 1 checked
    const double w = (height - root0.position.y) / span;
    return rootMoved + w * (neckMoved - rootMoved);
}

void CalibrationFlow::armCircles(const Frame& frame) {
    const double t = frame.time - stepStart_;
    bool present = false;
    const double shoulderHeight =
        0.5 * (tpose_[index(BodyPart::LeftHand)].position.y + tpose_[index(BodyPart::RightHand)].position.y);
    const Vec3 sway = swayAt(frame, shoulderHeight, true, present);
    if (!present) return;
    if (options_.stopping == StoppingRule::Fitted && movedOnFromArmCircles(frame)) return;
    const BodyPart hands[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    for (BodyPart hand : hands) {
        const DeviceSample* s = sampleOf(frame, hand);
        SphereCapture& capture = hand == BodyPart::LeftHand ? leftShoulder_ : rightShoulder_;
        if (!s || capture.converged()) continue;
        // The wrist point, not the grip: the arm's sphere ends at the wrist (§3.2).
        if (capture.offer(transformPoint(s->pose, wristOffset_) - sway, t)) {
            const SphereFit& f = *capture.fit();
            fitJumps_[static_cast<int>(hand == BodyPart::LeftHand ? FitName::LeftShoulder : FitName::RightShoulder)] =
                jumpCount({hand, BodyPart::Root, BodyPart::Head});
            say(formatText("step 2a, arm circles: %s shoulder after %.1f s, %d points, arm %.3f m, rms %.1f mm%s%s",
                           hand == BodyPart::LeftHand ? "left" : "right", t, capture.points(), f.radius,
                           f.rms * 1000, fitQuality(capture).c_str(),
                           jumpsInStep({hand, BodyPart::Root, BodyPart::Head}).c_str()));
        }
    }
    if (leftShoulder_.converged() && rightShoulder_.converged()) enter(CalibrationStep::HeadRotations, frame.time);
}

void CalibrationFlow::headRotations(const Frame& frame) {
    const DeviceSample* s = sampleOf(frame, BodyPart::Head);
    bool present = false;
    const Vec3 sway = swayAt(frame, 0.0, false, present);
    if (!s || !present) return;
    if (options_.stopping == StoppingRule::Fitted && movedOnToLegSwings(frame)) return;
    Pose still = s->pose;  // the head's pose with the body's sway taken out
    still.position -= sway;
    headGrid_.addHmdPose(still);
    if (neck_.offer(still.position, frame.time - stepStart_)) {
        fitJumps_[static_cast<int>(FitName::Neck)] = jumpCount({BodyPart::Head, BodyPart::Root});
        say(formatText("step 2b, head rotations: neck after %.1f s, %d points, radius %.3f m, rms %.1f mm%s%s",
                       neck_.secondsToConverge(), neck_.points(), neck_.fit()->radius, neck_.fit()->rms * 1000,
                       fitQuality(neck_).c_str(), jumpsInStep({BodyPart::Head, BodyPart::Root}).c_str()));
        enter(CalibrationStep::LegSwings, frame.time);
    }
}

void CalibrationFlow::legSwings(const Frame& frame) {
    const DeviceSample* root = sampleOf(frame, BodyPart::Root);
    if (!root) return;
    const bool fitted = options_.stopping == StoppingRule::Fitted;
    // With the fitted rule each foot point is taken in the root frame averaged around it
    // (root_window.h), half a window late; the paper's rule takes the frame's own, as published.
    if (fitted) rootWindow_.addRoot(frame.time, root->pose);
    // A walk moves the feet in the root tracker's frame with the knees bent, off any sphere.
    const bool walk = fitted && walking(frame.time, root->pose.position);
    const BodyPart feet[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};
    for (int i = 0; i < 2 && !walk; ++i) {
        const BodyPart foot = feet[i];
        const DeviceSample* s = sampleOf(frame, foot);
        SphereCapture& capture = foot == BodyPart::LeftFoot ? leftHip_ : rightHip_;
        if (!s || capture.converged()) continue;
        // A foot on the floor tells nothing of its hip: the pelvis moving above it (the weight
        // shifting while the other leg swings) moves it in the root tracker's frame, on a
        // sphere of the standing leg's bent length. With the fitted rule a foot is taken to
        // stand when it has not moved for a while (footStanding).
        if (fitted && footStanding(foot, frame.time, s->pose.position)) continue;
        // In the root tracker's frame the pelvis stands still, and the foot moves on a sphere
        // around the hip joint (the functional hip-joint method).
        if (fitted) rootWindow_.addPoint(frame.time, i, s->pose.position);
        else offerFoot(foot, inverseTransformPoint(root->pose, s->pose.position), frame.time);
    }
    if (fitted)
        for (const RootWindow::Point& p : rootWindow_.takeReady()) offerFoot(feet[p.which], p.inRoot, p.time);
    if (leftHip_.converged() && rightHip_.converged()) finishStep2(frame.time);
}

void CalibrationFlow::offerFoot(BodyPart foot, const Vec3& inRoot, double time) {
    SphereCapture& capture = foot == BodyPart::LeftFoot ? leftHip_ : rightHip_;
    if (capture.converged()) return;
    const double t = time - stepStart_;
    if (!capture.offer(inRoot, t)) return;
    fitJumps_[static_cast<int>(foot == BodyPart::LeftFoot ? FitName::LeftHip : FitName::RightHip)] =
        jumpCount({foot, BodyPart::Root});
    say(formatText("step 2c, leg swings: %s hip after %.1f s, %d points, hip to foot %.3f m, rms %.1f mm%s%s",
                   foot == BodyPart::LeftFoot ? "left" : "right", t, capture.points(), capture.fit()->radius,
                   capture.fit()->rms * 1000, fitQuality(capture).c_str(), jumpsInStep({foot, BodyPart::Root}).c_str()));
}

void CalibrationFlow::tryWalkIn(double time) {
    Walkin w;
    w.time = time;
    w.spot = walkinSpot_;
    for (int part = 0; part < kBodyPartCount; ++part) {
        const int device = identification_->device[part];
        if (time - latest_[device].time > kFreshSeconds) {
            lastRefusal_ = formatText("device '%s' not seen in the last second", devices_[device].id.c_str());
            say(formatText("step 4, walk-in: press at %.2f s refused: %s", time, lastRefusal_.c_str()));
            return;
        }
        w.devices[part] = latest_[device].pose;
    }
    profile_.walkin = w;
    const std::string glitches = pressJumps(time);
    if (options_.spotShown == WalkinSpotShown::Yes)
        say(formatText("walk-in: the trigger pressed at %.2f s with the avatar at x %.2f, z %.2f, yaw %.0f deg%s", time,
                       w.spot.x, w.spot.z, w.spot.yawDeg, glitches.c_str()));
    else
        say(formatText("walk-in: the trigger pressed at %.2f s (no avatar stood at a walk-in spot)%s", time,
                       glitches.c_str()));
    step_ = CalibrationStep::Done;
}

std::string CalibrationFlow::status() const {
    const char* label = calibrationStepLabel(step_);
    // "41 of 60 points", and once the points are in (or the movement lacks something the
    // points will not bring: `nod the head more`), what else is missing.
    auto progress = [](const SphereCapture& c) {
        if (c.converged()) return std::string("converged");
        std::string text = formatText("%d of %d points", c.points(), c.requiredPoints());
        const std::string missing = c.missing();
        if (c.points() >= c.requiredPoints() || !missing.starts_with("keep going")) text += ", " + missing;
        return text;
    };
    switch (step_) {
        case CalibrationStep::TPose:
            return formatText("%s: %s", label, lastRefusal_.empty() ? "no accepted trigger press" : lastRefusal_.c_str());
        case CalibrationStep::ArmCircles:
            return formatText("%s: left %s; right %s", label, progress(leftShoulder_).c_str(), progress(rightShoulder_).c_str());
        case CalibrationStep::HeadRotations:
            return formatText("%s: %s", label, progress(neck_).c_str());
        case CalibrationStep::LegSwings:
            return formatText("%s: left %s; right %s", label, progress(leftHip_).c_str(), progress(rightHip_).c_str());
        case CalibrationStep::WalkIn:
            return formatText("%s: %s", label, lastRefusal_.empty() ? "no trigger press after step 2" : lastRefusal_.c_str());
        case CalibrationStep::Done: return "done";
    }
    return label;
}

const Profile& CalibrationFlow::profile() const {
    if (!haveProfile_) throw std::logic_error("CalibrationFlow::profile() before step 2 ended");
    return profile_;
}

Profile calibrateRecording(const Recording& recording, CalibrationOptions options, CalibrationLog log) {
    return calibrateRecording(recording, options, std::move(log), StepEndLog{});
}

Profile calibrateRecording(const Recording& recording, CalibrationOptions options, CalibrationLog log,
                           StepEndLog stepEnds) {
    StepEndView view;
    if (stepEnds) view = [&](CalibrationStep ended, double time, const CalibrationFlow&) { stepEnds(ended, time); };
    return calibrateRecording(recording, options, std::move(log), view);
}

Profile calibrateRecording(const Recording& recording, CalibrationOptions options, CalibrationLog log,
                           StepEndView stepEnds) {
    CalibrationFlow flow(recording.devices, recording.wristOffset, options, std::move(log));
    RecordingPlayback playback(recording, flow, std::move(stepEnds));
    playback.advanceTo(std::numeric_limits<double>::infinity());
    playback.finish();
    if (!flow.done()) throw InputError("recording ended during " + flow.status());
    return flow.profile();
}

}  // namespace fa
