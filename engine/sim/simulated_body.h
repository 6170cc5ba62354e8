#pragma once
// The simulated user's body: a parametric human whose joints are known exactly, so every
// measurement of calibration can be checked against the truth. Fields are the `--body`
// JSON's (engine/README.md, "Body file"); metres.
#include <filesystem>
#include <string>

#include "pose.h"

namespace fa {

struct SimulatedBody {
    double eyeHeight = 1.62;       // standing, head level
    double neckBelowEyes = 0.11;   // head-neck centre of rotation below the eyes...
    double neckBehindEyes = 0.09;  // ...and behind them
    double shoulderHeight = 1.44;  // shoulder joint centres, arms in a T-pose
    double shoulderWidth = 0.37;   // between the shoulder joint centres
    double armLengthLeft = 0.58;   // shoulder centre to wrist, arm straight
    double armLengthRight = 0.58;
    double upperArmRatio = 0.54;   // upper arm / arm length
    double hipHeight = 0.90;       // hip joint centres
    double hipWidth = 0.18;        // between the hip joint centres
    double kneeHeight = 0.49;
    double ankleHeight = 0.068;    // 0.039 of the stature (Drillis & Contini)
    double footLength = 0.20;      // ankle to toe tip, along the floor
    // Tracker placements.
    Vec3 rootTracker{0.0, 0.10, 0.11};   // from the mid-hip point, body frame (+Z behind)
    Vec3 footTracker{0.0, -0.005, -0.07}; // from the ankle, foot frame (-Z toward the toes)
    Vec3 wristOffset{0.0, -0.01, 0.085};  // wrist point in the controller's grip frame
    // How far the shoulder joint rises with the arm raised straight up (real shoulders shrug;
    // the paper's straight-arm sphere ignores it).
    double shoulderRise = 0.015;
};

// The standard body scaled to a stature, with proportions kept (eye height 1.62 m is 1.0).
SimulatedBody scaledStandardBody(double eyeHeight);

// Reads a body file: any subset of the fields above, the rest from the standard body. Throws
// InputError naming the file and the field for bad values or implausible proportions.
SimulatedBody readSimulatedBody(const std::filesystem::path& path);
SimulatedBody parseSimulatedBody(const std::string& json, const std::string& sourceName);

}  // namespace fa
