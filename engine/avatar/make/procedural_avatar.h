#pragma once
// The study's ten avatars (seed paper §4.1) and any other body given by its proportions: a
// Mixamo-named skeleton in a T-pose and a skinned body mesh, in humanoid.h's model space
// (metres, +Y up, facing -Z with the right hand toward +X, floor at y = 0, hips joint at
// x = z = 0). `fitted-avatars make-avatar` writes them as glTF binaries (glb_writer.h).
//
// The paper made its avatars with MakeHuman and rigged them with Mixamo; we make them from
// numbers so that every proportion the evaluation varies is known exactly:
//   SA    the Standard Avatar: the Vitruvian Man's rules. The shoulders' outer breadth is a
//         quarter of the stature, which puts the shoulder joints a fifth of it apart (each
//         deltoid is a fortieth of the stature thick); the navel divides the stature by the
//         golden ratio (navel height = 0.618 H), with the hip joints 0.09 H below the navel.
//   N_SA  SA with the shoulder joints 15% closer together; W_SA 15% further apart.
//   L_LA  SA with the legs (hip joint height) 8% longer at the same stature and eye height,
//         so the torso is shorter; S_LA 8% shorter legs and a longer torso.
// Males are 1.75 m tall and females 1.63 m (adult means in Europe and North America).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "avatar.h"

namespace fa {

enum class BodyGender { Male, Female };

// Every length in metres, model space, rest pose (a T-pose: arms straight along ±X, legs
// straight down). Girths are circumferences of the body surface. The skeleton takes its joints
// from the lengths; the mesh takes its shape from the lengths and the girths.
struct AvatarProportions {
    BodyGender gender = BodyGender::Male;  // shape details: chest, waist, hips, hair
    double stature = 0;         // floor to the top of the head (the HeadTop_End joint)
    double eyeHeight = 0;       // floor to the eye joints (LeftEye, RightEye)
    double headHeight = 0;      // top of the head to the chin
    double neckLength = 0;      // Neck joint (base of the neck) to Head joint (skull base)
    double shoulderWidth = 0;   // between the shoulder joints (LeftArm and RightArm)
    double hipWidth = 0;        // between the hip joints (LeftUpLeg and RightUpLeg)
    double legLength = 0;       // height of the hip joints above the floor
    double thighShinRatio = 0;  // hip-to-knee over knee-to-ankle (no unit)
    double upperArmLength = 0;  // shoulder joint to elbow joint
    double forearmLength = 0;   // elbow joint to wrist joint
    double handLength = 0;      // wrist joint to the tip of the middle finger
    double footLength = 0;      // heel to the tip of the toes
    double torsoDepth = 0;      // chest, front to back
    double waistWidth = 0;      // across the waist, side to side
    double pelvisWidth = 0;     // across the hips (the widest part of the pelvis), side to side
    double neckGirth = 0;
    double upperArmGirth = 0;   // at the biceps
    double forearmGirth = 0;    // at its widest, below the elbow
    double wristGirth = 0;
    double thighGirth = 0;      // at the top of the thigh
    double calfGirth = 0;       // at its widest
    double ankleGirth = 0;      // above the ankle bones
};

// The ten preset names, in the order of cli.md: SA_male, N_SA_male, W_SA_male, L_LA_male,
// S_LA_male, then the same five with _female.
const std::vector<std::string>& presetNames();
// The preset's proportions, or nothing for a name that is not a preset.
std::optional<AvatarProportions> presetProportions(const std::string& name);
// SA's rules (above) for a gender at a stature.
AvatarProportions standardProportions(BodyGender gender, double stature);

// A proportions file: a JSON object whose fields are the snake_case names of the struct's
// ("eye_height", "shoulder_width", ...; "gender" is "male" or "female"), every one optional.
// The fields left out come from SA_male, or from SA_female when "gender" is "female", scaled to
// "stature" when it is given. Unknown fields, values that are not finite numbers and
// proportions no body can have are refused with an InputError naming the file and the field.
AvatarProportions readProportions(const std::filesystem::path& path);
AvatarProportions parseProportions(const std::string& json, const std::string& sourceName);
// The proportions file's fields, in the struct's order, for the reader, the checks and --help.
// Lengths and girths must lie within [minOfStature, maxOfStature] times the stature; stature
// itself within [1.0, 2.5] m, thigh_shin_ratio within [0.5, 2].
struct ProportionField {
    const char* key;                    // "shoulder_width"
    double AvatarProportions::*member;  // &AvatarProportions::shoulderWidth
    const char* meaning;                // "between the shoulder joints (LeftArm, RightArm)"
    double minOfStature, maxOfStature;
};
const std::vector<ProportionField>& proportionFields();

// Why the proportions cannot make a body ("shoulder_width: must be between 0.1 and 0.35 of the
// stature"), naming the field as the file does; nothing when they can.
std::optional<std::string> proportionsFault(const AvatarProportions& p);

// The avatar: 67 Mixamo-named joints (Hips, Spine, Spine1, Spine2, Neck, Head, HeadTop_End,
// LeftEye, RightEye, LeftShoulder, LeftArm, LeftForeArm, LeftHand, LeftHandThumb1..4, Index,
// Middle, Ring and Pinky 1..4, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, LeftToe_End and the
// Right twins), every rest rotation the identity, Skeleton::bone filled, the eye height from
// the eye joints; one skinned body of about 25 000 triangles in four materials (skin, shirt,
// trousers, and a dark one for hair, eyes and shoes), at most four joints per vertex.
// Throws InputError naming `name` and the field when proportionsFault finds one.
Avatar makeProceduralAvatar(const AvatarProportions& p, const std::string& name);

// The skeleton alone (what makeProceduralAvatar puts in the avatar), for callers that need no
// mesh; the same checks.
Skeleton makeProceduralSkeleton(const AvatarProportions& p, const std::string& name);

}  // namespace fa
