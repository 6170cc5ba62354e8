#pragma once
// The profile a returning user brings to the headset: the simulator runtime's user 1 calibrated
// in a headless `session --xr` of its own, answering nothing, so its roles are the runtime's
// device ids. For the tests that start from a profile (--profile, study --xr).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "command_support.h"
#include "xr_test_support.h"

namespace fa::testing_support {

// Calibrates into dir/calibrated/profile.json and returns that path; the calibration's own
// validation log is dir/validation_calibrate.txt, and must stay empty.
inline std::string calibratedHeadsetProfile(const std::filesystem::path& dir) {
    useSimulatorRuntime(dir / "validation_calibrate.txt");
    const std::string out = (dir / "calibrated").string();
    const CommandResult r = [&] {
        const ScopedEnv noAnswers("FITTED_AVATARS_SIM_ANSWERS", "none");
        return runFittedAvatars("session --xr --headless --out " + out, dir, "calibrate");
    }();
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(validationMessages(dir / "validation_calibrate.txt"), "");
    return out + "/profile.json";
}

}  // namespace fa::testing_support
