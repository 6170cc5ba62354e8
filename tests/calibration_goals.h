#pragma once
// The worst-case accuracy goals (README, "Accuracy"), one copy for every test that
// checks a calibrated profile against the simulated truth: shoulder centres within 2 cm, arms
// and neck within 1.5 cm, eye height within 3 mm, hip centres within 1 cm.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "calibration_truth.h"

namespace fa::testing_support {

constexpr double kShoulderTolerance = 0.02;  // metres
constexpr double kArmTolerance = 0.015;
constexpr double kNeckTolerance = 0.015;
constexpr double kEyeTolerance = 0.003;
constexpr double kHipTolerance = 0.01;

enum class HipGoal { Unchecked, Checked };  // the hip centres are measured only where step 3 ran

// Each error of `e` within its goal; `name` says which case failed.
inline void expectWithinGoals(const CalibrationErrors& e, const std::string& name, HipGoal hips) {
    EXPECT_TRUE(e.rolesRight) << name;
    for (int side = 0; side < 2; ++side) {
        EXPECT_LT(e.shoulderCentre[side], kShoulderTolerance) << name << " side " << side;
        EXPECT_LT(std::abs(e.armLength[side]), kArmTolerance) << name << " side " << side;
        if (hips == HipGoal::Unchecked) continue;
        ASSERT_TRUE(e.hipCentre[side]) << name;
        EXPECT_LT(*e.hipCentre[side], kHipTolerance) << name << " side " << side;
    }
    EXPECT_LT(e.neckCentre, kNeckTolerance) << name;
    EXPECT_LT(std::abs(e.eyeHeight), kEyeTolerance) << name;
}

}  // namespace fa::testing_support
