#pragma once
// The session's rule for devices that drop out of tracking (issue 7; app/README.md, "The guided
// session"): a device with no row for longer than a moment pauses the session, which says which
// device is missing (by role once step 1 gave roles, by kind before), and resumes when every
// device reports again. The pause and the resume are `pause`/`resume` events that the session
// writes into its recording and hands to the calibration flow, which leaves the frames between
// them out, so `calibrate` on the recording reaches the session's profile. The live calibration
// (live_calibration.h) applies it for every surface, and so does the exercises' core (exercise_run.h).
#include <optional>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "recording.h"

namespace fa {

// How long a device may go without a row before the session pauses: longer than the simulated
// user's own dropouts (at most five samples) and a real device's moment behind the user's back.
inline constexpr double kDropoutSeconds = 0.25;

class DropoutWatch {
public:
    // Every device counts as seen at time 0 (the session's start), so one that never reports
    // pauses the session after dropoutSeconds.
    DropoutWatch(size_t deviceCount, double dropoutSeconds);

    // The device reported at `time` (seconds, the session's clock).
    void seen(int device, double time);
    // At `time`, after that time's frame went to the flow: the `pause` or `resume` event the
    // session must write and hand to the flow (in that order), or nothing. The line the
    // session shows goes to `say` ("session paused at 4.25 s: the left controller (...) is not
    // tracked; waiting for it").
    std::optional<RecordingEvent> check(double time, const std::vector<RecordedDevice>& devices,
                                        const std::optional<TrackerIdentification>& roles, const CalibrationLog& say);

    bool paused() const { return paused_; }
    const std::string& pausedFor() const { return pausedFor_; }  // the missing devices, by role
    double pausedSince() const { return pauseStart_; }           // seconds, while paused
    int pauses() const { return pauses_; }
    double pausedSeconds() const { return pausedSeconds_; }     // of the pauses that ended

private:
    double dropoutSeconds_;
    std::vector<double> lastSeen_;  // seconds, by device index
    bool paused_ = false;
    std::string pausedFor_;
    double pauseStart_ = 0, pausedSeconds_ = 0;
    int pauses_ = 0;
};

// "the left controller (LHR-1A2B3C4D)": a device by its role once step 1 (or the profile)
// gave it one, else by its kind.
std::string deviceByRole(const std::vector<RecordedDevice>& devices, const std::optional<TrackerIdentification>& roles,
                         int device);

}  // namespace fa
