#pragma once
// `session --xr --profile P.json`: a user who calibrated before, in a new OpenXR session, goes
// straight to the exercises and the questionnaire with the profile's calibration.
//
// What the profile lets the session know about the devices. Step 1 (Algorithm 1) identified
// them from the T-pose and the profile keeps that as roles naming device ids; in the headset
// those ids are the runtime's user paths ("user_hand_left", xr_device_source.h), the same in
// every session. OpenXR gives each device its role again in the new session, and a runtime
// with role-assigned trackers keeps a tracker's role between sessions, so the profile's roles
// still name the same hardware, and its offsets (the trackers' straps) hold, as long as the
// user wears the devices as last time. Without a T-pose the session cannot re-identify them;
// it checks what it can: each role's device is in the session and of the kind that body part
// wears (refused otherwise), and, once all six are seen, that they stand as a body does (the
// waist tracker above both feet's, the left foot's on the HMD's left): a warning with the
// command that calibrates afresh where they do not.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "profile.h"
#include "recording.h"
#include "xr_exercises.h"

namespace fa {

// The profile at `path` for the headset: InputError naming the file where it cannot be read,
// has no walk-in (no tracker offsets: `session --profile P --redo 4` takes them) or no T-pose
// record (an older profile: its measured joints cannot be carried to the walk-in).
Profile readHeadsetProfile(const std::string& path);

// Each body part's device index among `devices` (the session's, UserPath order). Throws
// InputError naming the part, the id and the profile where a role's device is missing or of
// another kind than that body part wears.
PerBodyPart<int> profileDevicesIn(const Profile& profile, const std::vector<RecordedDevice>& devices,
                                  const std::string& profilePath);

// Where the exercises begin: the first moment every device of the profile has been seen
// (`latest`: each session device's last pose, by device index), at `time`. Nothing before.
std::optional<ExerciseStart> exerciseStartFromProfile(const PerBodyPart<int>& deviceOf,
                                                      const std::vector<std::optional<Pose>>& latest, double time);

// The lines warning that the devices do not stand as the profile's roles have them (empty
// where they do), each ending in the command that calibrates afresh.
std::vector<std::string> roleWarnings(const PerBodyPart<int>& deviceOf, const std::vector<std::optional<Pose>>& latest);

}  // namespace fa
