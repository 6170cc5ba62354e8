#pragma once
// The guided session in a desktop window with the built-in simulated user (cli.md: "with no
// runtime it runs in a desktop window with the built-in simulated user"; issue 7, "without a
// headset"): the mirror fills the window, the top-view screen sits in its corner, and a panel
// beside them says in large text what to do, with each step's progress. The simulated user
// follows the session's prompts (GuidedSession); the devices are labelled with their roles once
// step 1 has found them, step 2's captured points and growing spheres are drawn as Fig. 5 shows
// them, and after the walk-in the fitted avatar moves with the user in front of the mirror for
// the embodiment exercises (embodiment_exercises.h: free movement, the touch prompts the
// simulated user answers, the basketball game it plays) until the window is closed.
//
// Environment, for scripted runs and tests (app/README.md, "The desktop session"):
//   FITTED_AVATARS_SIM_PACE=fast           0.2 s of the simulated user per frame, not the clock's
//   FITTED_AVATARS_DESKTOP_EXIT=calibrated close the window a few frames after the profile is saved
//                                          (from a profile: after the exercises begin)
//   FITTED_AVATARS_DESKTOP_EXIT=exercises  close it a few frames after the embodiment exercises end
//   FITTED_AVATARS_DESKTOP_REDO=STEP       once calibrated, redo STEP (1, 2a, 2b, 2c, 4) as if clicked
//   FITTED_AVATARS_DESKTOP_ADJUST=K=M,...  once calibrated, the fine adjustment's sliders moved and
//                                          Save pressed (desktop_session_state.h); the others stay
//                                          where they stand (a loaded profile's own change)
//   FITTED_AVATARS_WINDOW=WxH              the window's size (default 1280x720)
//   FA_VULKAN_VALIDATION=1                 the Khronos validation layer on; any message fails the run
#include <filesystem>
#include <functional>
#include <string>

#include "avatar.h"
#include "guided_session.h"
#include "session_with_profile.h"
#include "vmc_session_stream.h"

namespace fa {

// Before step 1 the panel offers the avatars (the ten presets or a file; `avatar`, named
// `avatarName`, chosen to begin with), starting by itself after 10 s untouched; once
// calibrated, a step to redo, which runs in the window from the saved profile and saves again.
// `save` writes and reports each calibration once it has ended, with the avatar chosen (its
// status is the session's); `headless` is the fallback where no window can be opened (no display, no Vulkan
// device that presents), said so on stdout. Closing the window before calibration ends saves
// nothing and gives 1. The questionnaire's answers, once given, are added to
// `out`/questionnaire.csv (recordResponse: atomically, the same participant and condition
// replacing an earlier row). `vmc` is sent each frame drawn (DesktopSessionState::streamTo).
// Throws InputError for a bad FITTED_AVATARS_WINDOW.
int runDesktopSession(const GuidedSessionOptions& options, const CalibrationLog& print,
                      const std::function<int(const GuidedSessionResult&, const Avatar&, const std::string&)>& save,
                      const std::function<int()>& headless, const Avatar& avatar, const std::string& avatarName,
                      const std::filesystem::path& out, VmcSessionStream& vmc);

// `session --desktop --profile FILE` (and `session --profile FILE` where there is a display):
// the same window with no calibration (cli.md: "--profile skips calibration and goes to the
// exercises"). It prints the profile as the headless profile session does, offers the avatars,
// fits the one chosen from the profile, and the simulated user of `user` (its body and seed),
// wearing the profile's devices, does the exercises and the questionnaire (added to
// out/questionnaire.csv); the fine adjustment's sliders start from the profile's adjustment
// and Save rewrites FILE atomically, as `adjust` does. A profile the exercises cannot drive
// the avatar with (no walk-in, or no T-pose record: whyNoExercisesInWindow) is said so, with
// the command that mends it, and the headless profile session runs instead; so it does where
// no window opens. The window's redo is not offered: `--profile FILE --redo STEP` redoes a
// step of FILE headless. InputError for a profile that cannot be read.
int runDesktopProfileSession(const ProfileSessionOptions& options, const GuidedSessionOptions& user,
                             const CalibrationLog& print, VmcSessionStream& vmc);

}  // namespace fa
