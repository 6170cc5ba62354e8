#pragma once
#include <cstdint>
// The simulated user after its calibration: it stays in the headset and answers the
// embodiment questionnaire on the session's panel (panel_layout.h) by pointing, as a person
// would: for each item in turn it raises its right controller in front of its chest, aims
// the controller's aim ray at the answer's button, pulls the trigger and lets go, then does
// the same on "done". The frames are added after the calibration's, so the runtime plays them
// as it plays the recording (realtime or fast) and ends the session after them.
#include <array>
#include <optional>
#include <string>

#include "sim_playback.h"

namespace fa::xrsim {

// The simulator's display, 90 Hz: a frame of the scripted user's movements.
inline constexpr std::int64_t kFrameNs = 11'111'111;

// The aim pose of a controller in its grip's frame: pitched down by 40 degrees about its +X,
// the origin 5 cm ahead, about where real runtimes put the pointing ray of a VIVE wand.
inline const Pose kSimAimInGrip{Vec3(0, 0, -0.05), glm::angleAxis(-0.7, Vec3(1, 0, 0))};

// Where the simulated user holds its right controller to point at the panel: in front of the
// chest, a little right of the HMD `hmd`, level with the way it faces.
Vec3 pointingHandBefore(const Pose& hmd);

constexpr int kSimAnswerCount = 11;
using SimAnswers = std::array<int, kSimAnswerCount>;  // 1..7, in the paper's item order

// The default answers of the built-in simulated user: a fitted avatar that feels like its own
// body (little change, strong ownership and agency).
constexpr SimAnswers kDefaultSimAnswers = {2, 2, 1, 2, 2, 6, 6, 5, 7, 6, 6};

// FITTED_AVATARS_SIM_ANSWERS: `none` (no pointing), or eleven answers 1..7 separated by commas.
// Unset: the default answers for the built-in user, none for a recording from a file (a
// person's session as recorded ends where it ends). Throws InputError naming a bad item.
std::optional<SimAnswers> simAnswers(const std::string& answers, bool builtInUser);  // FITTED_AVATARS_SIM_ANSWERS's text

// Adds the pointing user's frames after the recording's last frame, with the panel placed for
// the HMD at the recording's second trigger press (the walk-in press, after which the
// session's mirror stands before that pose). A recording with fewer than two presses (the
// T-pose's and the walk-in's) did not finish the calibration: nothing is added. With
// `calibrationSkipped` (FITTED_AVATARS_SIM_START=exercises) the playback begins at the walk-in
// press, where a session with --profile begins its exercises, and the panel is placed for the
// HMD of its first frame. Returns what it did, for the log; `out_doneClick`, where given and
// the user pointed, receives the frame "done" is clicked in (appendPointingFrom).
std::string appendPointingUser(Playback& playback, const SimAnswers& answers, bool calibrationSkipped = false,
                               size_t* out_doneClick = nullptr);

// The pointing itself, after the playback's last frame, with the panel beside the mirror that
// stands before `facing`. `doneClick`: the frame the trigger is let go on "done", where the
// session's panel (ImGui) takes the click; `frames`: how many were added. Nothing (and no
// frame added) where the HMD or the right controller was never seen.
struct PointingAppended {
    size_t frames = 0;
    size_t doneClick = 0;
};
std::optional<PointingAppended> appendPointingFrom(Playback& playback, const SimAnswers& answers, const Pose& facing);

// FITTED_AVATARS_SIM_CHOOSE=PRESET (sim_chooser.cpp): before everything else the simulated user
// chooses PRESET on the session's avatar chooser (xr_chooser.h), standing as in the first
// frame: it raises its right controller, points at the preset's entry (panel_layout.h's
// chooserEntry, the panel placed for the first frame's HMD) for the chooser's dwell and a
// margin, and lowers it again, without the trigger; the whole playback then comes that much
// later, so every other variable's times still count from its own start. Unset or empty:
// nothing. Throws InputError for a name that is not a preset.
std::optional<std::string> simChoice(const std::string& choose);  // FITTED_AVATARS_SIM_CHOOSE's text
std::string prependChooserPointing(Playback& playback, const std::string& preset);

}  // namespace fa::xrsim
