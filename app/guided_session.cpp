#include "guided_session.h"

#include <algorithm>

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

const char* roleWords(BodyPart part) {
    switch (part) {
        case BodyPart::Head: return "the headset";
        case BodyPart::LeftHand: return "the left controller";
        case BodyPart::RightHand: return "the right controller";
        case BodyPart::Root: return "the waist tracker";
        case BodyPart::LeftFoot: return "the left foot tracker";
        case BodyPart::RightFoot: return "the right foot tracker";
    }
    return "?";
}

// When each device last reported; which have been away for longer than a moment.
class DeviceWatch {
public:
    explicit DeviceWatch(size_t devices) : lastSeen_(devices, 0.0) {}
    void see(const Frame& frame) {
        for (const DeviceSample& s : frame.samples)
            if (s.device >= 0 && s.device < static_cast<int>(lastSeen_.size())) lastSeen_[s.device] = frame.time;
    }
    std::vector<int> missing(double now, double seconds) const {
        std::vector<int> out;
        for (size_t d = 0; d < lastSeen_.size(); ++d)
            if (now - lastSeen_[d] > seconds) out.push_back(static_cast<int>(d));
        return out;
    }

private:
    std::vector<double> lastSeen_;  // seconds; the session's start counts as seen
};

bool isExerciseStep(CalibrationStep s) {
    return s == CalibrationStep::ArmCircles || s == CalibrationStep::HeadRotations || s == CalibrationStep::LegSwings;
}

}  // namespace

std::string deviceByRole(const std::vector<RecordedDevice>& devices, const std::optional<TrackerIdentification>& roles,
                         int device) {
    const std::string& id = devices[device].id;
    if (roles)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (roles->device[part] == device) return formatText("%s (%s)", roleWords(static_cast<BodyPart>(part)), id.c_str());
    switch (devices[device].kind) {
        case DeviceKind::Hmd: return "the headset (" + id + ")";
        case DeviceKind::Controller: return "a controller (" + id + ")";
        case DeviceKind::Tracker: return "a tracker (" + id + ")";
    }
    return id;
}

std::optional<CalibrationStep> parseRedoStep(const std::string& text) {
    if (text == "1") return CalibrationStep::TPose;
    if (text == "2a") return CalibrationStep::ArmCircles;
    if (text == "2b") return CalibrationStep::HeadRotations;
    if (text == "2c") return CalibrationStep::LegSwings;
    if (text == "4") return CalibrationStep::WalkIn;
    return std::nullopt;
}

GuidedSessionResult runGuidedSession(const GuidedSessionOptions& o, const CalibrationLog& print) {
    auto say = [&](const std::string& line) {
        if (print) print(line);
    };
    SimulatedDeviceStream stream(o.body, o.seed, o.simulation);
    PromptedSimUser user(o.body, stream.style(), stream.placement());
    GuidedSessionResult r;
    r.recording = stream.header();
    Recording& rec = r.recording;
    // Redoing a step, the user wears the devices the profile names (the same hardware).
    if (o.previous)
        for (RecordedDevice& d : rec.devices)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (d.id == stream.ids()[part]) {
                    d.id = o.previous->roles[part];
                    break;
                }
    CalibrationFlow flow(rec.devices, rec.wristOffset, {}, print);
    flow.setWalkinSpot(rec.walkinSpot);
    if (o.redo) {
        if (!o.previous) throw std::logic_error("runGuidedSession: redo without a previous profile");
        flow.redo(*o.previous, *o.redo);
    }
    DeviceWatch watch(rec.devices.size());

    SessionPrompt shown = SessionPrompt::None;
    CalibrationStep step = flow.step();
    double stepEntered = 0, pausedAtEntry = 0, tposePrompt = -1, pauseStart = 0;
    double doneAt = -1;
    bool paused = false;
    auto event = [&](double t, const std::string& name, const std::string& args) {
        rec.events.push_back({t, name, args});
        flow.addEvent(rec.events.back());
    };
    for (;;) {
        const double t = stream.nextTime();
        if (t > o.maxSeconds)
            throw InputError(formatText("the simulated user had not finished after %.0f s: %s", o.maxSeconds,
                                        flow.status().c_str()));
        const SessionPrompt prompt = promptFor(flow);
        if (prompt != shown) {
            shown = prompt;
            user.prompt(prompt, t);
            r.prompts.push_back({t, prompt});
            if (prompt == SessionPrompt::TPose && tposePrompt < 0) tposePrompt = t;
            say(formatText("prompt at %.2f s: %s", t, sessionPromptText(prompt)));
        }
        SimJoints joints;
        const Frame frame = stream.frame(t, user.stateAt(t), joints);
        if (!frame.samples.empty()) rec.frames.push_back(frame);
        watch.see(frame);
        flow.addFrame(frame);  // while paused the flow passes it over

        if (!flow.done()) {
            const std::vector<int> missing = watch.missing(t, o.dropoutSeconds);
            if (!paused && !missing.empty()) {
                std::string who;
                for (int d : missing) who += (who.empty() ? "" : ", ") + deviceByRole(rec.devices, flow.identification(), d);
                say(formatText("session paused at %.2f s: %s %s not tracked; waiting for %s", t, who.c_str(),
                               missing.size() > 1 ? "are" : "is", missing.size() > 1 ? "them" : "it"));
                event(t, "pause", who + " not tracked");
                paused = true;
                pauseStart = t;
                ++r.pauses;
            } else if (paused && missing.empty()) {
                say(formatText("session resumed at %.2f s: every device is tracked again, after %.1f s", t, t - pauseStart));
                event(t, "resume", "");
                paused = false;
                r.pausedSeconds += t - pauseStart;
            }
        }

        // Step ends: the pictures' moments and the exercise times.
        for (; step < flow.step(); step = static_cast<CalibrationStep>(static_cast<int>(step) + 1)) {
            r.times.note(step, t);
            if (isExerciseStep(step) && (!o.redo || *o.redo == step))
                r.exercises.push_back({step, (t - stepEntered) - (r.pausedSeconds - pausedAtEntry)});
            stepEntered = t;
            pausedAtEntry = r.pausedSeconds;
        }
        if (flow.done()) {
            if (doneAt < 0) {
                doneAt = t;
                r.calibrationSeconds = t - std::max(tposePrompt, 0.0) - r.pausedSeconds;
            }
            if (t > doneAt + 1.5) break;  // the user lowers the arms; the recording ends
        }
    }
    r.profile = flow.profile();
    r.truth = stream.calibrationTruth();
    r.activities = user.activities();
    for (const ExerciseTime& e : r.exercises) r.exerciseSeconds += e.seconds;
    return r;
}

}  // namespace fa
