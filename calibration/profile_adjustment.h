#pragma once
// Fine adjustment after calibration (users' complaint 5 in PRIOR-ART.md): small signed changes
// to the lengths step 3 fits the avatar to, made by the user who sees the avatar in the mirror.
// A change is always counted from what calibration measured (kept in profile.adjustments), so
// adjusting twice does not add up, zero gives the measured profile back exactly, and the same
// change can be made again on a profile measured anew.
//
// What each change moves, keeping profile-v1.md's definitions true (the tracker heights and
// the eye height are what the devices saw and never change):
//   arm_length_left/right  L_arm;
//   leg_length             L_leg, and the hip joint centres (joints, hips) that much higher;
//   torso_length           both shoulder joints that much higher: L_torso grows, L_neck shrinks
//                          (the neck centre stays);
//   shoulder_width         both shoulder joints apart along their axis, half each side;
//   head_center            C_head, in the HMD's frame.
// The neck and the eyes get no change of their own: step 3 fits the neck bone so the eyes stand
// at the headset's height, so the avatar's neck is what the torso leaves, and C_neck is used by
// nothing after step 2.
#include <optional>
#include <string>

#include "humanoid.h"
#include "profile.h"

namespace fa {

// The bounds. The fitted rule's worst length error over 64 simulated users is 0.6 cm (tests/bench/README.md,
// "Accuracy") and the mirror shows a misfit of a centimetre or two; a change beyond 10 cm, or a
// fifth of the length (7 cm of a 37 cm shoulder width), is a wrong measurement, which the
// plausibility warnings name a step to redo for, not a matter of taste.
constexpr double kMaxLengthChange = 0.10;          // metres
constexpr double kMaxLengthChangeFraction = 0.20;  // of the measured length
// The head centre lies within a head of the HMD (step 2b's grid spans 20 cm by 20 cm).
constexpr double kMaxHeadCentreChange = 0.05;      // metres along each of the HMD's axes

enum class AdjustedLength { ArmLengthLeft, ArmLengthRight, LegLength, TorsoLength, ShoulderWidth };
constexpr int kAdjustedLengthCount = 5;
const char* adjustedLengthKey(AdjustedLength length);  // profile-v1.md's key: "arm_length_left", ...
double& lengthChange(AdjustmentChange& change, AdjustedLength length);
double lengthChange(const AdjustmentChange& change, AdjustedLength length);
double measuredLength(const Measurements& measured, AdjustedLength length);
// The largest change allowed either way: the smaller of 10 cm and 20 % of the measured length.
double lengthChangeBound(const Measurements& measured, AdjustedLength length);

struct AdjustmentFault {
    std::string field;    // the adjustments' key: "arm_length_left", "head_center"
    std::string message;  // "+15.0 cm is beyond the bound of 10.0 cm ..."
};
// The first change out of its bounds (or not finite) for this measured body; none when all pass.
std::optional<AdjustmentFault> findAdjustmentFault(const AdjustmentChange& change, const Measurements& measured);

// What calibration measured: the adjustments' record where the profile has one, else its fields.
MeasuredBody measuredBody(const Profile& profile);

// The profile as calibration measured it, byte for byte as it was saved before any adjustment
// (its offsets and standing_off too): what `adjust --reset` writes.
Profile measuredProfile(const Profile& profile);

// The profile with `change` made to what calibration measured (an earlier adjustment undone
// first), recorded in profile.adjustments; a zero change gives measuredProfile. Where the
// profile has offsets they are taken again, as `animate` takes them (the measured walk-in
// where there is a T-pose record, else the paper's), for `avatar`, which must be the skeleton
// of the avatar profile.offsets names (the caller resolves the name; calibration/ loads no
// files). Throws InputError naming the field for a change out of bounds, and as coupleAvatar
// does for a body step 3 cannot fit.
Profile adjustProfile(const Profile& profile, const AdjustmentChange& change, const Skeleton* avatar);

// A step redone (session --redo) measures the body anew: the user's fine adjustment of the
// profile before it is made again on the new measurement, as `adjust --adjustments-of` makes it,
// so a redo does not silently undo what the user set in the mirror. Where the change is out of
// the new measurement's bounds it is dropped, and `dropped` says which change and why: the
// profile is then as measured; so is it, `dropped` naming "change", where step 3 cannot fit the
// adjusted body. `redone` is measured (no adjustments) and, where it has offsets,
// they are for `avatar` (as adjustProfile asks).
struct CarriedAdjustment {
    Profile profile;
    std::optional<AdjustmentChange> carried;   // the change made again, where there was one
    std::optional<AdjustmentFault> dropped;    // the change's first fault on the new measurement
};
// The non-zero parts of a change, for a line: "arm_length_left +2.0 cm, head_center (+0.0, +0.0,
// -1.0) cm"; "no change" when there are none.
std::string describeChange(const AdjustmentChange& change);
CarriedAdjustment carryAdjustment(const Profile& redone, const Profile& before, const Skeleton* avatar);

}  // namespace fa
