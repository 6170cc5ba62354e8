#pragma once
// The live calibration, written once for every session surface (issue 18): the headless session
// and the window (guided_session.h, with the simulated user) and the headset (xr_session.cpp,
// with OpenXR input). Each moment it shows the prompt for the step the calibration flow is in
// (session-flow.md), takes the devices from a LiveDeviceSource, writes them into the recording
// (recording-v1.md), hands them to the flow, applies the dropout rule (dropout_watch.h: a pause
// named by role, the resume, both as events), places the walk-in spot where the surface shows an
// avatar waiting (a `walkin_spot` event), and notes when each step ended and how long each
// exercise took. A surface only draws and reads what it says.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibration_flow.h"
#include "dropout_watch.h"
#include "profile.h"
#include "recording.h"
#include "recording_io.h"
#include "session_pictures.h"
#include "simulation_prompted.h"

namespace fa {

// Where the devices come from, one moment at a time: the simulated user following the prompts
// (simulated_user_devices.h) or OpenXR input (xr_live_devices.h). Like Monado's xrt_device, a
// thin interface the drivers sit behind.
class LiveDeviceSource {
public:
    virtual ~LiveDeviceSource() = default;
    // The six devices; Frame::samples index into them.
    virtual const std::vector<RecordedDevice>& devices() const = 0;
    // Moves on to the next moment and says its time (seconds, the frames' clock), or nothing
    // where there is no clock yet (OpenXR before any device was tracked).
    virtual std::optional<double> nextMoment() = 0;
    // The devices at that moment, which the session shows `prompt` at (the simulated user does
    // what it asks; a person reads it on the surface, so a live source has no use for it).
    // Nothing where no device reported.
    virtual std::optional<Frame> devicesAt(SessionPrompt prompt) = 0;
};

// Where a drawn surface's avatar waits for the walk-in: on the floor kWalkinBesideMetres to the
// right of the root tracker, along the HMD's horizontal right, facing where the HMD faces (the
// mirror), as the simulated user's avatar waits beside them facing the mirror (simulation.cpp).
// Stage space.
constexpr double kWalkinBesideMetres = 0.8;
WalkinSpot walkinSpotBeside(const Pose& root, const Pose& hmd);

struct ExerciseTime {
    CalibrationStep step = CalibrationStep::ArmCircles;
    // From the step before's end (its prompt comes with the next frame) to its own, pauses
    // left out.
    double seconds = 0;
};

struct LiveCalibrationOptions {
    CalibrationOptions calibration;
    double dropoutSeconds = kDropoutSeconds;  // a device missing this long pauses the session
    const Profile* previous = nullptr;        // with `redo`: the profile a step is redone of
    std::optional<CalibrationStep> redo;
    // Each new prompt said as a line ("prompt at 0.01 s: ..."): the headless session and the
    // window, which have no panel; the headset's panel shows it instead.
    bool sayPrompts = false;
    // The surface shows the fitted avatar waiting for the walk-in: when step 4 begins the spot
    // is placed beside the user (walkinSpotBeside) and recorded. Without, the spot is the
    // recording header's (the simulated user's, or headless the format's default).
    bool placeWalkinSpot = false;
    // How long the recording goes on after calibration is done (the simulated user lowers the
    // arms: 1.5 s); 0: it ends with the frame that completed it (the headset's exercises have
    // a recording of their own).
    double recordAfterDoneSeconds = 0;
    // The simulated user's time limit: not done by then (seconds) is an InputError naming the
    // step. None for a person, who takes the time they take.
    std::optional<double> maxSeconds;
    // Written as it goes (RecordingWriter, "<path>.partial" until close()) and not kept in
    // memory; without, the whole recording is kept (recording()) for the caller to write.
    std::optional<std::filesystem::path> writeTo;
};

class LiveCalibration {
public:
    // `header`: the recording's metadata, wrist offset, walk-in spot and devices (no frames).
    // Everything said (the flow's lines, the pauses, the prompts) goes to `say`.
    LiveCalibration(Recording header, LiveCalibrationOptions options, CalibrationLog say);
    ~LiveCalibration();
    LiveCalibration(const LiveCalibration&) = delete;
    LiveCalibration& operator=(const LiveCalibration&) = delete;

    // One moment of the source: the prompt, the devices recorded and handed to the flow, the
    // dropout rule, the walk-in spot, the steps' ends. False once the recording has ended
    // (recordAfterDoneSeconds after the calibration was done); then it reads nothing more.
    bool step(LiveDeviceSource& source);
    // Closes the recording written as it goes (writeTo); nothing without.
    void close();

    const CalibrationFlow& flow() const { return *flow_; }
    bool done() const { return flow_->done(); }
    bool ended() const { return ended_; }
    double time() const { return time_; }                // the last moment's, seconds
    SessionPrompt prompt() const { return shown_; }      // what the session shows now
    bool paused() const { return dropouts_.paused(); }
    const std::string& pausedFor() const { return dropouts_.pausedFor(); }  // the missing devices, by role
    // Each device's latest pose, by device index (nothing before it was first seen).
    const std::vector<std::optional<Pose>>& latest() const { return latest_; }
    // The spot placed for the walk-in (placeWalkinSpot), once step 4 has begun.
    const std::optional<WalkinSpot>& placedSpot() const { return placedSpot_; }

    // Without writeTo: everything recorded. With it: the header and the events.
    const Recording& recording() const { return recording_; }
    const StepTimes& stepTimes() const { return times_; }  // when each step ended
    const std::vector<std::pair<double, SessionPrompt>>& prompts() const { return prompts_; }  // when each appeared
    const std::vector<ExerciseTime>& exercises() const { return exercises_; }  // 2a, 2b, 2c as they ran
    // The first prompt (the T-pose, or redoing step 4 the walk-in) to the walk-in press, pauses
    // left out; 0 until done.
    double calibrationSeconds() const { return calibrationSeconds_; }
    int pauses() const { return dropouts_.pauses(); }
    double pausedSeconds() const { return dropouts_.pausedSeconds(); }

private:
    void showPrompt(double t);
    void record(const Frame& frame);
    void record(const RecordingEvent& event);  // into the recording and the flow
    void placeWalkinSpot(double t);
    void noteStepEnds(double t);
    void say(const std::string& line) const;

    LiveCalibrationOptions o_;
    CalibrationLog say_;
    Recording recording_;
    std::optional<RecordingWriter> writer_;
    std::unique_ptr<CalibrationFlow> flow_;
    DropoutWatch dropouts_;
    std::vector<std::optional<Pose>> latest_;
    std::optional<WalkinSpot> placedSpot_;
    StepTimes times_;
    std::vector<std::pair<double, SessionPrompt>> prompts_;
    std::vector<ExerciseTime> exercises_;
    SessionPrompt shown_ = SessionPrompt::None;
    CalibrationStep step_ = CalibrationStep::TPose;  // the step whose end is noted next
    double time_ = 0, stepEntered_ = 0, pausedAtEntry_ = 0, tposePrompt_ = -1, doneAt_ = -1;
    double calibrationSeconds_ = 0;
    bool ended_ = false;
};

}  // namespace fa
