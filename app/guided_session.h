#pragma once
// The guided calibration session, frame by frame, with the built-in simulated user following
// its prompts (issue 7): the live calibration (live_calibration.h: the prompt for the step the
// calibration flow is in, the recording, the dropout pause named by role, the step times) fed
// by the simulated user (simulated_user_devices.h), who does what each prompt asks. The pause
// goes into the recording as `pause`/`resume` events, so `calibrate` on the recording leaves
// out the same frames and reaches the same profile. Headless it runs to its end; the window
// draws it as it goes (desktop_session_state.h).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "dropout_watch.h"
#include "live_calibration.h"
#include "session_pictures.h"
#include "simulated_user_devices.h"
#include "simulation.h"
#include "simulation_prompted.h"

namespace fa {

struct GuidedSessionOptions {
    SimulatedBody body;
    std::uint64_t seed = 1;
    SimulationOptions simulation;        // noise, dropouts, outages (tests)
    const Profile* previous = nullptr;   // with `redo`: the profile a step is redone of
    std::optional<CalibrationStep> redo;
    double dropoutSeconds = kDropoutSeconds;  // a device missing this long pauses the session (the
                                   // simulated user's own dropouts last at most 5 samples)
    double maxSeconds = 300;       // of simulated time; a session not done by then is an error
    bool springBones = true;       // --spring-bones: the avatar's hair and skirts swing where it is drawn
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
    double calibrationSeconds = 0;           // the first prompt (the T-pose, or --redo 4 the walk-in) to the walk-in press, pauses left out
    int pauses = 0;
    double pausedSeconds = 0;
};

// The session one sample at a time, for a window that draws it as it goes.
class GuidedSession {
public:
    GuidedSession(const GuidedSessionOptions& options, CalibrationLog print);
    ~GuidedSession();
    GuidedSession(const GuidedSession&) = delete;
    GuidedSession& operator=(const GuidedSession&) = delete;

    // One sample of the devices; false once the session has ended (calibration done and the
    // user's arms down). Throws as runGuidedSession.
    bool advance();
    // Runs to the end and returns everything (after advance() has ended too).
    GuidedSessionResult finish();

    double time() const { return calibration_.time(); }        // seconds, the last sample's
    SessionPrompt prompt() const { return calibration_.prompt(); }  // what the session shows now
    bool paused() const { return calibration_.paused(); }
    const std::string& pausedFor() const { return calibration_.pausedFor(); }  // the missing devices, by role
    const CalibrationFlow& flow() const { return calibration_.flow(); }
    const Recording& recording() const { return calibration_.recording(); }
    const StepTimes& stepTimes() const { return calibration_.stepTimes(); }
    // Every device's latest pose by the body part the simulated user wears it on (for the
    // display: the simulator knows, the calibration does not until step 1).
    const PerBodyPart<Pose>& devicesNow() const { return devices_.devicesNow(); }

private:
    SimulatedUserDevices devices_;
    LiveCalibration calibration_;
};

// Runs the session to its end (steps 1 to 4, or the one step redone). Everything it says
// goes to `print`. Throws InputError when the previous profile does not fit the redo, or the
// simulated user had not finished after maxSeconds (naming the step it stopped in).
GuidedSessionResult runGuidedSession(const GuidedSessionOptions& options, const CalibrationLog& print);

// "2a", "2b", "2c", "1", "4" as --redo takes them; nullopt for anything else.
std::optional<CalibrationStep> parseRedoStep(const std::string& text);

}  // namespace fa
