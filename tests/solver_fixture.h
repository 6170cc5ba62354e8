#pragma once
// A fitted preset avatar driven by a simulated user, for the pose solver's tests and its
// benchmark: the calibration recording fits the profile and couples the preset to it (as
// `calibrate` then `animate` do), and an exercise recording gives the device poses, one set per
// frame where all six devices reported.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "avatar_coupling.h"
#include "pose_solver.h"
#include "procedural_avatar.h"
#include "simulation.h"

namespace fa::testing_support {

struct SolverFixture {
    Profile profile;
    FittedSkeleton fitted;
    std::vector<glm::dmat4> inverseBind;  // the unfitted preset's, model space
    std::unique_ptr<PoseSolver> solver;
    Vec3 wristOffset{0.0};
    std::vector<PerBodyPart<Pose>> frames;  // stage-space device poses, one per complete frame
};

inline SolverFixture makeSolverFixture(SimScript script, std::uint64_t seed, const std::string& preset) {
    SolverFixture f;
    const Simulation calibration = simulate(SimScript::Calibration, SimulatedBody{}, seed);
    f.profile = calibrateRecording(calibration.recording, {});
    const Skeleton avatar = makeProceduralSkeleton(*presetProportions(preset), preset);
    for (const glm::dmat4& m : modelTransforms(avatar)) f.inverseBind.push_back(glm::inverse(m));
    f.fitted = coupleAvatar(f.profile, avatar, preset, ScalingMethod::Fitted, WalkinMode::Measured);
    f.wristOffset = calibration.recording.wristOffset;
    f.solver = std::make_unique<PoseSolver>(f.fitted, *f.profile.offsets, f.profile, f.wristOffset);

    const Simulation exercise = simulate(script, SimulatedBody{}, seed);
    PerBodyPart<int> deviceOf{};
    for (int part = 0; part < kBodyPartCount; ++part)
        for (size_t d = 0; d < exercise.recording.devices.size(); ++d)
            if (exercise.recording.devices[d].id == f.profile.roles[part]) deviceOf[part] = static_cast<int>(d);
    for (const Frame& frame : exercise.recording.frames) {
        if (frame.samples.size() < 6) continue;
        PerBodyPart<Pose> devices;
        for (const DeviceSample& d : frame.samples)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (deviceOf[part] == d.device) devices[part] = d.pose;
        f.frames.push_back(devices);
    }
    return f;
}

}  // namespace fa::testing_support
