#pragma once
// The guided session in a desktop window (cli.md: "with no runtime it runs in a desktop window
// with the built-in simulated user"): GLFW, the renderer's mirror or top view of the simulated
// user as the session runs, and Dear ImGui showing the prompt, the step, pauses and the log.
// Where no window can be opened (no display) it says so and runs headless instead.
#include <functional>

#include "avatar.h"
#include "guided_session.h"

namespace fa {

// `save` writes and reports the calibration when the session has ended (its exit status);
// `headless` is the fallback. FITTED_AVATARS_SIM_PACE=fast runs the simulated user 20 samples
// a window frame instead of in real time (tests).
int runDesktopSession(const GuidedSessionOptions& options, const CalibrationLog& print,
                      const std::function<int(const GuidedSessionResult&)>& save, const std::function<int()>& headless,
                      const Avatar& avatar, const std::string& avatarName);

}  // namespace fa
