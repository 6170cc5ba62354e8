#pragma once
// Every environment variable the program reads, in one place: the Vulkan validation switch,
// whether there is a display, and the test hooks of the window, the study and the headset
// session. Each is read when asked, not kept: the in-process tests set them between calls.
// The simulator runtime, a separate binary, reads its own (engine/xr_simulator/sim_environment.cpp,
// into engine/xr_simulator/user/sim_environment.h).
// app/README.md lists them ("Environment").
#include <string>

namespace fa {

// FA_VULKAN_VALIDATION set, not empty and not 0: the Khronos validation layer on, and any
// warning or error it reports a failure.
bool vulkanValidationRequested();

// DISPLAY or WAYLAND_DISPLAY set: a window may be opened.
bool displayAvailable();

enum class AppHook {
    Window,         // FITTED_AVATARS_WINDOW=WxH: the desktop window's size
    DesktopExit,    // FITTED_AVATARS_DESKTOP_EXIT=calibrated|exercises: the window closes itself then
    DesktopRedo,    // FITTED_AVATARS_DESKTOP_REDO=STEP: once calibrated, redo STEP as if clicked
    DesktopAdjust,  // FITTED_AVATARS_DESKTOP_ADJUST=FIELD=CM,...: a scripted fine adjustment
    StudyAnswers,   // FITTED_AVATARS_STUDY_ANSWERS=simulated: the window's questionnaire answers itself
    XrPanel,        // FITTED_AVATARS_XR_PANEL=off: no panel in the headset
    SimSeed,        // FITTED_AVATARS_SIM_SEED=N: which simulated user (the runtime reads it too)
    SimPace,        // FITTED_AVATARS_SIM_PACE=fast: the window's simulated user as fast as it draws (and the headless --vmc session)
    SimDropout,     // FITTED_AVATARS_SIM_DROPOUT=ROLE:START:SECONDS,...: the simulated user's outages
    ExerciseSeed,   // FITTED_AVATARS_EXERCISE_SEED=N: the exercises' prompts (the runtime reads it too)
};

// The hook's text as set, "" when unset.
std::string appHook(AppHook hook);
// Its variable's name, for messages.
const char* appHookName(AppHook hook);

// The OpenXR loader's own variables, which say where it finds its runtime: the headset probe's
// (xr::LoaderSearch, engine/xr/xr_runtime_probe.h) before the session chooses its surface.
enum class LoaderVariable { RuntimeJson, ConfigHome, Home, ConfigDirs };
// Its text as set, "" when unset (XR_RUNTIME_JSON, XDG_CONFIG_HOME, HOME, XDG_CONFIG_DIRS).
std::string loaderVariable(LoaderVariable variable);

}  // namespace fa
