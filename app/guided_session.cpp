#include "guided_session.h"

#include <algorithm>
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

std::optional<CalibrationStep> parseRedoStep(const std::string& text) {
    if (text == "1") return CalibrationStep::TPose;
    if (text == "2a") return CalibrationStep::ArmCircles;
    if (text == "2b") return CalibrationStep::HeadRotations;
    if (text == "2c") return CalibrationStep::LegSwings;
    if (text == "4") return CalibrationStep::WalkIn;
    return std::nullopt;
}

GuidedSession::GuidedSession(const GuidedSessionOptions& options, CalibrationLog print)
    : o_(options),
      print_(std::move(print)),
      stream_(options.body, options.seed, options.simulation),
      user_(options.body, stream_.style(), stream_.placement()),
      dropouts_(0, options.dropoutSeconds) {
    r_.recording = stream_.header();
    Recording& rec = r_.recording;
    // Redoing a step, the user wears the devices the profile names (the same hardware).
    if (o_.previous)
        for (RecordedDevice& d : rec.devices)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (d.id == stream_.ids()[part]) {
                    d.id = o_.previous->roles[part];
                    break;
                }
    for (size_t d = 0; d < rec.devices.size(); ++d)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (rec.devices[d].id == (o_.previous ? o_.previous->roles[part] : stream_.ids()[part])) partOf_.push_back(part);
    flow_ = std::make_unique<CalibrationFlow>(rec.devices, rec.wristOffset, CalibrationOptions{}, print_);
    flow_->setWalkinSpot(rec.walkinSpot);
    if (o_.redo) {
        if (!o_.previous) throw std::logic_error("GuidedSession: redo without a previous profile");
        flow_->redo(*o_.previous, *o_.redo);
    }
    dropouts_ = DropoutWatch(rec.devices.size(), o_.dropoutSeconds);
    step_ = flow_->step();
}

GuidedSession::~GuidedSession() = default;

void GuidedSession::say(const std::string& line) const {
    if (print_) print_(line);
}

bool GuidedSession::advance() {
    if (ended_) return false;
    Recording& rec = r_.recording;
    CalibrationFlow& flow = *flow_;
    const double t = stream_.nextTime();
    time_ = t;
    if (t > o_.maxSeconds)
        throw InputError(formatText("the simulated user had not finished after %.0f s: %s%s", o_.maxSeconds,
                                    flow.status().c_str(),
                                    paused() ? (", paused since " + formatText("%.2f s", dropouts_.pausedSince()) + ": " +
                                                dropouts_.pausedFor() +
                                               " not tracked")
                                                  .c_str()
                                            : ""));
    const SessionPrompt prompt = promptFor(flow);
    if (prompt != shown_) {
        shown_ = prompt;
        user_.prompt(prompt, t);
        r_.prompts.push_back({t, prompt});
        if (prompt == SessionPrompt::TPose && tposePrompt_ < 0) tposePrompt_ = t;
        say(formatText("prompt at %.2f s: %s", t, sessionPromptText(prompt)));
    }
    SimJoints joints;
    const Frame frame = stream_.frame(t, user_.stateAt(t), joints);
    if (!frame.samples.empty()) rec.frames.push_back(frame);
    for (const DeviceSample& s : frame.samples) {
        dropouts_.seen(s.device, t);
        devicesNow_[partOf_[s.device]] = s.pose;
    }
    flow.addFrame(frame);  // while paused the flow passes it over

    if (!flow.done())
        if (std::optional<RecordingEvent> e = dropouts_.check(t, rec.devices, flow.identification(), print_)) {
            rec.events.push_back(*e);
            flow.addEvent(*e);
            r_.pauses = dropouts_.pauses();
            r_.pausedSeconds = dropouts_.pausedSeconds();
        }

    // Step ends: the pictures' moments and the exercise times.
    for (; step_ < flow.step(); step_ = static_cast<CalibrationStep>(static_cast<int>(step_) + 1)) {
        r_.times.note(step_, t, flow);  // with the flow: steps 2a and 2b keep their captures
        if (isExerciseStep(step_) && (!o_.redo || *o_.redo == step_))
            r_.exercises.push_back({step_, (t - stepEntered_) - (r_.pausedSeconds - pausedAtEntry_)});
        stepEntered_ = t;
        pausedAtEntry_ = r_.pausedSeconds;
    }
    if (flow.done()) {
        if (doneAt_ < 0) {
            doneAt_ = t;
            r_.calibrationSeconds = t - std::max(tposePrompt_, 0.0) - r_.pausedSeconds;
        }
        if (t > doneAt_ + 1.5) ended_ = true;  // the user lowers the arms; the recording ends
    }
    return !ended_;
}

GuidedSessionResult GuidedSession::finish() {
    while (advance()) {
    }
    r_.profile = flow_->profile();
    r_.truth = stream_.calibrationTruth();
    r_.activities = user_.activities();
    r_.exerciseSeconds = 0;
    for (const ExerciseTime& e : r_.exercises) r_.exerciseSeconds += e.seconds;
    return r_;
}

GuidedSessionResult runGuidedSession(const GuidedSessionOptions& o, const CalibrationLog& print) {
    GuidedSession session(o, print);
    return session.finish();
}

}  // namespace fa
