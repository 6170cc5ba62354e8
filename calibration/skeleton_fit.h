#pragma once
// Step 3 of the paper (§3.3): the avatar's skeleton resized to the user. First a uniform scale
// by eye height; then, for the fitted method, the five chains: both legs, both arms, the
// shoulder width and the spine, and the neck so the eyes sit at the user's eye height. Bone
// ratios within each chain are kept. Only joint translations change: rest rotations stay, so
// the mesh follows through its bind matrices, each resized bone scaled along its own axis.
#include <string>
#include <vector>

#include "humanoid.h"
#include "profile.h"

namespace fa {

enum class ScalingMethod {
    Uniform,  // §3.3.1 only: the paper's baseline
    Fitted,   // §3.3.1 and §3.3.2
};
const char* scalingMethodName(ScalingMethod method);  // "uniform", "fitted"

// One resized chain, for the printout: its length in the avatar (after the uniform scale) and
// after fitting, and what it was fitted to.
struct ChainReport {
    std::string chain;    // "hip width", "left leg", "right arm", "shoulder width", "spine", "neck"
    double original = 0;  // metres, the uniformly scaled avatar
    double fitted = 0;    // metres
    std::string target;   // "L_leg", "hip joint to ankle", "L_arm left", ...
};

struct FittedSkeleton {
    Skeleton skeleton;          // the resized rest pose, same joints and humanoid map
    double uniformScale = 1;    // h(T_HMD) / h(J_eye)
    // Per joint: the factor by which the bone from this joint to its humanoid child was
    // stretched, and that bone's direction in the joint's rest frame (skinning scales the
    // joint's vertices along it). 1 where the bone kept its length.
    std::vector<double> boneStretch;
    std::vector<Vec3> boneAxis;
    std::vector<ChainReport> chains;
    bool legsFromHipJoints = false;  // step 2c's hips used, not the paper's L_leg
};

// Throws InputError when a measurement would make a chain absurd (a non-positive length).
FittedSkeleton fitSkeleton(const Skeleton& avatar, const Profile& profile, ScalingMethod method);

}  // namespace fa
