#include "app_environment.h"

#include <cstdlib>

namespace fa {
namespace {

std::string variable(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

}  // namespace

bool vulkanValidationRequested() {
    const std::string v = variable("FA_VULKAN_VALIDATION");
    return !v.empty() && v != "0";
}

bool displayAvailable() { return !variable("DISPLAY").empty() || !variable("WAYLAND_DISPLAY").empty(); }

const char* appHookName(AppHook hook) {
    switch (hook) {
        case AppHook::Window: return "FITTED_AVATARS_WINDOW";
        case AppHook::DesktopExit: return "FITTED_AVATARS_DESKTOP_EXIT";
        case AppHook::DesktopRedo: return "FITTED_AVATARS_DESKTOP_REDO";
        case AppHook::DesktopAdjust: return "FITTED_AVATARS_DESKTOP_ADJUST";
        case AppHook::StudyAnswers: return "FITTED_AVATARS_STUDY_ANSWERS";
        case AppHook::XrPanel: return "FITTED_AVATARS_XR_PANEL";
        case AppHook::SimSeed: return "FITTED_AVATARS_SIM_SEED";
        case AppHook::SimPace: return "FITTED_AVATARS_SIM_PACE";
        case AppHook::SimDropout: return "FITTED_AVATARS_SIM_DROPOUT";
        case AppHook::ExerciseSeed: return "FITTED_AVATARS_EXERCISE_SEED";
    }
    return "";
}

std::string appHook(AppHook hook) { return variable(appHookName(hook)); }

std::string loaderVariable(LoaderVariable v) {
    switch (v) {
        case LoaderVariable::RuntimeJson: return variable("XR_RUNTIME_JSON");
        case LoaderVariable::ConfigHome: return variable("XDG_CONFIG_HOME");
        case LoaderVariable::Home: return variable("HOME");
        case LoaderVariable::ConfigDirs: return variable("XDG_CONFIG_DIRS");
    }
    return "";
}

}  // namespace fa
