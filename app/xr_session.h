#pragma once
// `session --xr --headless`: the calibration flow live through the OpenXR loader.
#include <filesystem>
#include <string>

namespace fa {

struct XrSessionOptions {
    std::filesystem::path out;  // receives recording.csv and profile.json
    std::string avatarName;     // the avatar fitted in step 3
};

// Exit status: 0 calibrated, 1 no runtime / the runtime failed / the session ended before
// calibration did (one line on stderr naming the XrResult or the step).
int runXrHeadlessSession(const XrSessionOptions& options);

}  // namespace fa
