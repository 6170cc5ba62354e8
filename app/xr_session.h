#pragma once
// `session --xr [--headless]`: the calibration flow live through the OpenXR loader, drawn in the
// headset (XR_KHR_vulkan_enable2, the renderer's graphics plugin) or headless (XR_MND_headless).
#include <filesystem>
#include <optional>
#include <string>

namespace fa {

class VmcSessionStream;

// The participant the headset's questionnaire is filed under when `session --xr` is given no
// --participant.
inline constexpr const char* kHeadsetParticipant = "headset";

struct XrSessionOptions {
    std::filesystem::path out;  // receives recording.csv, profile.json and, rendered, questionnaire.csv
    std::string avatarName;     // the avatar fitted in step 3
    // No --avatar: the headset offers the ten presets while step 1 waits (xr_chooser.h),
    // starting on avatarName. Not with a profile (it goes straight to the exercises).
    bool chooseAvatar = false;
    bool headless = true;       // false: rendered for each eye
    bool spectator = true;      // rendered: the desktop window beside the headset, where a display exists
    // A profile from an earlier calibration: no calibration, the exercises and the questionnaire
    // with it (xr_profile_start.h); no recording.csv nor profile.json then.
    std::optional<std::filesystem::path> profile;
    std::string participant = kHeadsetParticipant;  // questionnaire.csv's participant column
    bool springBones = true;    // --spring-bones: the avatar's hair and skirts swing in the mirror
    VmcSessionStream* vmc = nullptr;  // --vmc: sent once a frame while focused (vmc_session_stream.h)
};

// A panel beside the mirror (drawn, or headless laid out and clicked undrawn) guides the
// calibration and, after the exercises, asks the embodiment questionnaire, answered by
// pointing a controller (xr_questionnaire.h); the session ends once it is answered (or when the
// runtime ends it). Exit status: 0 calibrated (or, --profile, the exercises begun), 1 no
// runtime / the runtime failed / the session ended before calibration did (before the
// profile's devices were tracked) / no Vulkan device / (FA_VULKAN_VALIDATION set) the Vulkan
// validation layer reported something (one line on stderr naming the XrResult, the VkResult or
// the step). InputError for a bad --profile, or one naming devices this session lacks.
int runXrSession(const XrSessionOptions& options);

}  // namespace fa
