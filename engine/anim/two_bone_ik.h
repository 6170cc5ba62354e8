#pragma once
// Analytic two-bone inverse kinematics (law of cosines) for a root -> middle -> end chain:
// shoulder, elbow, wrist or hip, knee, ankle. Shaped like ozz-animation's IKTwoBoneJob: inputs
// and outputs in one small struct, Validate() and Run(), no hidden state, no allocation.
#include <array>

#include "pose.h"

namespace fa {

// Model space throughout (metres). Rotates a chain root -> middle -> end so the end reaches
// `target`, the middle joint bending toward `pole`. Bone lengths never change: a target out of
// reach straightens the chain toward it, a target too close folds the chain toward it.
struct TwoBoneIkJob {
    // Inputs.
    Vec3 root{0.0};     // current root joint position, metres, model space
    Vec3 middle{0.0};   // current middle joint position, metres, model space
    Vec3 end{0.0};      // current end joint position, metres, model space
    Vec3 target{0.0};   // where the end should go, metres, model space
    Vec3 pole{0.0};     // direction (need not be unit, not zero) toward which the middle joint
                        // bends, model space
    double soften = 1.0;  // fraction (0, 1] of full reach (|root-middle| + |middle-end|) from
                          // which extension is eased exponentially toward full reach; 1 = none

    // Outputs (set by Run(); identity and false when Validate() fails).
    Quat rootRotation{1, 0, 0, 0};    // model-space rotation to apply about `root` to the whole
                                      // chain (moves middle and end)
    Quat middleRotation{1, 0, 0, 0};  // then model-space rotation to apply about the moved
                                      // middle to the end
    bool reached = false;             // the rotated end is within 0.1 mm of `target`
    Vec3 solvedMiddle{0.0};           // where the rotations put the middle joint, metres, model
                                      // space (the input middle when Validate() fails)
    Vec3 solvedEnd{0.0};              // where they put the end joint, metres, model space

    // Finite inputs, both bones longer than zero, pole not zero, soften in (0, 1].
    bool Validate() const;
    // Returns Validate(); sets the outputs.
    bool Run();
};

// The new joint positions the job's outputs give (model space, metres): the rotations applied
// to the input joints. What a caller writing positions back, and the tests, use.
struct TwoBoneIkPositions {
    Vec3 middle{0.0};  // metres, model space
    Vec3 end{0.0};     // metres, model space
};
TwoBoneIkPositions applyTwoBoneIk(const TwoBoneIkJob& job);

// Runs four jobs (the pose solver's arms and legs): the outputs each job's Run() gives, to
// rounding. With AVX2 (engine/anim/cpu_dispatch.h) the four are solved side by side in the lanes of
// one register (engine/anim/two_bone_ik_x4.cpp); elsewhere one after another.
void runTwoBoneIkJobs(std::array<TwoBoneIkJob, 4>& jobs);

}  // namespace fa
