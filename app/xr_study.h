#pragma once
// `study --xr [--headless]`: one participant's part of the study (study_session.h) in one OpenXR
// session, over the study's core (study_run.h). The four conditions in the participant's
// Latin-square row, each the headset's exercises (xr_exercises.h) with the condition's avatar
// fitted as it says, then the embodiment questionnaire on the headset panel
// (xr_questionnaire.h), answered by pointing and filed into the study's CSV with the
// participant, the order, the condition and the avatar (the core's row, as the headless and
// desktop study file theirs, so one CSV mixes them).
//
// The clock (headset_exercises.h): condition 1's exercises begin as `session --xr --profile`'s
// do, at the first frame every device of the profile is tracked; condition k+1's at the frame
// the panel takes the click on condition k's "done", the room and the mirror placed for the
// root tracker and the HMD then. The simulator runtime's user (FITTED_AVATARS_SIM_CONDITIONS,
// sim_conditions.h) keeps the same rule, so its script meets each condition's prompts.
#include <filesystem>
#include <string>

#include "study_session.h"

namespace fa {

// `participant.profile` is the headset's (readHeadsetProfile: it has the walk-in and the
// T-pose record), read from `profilePath`; its roles are checked against the runtime's devices
// (InputError naming the part and the device where they do not fit). DA's avatar goes to
// `dir`, every answer to `csv` (recordResponse). Exit status: 0 when all four questionnaires
// were answered, 1 when there is no runtime, the runtime failed, it offers no trackers, or the
// session ended before the last questionnaire was answered (each as one line on stderr, as
// `session --xr` says them).
// Rendered (`headless` false) each eye is drawn through the renderer's graphics plugin, the
// condition's avatar on the user in the mirror (the plugin's avatar switched as each condition
// begins) and the panel drawn beside it; no spectator window. Exit 1 too where
// FA_VULKAN_VALIDATION is set and the validation layer reported anything.
// springBones: the avatars' spring bones swing in the mirror (--spring-bones).
int runXrStudy(const StudyParticipant& participant, const std::string& profilePath, const std::filesystem::path& csv,
               const std::filesystem::path& dir, bool headless, bool springBones);

}  // namespace fa
