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

// A device out of tracking for a while (a controller behind the back, a tracker's battery):
// the session must pause and resume (issue 7).
struct SimOutage {
    BodyPart part = BodyPart::Head;
    double start = 0;    // seconds
    double seconds = 0;  // how long the device has no rows
};

struct SimulationOptions {
    double jitterMetres = 0.00025;     // per axis, standard deviation
    double jitterRadians = 0.0009;     // about 0.05 degrees
    double dropProbability = 0.002;    // per device and sample, starts a dropout of 1-5 samples
    double rate = 90.0;                // Hz, nominal
    // Where the user ends up relative to the walk-in spot, stage space (default: up to 1 cm
    // off at random, as people stand).
    std::optional<Vec3> walkinMisalignment;
    std::vector<SimOutage> outages;    // besides the random dropouts
};

// The same seed gives the same person in the same place with the same devices in every
// script, so a calibration recording and exercise recordings belong together.
Simulation simulate(SimScript script, const SimulatedBody& body, std::uint64_t seed,
                    const SimulationOptions& options = {});

// The simulated user's devices sample by sample, for a session that runs live (the user's
// body comes from outside, e.g. a PromptedSimUser): the same person, place, device ids and row
// order as `simulate` gives for the seed, the calibration script's style, the same noise,
// dropouts and uneven sample times.
class SimulatedDeviceStream {
public:
    SimulatedDeviceStream(const SimulatedBody& body, std::uint64_t seed, const SimulationOptions& options = {});

    const std::vector<RecordedDevice>& devices() const { return recording_.devices; }
    const SimPlacement& placement() const { return placement_; }
    const SimStyle& style() const { return style_; }
    // A recording with the metadata and devices, no frames yet (wrist offset, walk-in spot).
    const Recording& header() const { return recording_; }
    const PerBodyPart<std::string>& ids() const { return ids_; }

    double nextTime();  // the next sample time: 90 Hz with jitter and missed frames
    // The devices that report at `time` with `state`; the truth of that moment beside it. The
    // first state with a trigger down fills calibrationTruth() (step 1's moment).
    Frame frame(double time, const SimBodyState& state, SimJoints& out_joints);
    const std::optional<CalibrationTruth>& calibrationTruth() const { return truth_; }

private:
    SimulatedBody body_;
    SimulationOptions options_;
    SimPlacement placement_;
    SimStyle style_;
    PerBodyPart<std::string> ids_;
    std::vector<int> rowOrder_, deviceOfPart_;
    Recording recording_;
    std::mt19937_64 rng_;
    double time_ = -1;
    std::array<int, kBodyPartCount> dropping_{};
    std::array<bool, 2> lastTrigger_{};
    std::array<double, 2> lastEdge_{-1e9, -1e9};
    std::optional<CalibrationTruth> truth_;
};

// The truth in the form of `animate`'s JOINTS.csv (time,joint,x,y,z).
std::string formatTruthJoints(const std::vector<SimTruthFrame>& truth);

}  // namespace fa
