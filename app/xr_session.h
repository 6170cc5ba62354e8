#pragma once
// `session --xr [--headless]`: the calibration flow live through the OpenXR loader, drawn in the
// headset (XR_KHR_vulkan_enable2, the renderer's graphics plugin) or headless (XR_MND_headless).
#include <filesystem>
#include <string>

namespace fa {

struct XrSessionOptions {
    std::filesystem::path out;  // receives recording.csv, profile.json and, rendered, questionnaire.csv
    std::string avatarName;     // the avatar fitted in step 3
    bool headless = true;       // false: rendered for each eye
    bool spectator = true;      // rendered: the desktop window beside the headset, where a display exists
};

// Rendered, a panel beside the mirror guides the calibration and then asks the embodiment
// questionnaire, answered by pointing a controller (xr_questionnaire.h); the session ends once
// it is answered (or when the runtime ends it). Exit status: 0 calibrated, 1 no runtime / the runtime failed / the session ended before
// calibration did / no Vulkan device / (FA_VULKAN_VALIDATION set) the Vulkan validation layer
// reported something (one line on stderr naming the XrResult, the VkResult or the step).
int runXrSession(const XrSessionOptions& options);

}  // namespace fa
