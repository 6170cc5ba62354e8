#pragma once
// The fixture of the headless headset session's command-line tests (xr_cli_test.cpp,
// xr_runtimes_test.cpp): `session --xr --headless` on the simulator runtime, through the
// loader with the core validation layer.
#include <gtest/gtest.h>

#include <string>

#include "command_support.h"
#include "profile.h"
#include "test_support.h"
#include "xr_test_support.h"

namespace fa {

class XrCli : public testing_support::ScratchDirTest {
protected:
    testing_support::CommandResult run(const std::string& args, const std::string& tag) {
        return testing_support::runFittedAvatars(args, dir, tag);
    }
    // `session --xr --headless --out live` on the simulator runtime playing `recording` (its
    // built-in user when empty), the environment variable `name` (if any) set to `value` for
    // this run only.
    testing_support::CommandResult headlessSession(const std::string& recording, const char* name = nullptr,
                                                   const std::string& value = "") {
        testing_support::useSimulatorRuntime(dir / "validation.txt", recording);
        testing_support::ScopedEnv env;
        if (name) env.set(name, value);
        return run("session --xr --headless --out " + path("live"), "session");
    }
    void expectNoValidationMessages(const testing_support::CommandResult& r) {
        testing_support::expectNoXrValidationMessages(dir / "validation.txt", r.out, r.err);
    }
};

inline void expectSameMeasurements(const Profile& a, const Profile& b, double tolerance, const char* what) {
    const Measurements &x = a.measurements, &y = b.measurements;
    const std::pair<const char*, std::pair<double, double>> fields[] = {
        {"eye height", {x.eyeHeight, y.eyeHeight}},
        {"root height", {x.rootHeight, y.rootHeight}},
        {"left foot height", {x.leftFootHeight, y.leftFootHeight}},
        {"right foot height", {x.rightFootHeight, y.rightFootHeight}},
        {"left arm", {x.armLengthLeft, y.armLengthLeft}},
        {"right arm", {x.armLengthRight, y.armLengthRight}},
        {"leg", {x.legLength, y.legLength}},
        {"torso", {x.torsoLength, y.torsoLength}},
        {"neck", {x.neckLength, y.neckLength}},
        {"eyes", {x.eyesLength, y.eyesLength}},
        {"shoulder width", {x.shoulderWidth, y.shoulderWidth}},
    };
    for (const auto& [name, v] : fields) EXPECT_NEAR(v.first, v.second, tolerance) << what << ": " << name;
    EXPECT_LT(glm::length(a.joints.leftShoulder - b.joints.leftShoulder), tolerance) << what;
    EXPECT_LT(glm::length(a.joints.rightShoulder - b.joints.rightShoulder), tolerance) << what;
    EXPECT_LT(glm::length(a.joints.neck - b.joints.neck), tolerance) << what;
    ASSERT_EQ(a.joints.leftHip.has_value(), b.joints.leftHip.has_value()) << what;
    if (a.joints.leftHip) {
        EXPECT_LT(glm::length(*a.joints.leftHip - *b.joints.leftHip), tolerance) << what;
        EXPECT_LT(glm::length(*a.joints.rightHip - *b.joints.rightHip), tolerance) << what;
    }
}

}  // namespace fa
