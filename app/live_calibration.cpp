#include "live_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "error.h"
#include "text.h"

namespace fa {
namespace {

SessionPrompt promptFor(const CalibrationFlow& flow) {
    switch (flow.step()) {
        case CalibrationStep::TPose: return SessionPrompt::TPose;
        case CalibrationStep::ArmCircles: return SessionPrompt::ArmCircles;
        case CalibrationStep::HeadRotations: return SessionPrompt::HeadRotations;
        case CalibrationStep::LegSwings:
            return flow.hipCapture(true).converged() ? SessionPrompt::RightLegSwings : SessionPrompt::LeftLegSwings;
        case CalibrationStep::WalkIn: return SessionPrompt::WalkIn;
        case CalibrationStep::Done: return SessionPrompt::Done;
    }
    return SessionPrompt::None;
}

bool isExerciseStep(CalibrationStep s) {
    return s == CalibrationStep::ArmCircles || s == CalibrationStep::HeadRotations || s == CalibrationStep::LegSwings;
}

}  // namespace

WalkinSpot walkinSpotBeside(const Pose& root, const Pose& hmd) {
    Vec3 forward = hmd.rotation * Vec3(0, 0, -1);
    forward.y = 0;
    // Looking straight up or down the HMD has no horizontal facing: face -Z.
    forward = glm::length(forward) < 1e-6 ? Vec3(0, 0, -1) : glm::normalize(forward);
    // The horizontal right of that facing, whatever the head's roll.
    const Vec3 right(-forward.z, 0, forward.x);
    const Vec3 at = root.position + kWalkinBesideMetres * right;
    // recording-v1.md: yaw 0 faces -Z, positive toward -X.
    const double yaw = std::atan2(-forward.x, -forward.z);
    return {at.x, at.z, glm::degrees(yaw)};
}

LiveCalibration::LiveCalibration(Recording header, LiveCalibrationOptions options, CalibrationLog say)
    : o_(std::move(options)), say_(std::move(say)), recording_(std::move(header)),
      dropouts_(recording_.devices.size(), o_.dropoutSeconds), latest_(recording_.devices.size()) {
    recording_.frames.clear();
    recording_.events.clear();
    if (o_.writeTo) {
        writer_.emplace(*o_.writeTo, recording_.metadata, recording_.wristOffset, recording_.walkinSpot);
        if (!writer_->keptEarlier().empty())
            say_("an earlier session here did not end: its recording so far is kept as " +
                 writer_->keptEarlier().string());
    }
    flow_ = std::make_unique<CalibrationFlow>(recording_.devices, recording_.wristOffset, o_.calibration, say_);
    flow_->setWalkinSpot(recording_.walkinSpot);
    if (o_.redo) {
        if (!o_.previous) throw std::logic_error("LiveCalibration: redo without a previous profile");
        flow_->redo(*o_.previous, *o_.redo);
    }
    step_ = flow_->step();
}

LiveCalibration::~LiveCalibration() = default;

void LiveCalibration::say(const std::string& line) const {
    if (say_) say_(line);
}

void LiveCalibration::close() {
    if (writer_) writer_->close();
}

bool LiveCalibration::step(LiveDeviceSource& source) {
    if (ended_) return false;
    const std::optional<double> now = source.nextMoment();
    if (!now) return true;
    const double t = *now;
    time_ = t;
    if (o_.maxSeconds && t > *o_.maxSeconds)
        throw InputError(formatText("the simulated user had not finished after %.0f s: %s%s", *o_.maxSeconds,
                                    flow_->status().c_str(),
                                    paused() ? (", paused since " + formatText("%.2f s", dropouts_.pausedSince()) +
                                                ": " + dropouts_.pausedFor() + " not tracked")
                                                   .c_str()
                                             : ""));
    showPrompt(t);
    if (const std::optional<Frame> frame = source.devicesAt(shown_)) {
        if (!frame->samples.empty()) record(*frame);
        for (const DeviceSample& s : frame->samples) {
            dropouts_.seen(s.device, t);
            if (s.device >= 0 && s.device < static_cast<int>(latest_.size())) latest_[s.device] = s.pose;
        }
        flow_->addFrame(*frame);  // while paused the flow passes it over
    }
    // After the frame, as the recording's order has it (recording_playback.h).
    if (!flow_->done())
        if (std::optional<RecordingEvent> e = dropouts_.check(t, recording_.devices, flow_->identification(), say_))
            record(*e);
    placeWalkinSpot(t);
    noteStepEnds(t);
    if (flow_->done()) {
        if (doneAt_ < 0) {
            doneAt_ = t;
            calibrationSeconds_ = t - std::max(tposePrompt_, 0.0) - dropouts_.pausedSeconds();
        }
        if (o_.recordAfterDoneSeconds <= 0 || t > doneAt_ + o_.recordAfterDoneSeconds) ended_ = true;
    }
    return !ended_;
}

void LiveCalibration::showPrompt(double t) {
    const SessionPrompt prompt = promptFor(*flow_);
    if (prompt == shown_) return;
    shown_ = prompt;
    prompts_.push_back({t, prompt});
    if (prompt == SessionPrompt::TPose && tposePrompt_ < 0) tposePrompt_ = t;
    if (o_.sayPrompts) say(formatText("prompt at %.2f s: %s", t, sessionPromptText(prompt)));
}

void LiveCalibration::record(const Frame& frame) {
    if (writer_) writer_->writeFrame(frame, recording_.devices);
    else recording_.frames.push_back(frame);
}

void LiveCalibration::record(const RecordingEvent& event) {
    if (writer_) writer_->writeEvent(event);
    recording_.events.push_back(event);
    flow_->addEvent(event);
}

// Step 4 begins: the avatar waits beside the user. The spot goes into the recording as a
// `walkin_spot` event, so that `calibrate` on it takes the walk-in where the session did.
void LiveCalibration::placeWalkinSpot(double t) {
    if (!o_.placeWalkinSpot || placedSpot_ || flow_->step() != CalibrationStep::WalkIn) return;
    const TrackerIdentification& id = *flow_->identification();
    const std::optional<Pose>& root = latest_[id.device[index(BodyPart::Root)]];
    const std::optional<Pose>& hmd = latest_[id.device[index(BodyPart::Head)]];
    if (!root || !hmd) return;
    const WalkinSpot spot = walkinSpotBeside(*root, *hmd);
    record(RecordingEvent{t, "walkin_spot", formatText("%.17g,%.17g,%.17g", spot.x, spot.z, spot.yawDeg)});
    // The kept recording's spot is the latest event's, as a reader takes it (formatRecording
    // would otherwise rewrite the event with the header's).
    recording_.walkinSpot = spot;
    placedSpot_ = spot;
    say(formatText("step 4, walk-in: your avatar waits %.1f m to your right, at x %.2f m, z %.2f m facing %.0f "
                   "degrees; step into it, stand in a T-pose and press a trigger",
                   kWalkinBesideMetres, spot.x, spot.z, spot.yawDeg));
}

// The pictures' moments and the exercise times (redoing a step, only that step's).
void LiveCalibration::noteStepEnds(double t) {
    for (; step_ < flow_->step(); step_ = static_cast<CalibrationStep>(static_cast<int>(step_) + 1)) {
        times_.note(step_, t, *flow_);  // with the flow: steps 2a and 2b keep their captures
        if (isExerciseStep(step_) && (!o_.redo || *o_.redo == step_))
            exercises_.push_back({step_, (t - stepEntered_) - (dropouts_.pausedSeconds() - pausedAtEntry_)});
        stepEntered_ = t;
        pausedAtEntry_ = dropouts_.pausedSeconds();
    }
}

}  // namespace fa
