#pragma once
// The project's instrument: a simulated user performing a script, recorded as the six devices
// would report it (recording-v1.md) with what real tracking adds: sub-millimetre jitter,
// dropped samples, uneven sample times, device ids in no particular order. Alongside, the
// truth: every joint at every sample, and what calibration should find.
#include <cstdint>
#include <optional>
#include <vector>

#include "profile.h"
#include "recording.h"
#include "simulation_scripts.h"

namespace fa {

struct SimTruthFrame {
    double time = 0;
    SimJoints joints;
};

// What a perfect calibration would measure (session-flow.md, "Ground truth").
struct CalibrationTruth {
    double tposeTime = 0;             // step 1's trigger press
    PerBodyPart<std::string> roles;   // the device ids by body part
    SimJoints tposeJoints;            // every joint at the T-pose
    Vec3 neckCentre{0.0};             // head-neck centre of rotation at the T-pose
    Vec3 headCentreInHmd{0.0};        // C_head: the neck pivot on the HMD's XZ plane, HMD frame
    std::array<Vec3, 2> hipInRoot{};  // hip joint centres in the root tracker's frame
    std::array<double, 2> armLength{};  // shoulder centre to wrist point, straight
    double eyeHeight = 0;             // the HMD's true height at the T-pose
};

struct Simulation {
    Recording recording;
    std::vector<SimTruthFrame> truth;  // one per recording frame time
    CalibrationTruth calibration;      // meaningful for the calibration script
};

struct SimulationOptions {
    double jitterMetres = 0.00025;     // per axis, standard deviation
    double jitterRadians = 0.0009;     // about 0.05 degrees
    double dropProbability = 0.002;    // per device and sample, starts a dropout of 1-5 samples
    double rate = 90.0;                // Hz, nominal
    // Where the user ends up relative to the walk-in spot, stage space (default: up to 1 cm
    // off at random, as people stand).
    std::optional<Vec3> walkinMisalignment;
};

// The same seed gives the same person in the same place with the same devices in every
// script, so a calibration recording and exercise recordings belong together.
Simulation simulate(SimScript script, const SimulatedBody& body, std::uint64_t seed,
                    const SimulationOptions& options = {});

// The truth in the form of `animate`'s JOINTS.csv (time,joint,x,y,z).
std::string formatTruthJoints(const std::vector<SimTruthFrame>& truth);

}  // namespace fa
