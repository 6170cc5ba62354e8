#pragma once
// The guided calibration session, frame by frame, with the built-in simulated user following
// its prompts (issue 7): the session shows a prompt for the step the calibration flow is in,
// the user does what it asks, the devices report, the flow advances on what they do. A device
// that drops out for longer than a moment pauses the session, named by its role, until it is
// back; the pause goes into the recording as `pause`/`resume` events, so `calibrate` on the
// recording leaves out the same frames and reaches the same profile.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "session_pictures.h"
#include "simulation.h"
#include "simulation_prompted.h"

namespace fa {

struct GuidedSessionOptions {
    SimulatedBody body;
    std::uint64_t seed = 1;
    SimulationOptions simulation;        // noise, dropouts, outages (tests)
    const Profile* previous = nullptr;   // with `redo`: the profile a step is redone of
    std::optional<CalibrationStep> redo;
    double dropoutSeconds = 0.25;  // a device missing this long pauses the session (the
                                   // simulated user's own dropouts last at most 5 samples)
    double maxSeconds = 300;       // of simulated time; a session not done by then is an error
};

struct ExerciseTime {
    CalibrationStep step = CalibrationStep::ArmCircles;
    double seconds = 0;  // from its prompt to its convergence, pauses left out
};

struct GuidedSessionResult {
    Recording recording;                     // with the pause/resume events
    Profile profile;                         // steps 1, 2 and 4 (no avatar yet)
    StepTimes times;                         // when each step ended
    std::optional<CalibrationTruth> truth;   // the simulated user's, at the first press
    std::vector<std::pair<double, SessionPrompt>> prompts;  // when each prompt appeared
    std::vector<SimActivitySpan> activities;                // what the user did
    std::vector<ExerciseTime> exercises;     // 2a, 2b, 2c as they ran
    double exerciseSeconds = 0;              // their sum
    double calibrationSeconds = 0;           // T-pose prompt to the walk-in press, pauses left out
    int pauses = 0;
    double pausedSeconds = 0;
};

// Runs the session to its end (steps 1 to 4, or the one step redone). Everything it says
// goes to `print`. Throws InputError when the previous profile does not fit the redo, or the
// simulated user had not finished after maxSeconds (naming the step it stopped in).
GuidedSessionResult runGuidedSession(const GuidedSessionOptions& options, const CalibrationLog& print);

// "the left controller (LHR-1A2B3C4D)": a device by its role once step 1 (or the profile)
// gave it one, else by its kind.
std::string deviceByRole(const std::vector<RecordedDevice>& devices, const std::optional<TrackerIdentification>& roles,
                         int device);

// "2a", "2b", "2c", "1", "4" as --redo takes them; nullopt for anything else.
std::optional<CalibrationStep> parseRedoStep(const std::string& text);

}  // namespace fa
