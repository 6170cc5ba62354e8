#include "guided_session.h"

namespace fa {
namespace {

LiveCalibrationOptions calibrationOptions(const GuidedSessionOptions& o) {
    LiveCalibrationOptions c;
    c.dropoutSeconds = o.dropoutSeconds;
    c.previous = o.previous;
    c.redo = o.redo;
    c.sayPrompts = true;
    c.recordAfterDoneSeconds = 1.5;  // the user lowers the arms; the recording ends
    c.maxSeconds = o.maxSeconds;
    return c;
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

// Redoing a step, the user wears the devices the profile names (the same hardware).
GuidedSession::GuidedSession(const GuidedSessionOptions& options, CalibrationLog print)
    : devices_(options.body, options.seed, options.simulation, options.previous),
      calibration_(devices_.header(), calibrationOptions(options), std::move(print)) {}

GuidedSession::~GuidedSession() = default;

bool GuidedSession::advance() { return calibration_.step(devices_); }

GuidedSessionResult GuidedSession::finish() {
    while (advance()) {
    }
    GuidedSessionResult r;
    r.recording = calibration_.recording();
    r.profile = calibration_.flow().profile();
    r.times = calibration_.stepTimes();
    r.truth = devices_.truth();
    r.prompts = calibration_.prompts();
    r.activities = devices_.activities();
    r.exercises = calibration_.exercises();
    for (const ExerciseTime& e : r.exercises) r.exerciseSeconds += e.seconds;
    r.calibrationSeconds = calibration_.calibrationSeconds();
    r.pauses = calibration_.pauses();
    r.pausedSeconds = calibration_.pausedSeconds();
    return r;
}

GuidedSessionResult runGuidedSession(const GuidedSessionOptions& o, const CalibrationLog& print) {
    GuidedSession session(o, print);
    return session.finish();
}

}  // namespace fa
