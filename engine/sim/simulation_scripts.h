#pragma once
// The simulated user's exercises: for each script, the body state at any time. Each user
// (seed) moves in their own style: circle speed and size, how fast they widen, how far they
// turn the head.
#include <optional>
#include <random>
#include <string>

#include "simulated_user.h"

namespace fa {

enum class SimScript { Calibration, Arms, Legs, Free };
std::optional<SimScript> parseSimScript(const std::string& name);
const char* simScriptName(SimScript script);

// Where the user stands in the stage and where the walk-in avatar waits.
struct SimPlacement {
    Vec3 origin{0.0};     // body-frame origin, stage space, y = 0
    double yaw = 0;       // radians about +Y; 0 faces -Z
    Vec3 walkinSpot{0.0}; // floor point under the avatar's hips
    double walkinYaw = 0;
    Vec3 walkinMisalignment{0.0};  // where the user actually ends, relative to the spot
};

struct SimStyle {
    double circleHz = 0.55;
    double circleStartDeg = 10, circleEndDeg = 40, circleGrowSeconds = 7;
    double circleTiltDeg = 8, circleElevationDeg = 0;
    double headPitchDeg = 35, headYawDeg = 50;
    double legSwingDeg = 30, legAbductDeg = 35;
    double squatDepth = 0.30;
    double swayPhase = 0;
    int pressHand = 1;  // which controller presses the trigger
};

SimStyle randomStyle(std::mt19937_64& rng);

// Seconds of each phase of the calibration script, for tests and the README.
struct CalibrationTimeline {
    double tposePress = 2.6;
    double armCirclesStart = 3.0, armCirclesEnd = 23.0;
    double headStart = 24.0, headEnd = 48.0;
    double leftLegStart = 49.0, leftLegEnd = 59.0, rightLegStart = 60.0, rightLegEnd = 70.0;
    double walkStart = 71.0, walkEnd = 76.0;
    double walkinPress = 77.5, end = 78.5;
};

double scriptDuration(SimScript script);
SimBodyState scriptState(SimScript script, const SimulatedBody& body, const SimStyle& style,
                         const SimPlacement& place, double t);

}  // namespace fa
