#pragma once
// What calibration learned about one user (profile-v1.md), as data. The JSON form is
// engine/profile_io. Stage space of the recording it came from, metres.
#include <array>
#include <optional>
#include <string>

#include "pose.h"
#include "recording.h"

namespace fa {

// The six tracked body parts, in the order the profile lists them.
enum class BodyPart { Head, LeftHand, RightHand, Root, LeftFoot, RightFoot };
constexpr int kBodyPartCount = 6;
const char* bodyPartName(BodyPart part);  // "head", "left_hand", ... as in the profile

template <class T>
using PerBodyPart = std::array<T, kBodyPartCount>;

inline int index(BodyPart part) { return static_cast<int>(part); }

// §3.2, the paper's symbols in the comments.
struct Measurements {
    double eyeHeight = 0;        // h(T_HMD) in the T-pose
    double rootHeight = 0;       // h(T_root)
    double leftFootHeight = 0;   // h(T_Lfoot)
    double rightFootHeight = 0;  // h(T_Rfoot)
    double armLengthLeft = 0;    // L_arm, left sphere's radius
    double armLengthRight = 0;
    double legLength = 0;        // L_leg = h(T_root) - (h(T_Lfoot) + h(T_Rfoot)) / 2
    double torsoLength = 0;      // L_torso = h(C_shoulder) - h(T_root)
    double neckLength = 0;       // L_neck = h(C_neck) - h(C_shoulder)
    double eyesLength = 0;       // L_eyes = h(T_HMD) - h(C_neck)
    double shoulderWidth = 0;    // d = |C_Lshoulder - C_Rshoulder|
};

// Joint centres in stage space where they were at step 1's T-pose.
struct JointCentres {
    Vec3 leftShoulder{0.0};
    Vec3 rightShoulder{0.0};
    Vec3 neck{0.0};
    std::optional<Vec3> leftHip;   // only after leg swings (2c)
    std::optional<Vec3> rightHip;
};

struct HipsInRoot {
    Vec3 leftInRoot{0.0};   // hip joint centre in the root tracker's local frame
    Vec3 rightInRoot{0.0};
    double leftLegLength = 0;   // hip joint centre to foot tracker
    double rightLegLength = 0;
};

// How one sphere fit ended.
struct FitSummary {
    int points = 0;
    double radius = 0;
    double rms = 0;      // RMS geometric residual, metres
    double seconds = 0;  // seconds of exercise from the step's start to convergence
    // Beyond profile-v1.md (its readers ignore unknown keys); absent in older profiles.
    std::optional<int> outliers;             // captured points the fit left out
    std::optional<int> jumps;                // tracking jumps of the fit's devices during its step (the fitted rule leaves them out)
    std::optional<double> centreStdError;    // metres, the centre's standard error
    std::optional<double> centreUncertainty;   // metres, SphereFit::centreUncertainty
    // A shoulder or hip centre moved at the end of step 2 to share out its pair's difference
    // from how a body's pair sits (body_symmetry.h; the fitted rule), metres.
    std::optional<double> movedBySymmetry;
    // Set when the exercise ended before the fit converged and its fit was taken as it stood
    // (a recording that went on): what the rule still wanted ("circle wider: ...").
    std::optional<std::string> unfinished;
};

enum class FitName { LeftShoulder, RightShoulder, Neck, LeftHip, RightHip };
constexpr int kFitCount = 5;
const char* fitName(FitName fit);  // "left_shoulder", ... as in the profile

struct Walkin {
    double time = 0;             // the press, seconds into the recording
    WalkinSpot spot;
    PerBodyPart<Pose> devices;   // every device's pose at the press
    std::optional<double> standingOff;  // metres, needs an avatar (step 3)
};

// Beyond profile-v1.md's fields (readers ignore keys they do not know): step 1's T-pose, every
// device's pose at the press, so the joint centres measured then can be carried in the frames
// of the devices that moved with them to any later moment (the walk-in, step 4).
struct TPoseRecord {
    double time = 0;
    PerBodyPart<Pose> devices;
};

struct TrackerOffsets {
    std::string avatar;  // preset name or file
    std::string method;  // "fitted" or "uniform"
    Pose root;           // root tracker relative to the hips joint
    Pose leftFoot;       // foot trackers relative to the ankles
    Pose rightFoot;
};

// Beyond profile-v1.md (readers ignore keys they do not know): the user's fine adjustment after
// calibration (profile_adjustment.h). Signed changes, metres, to what calibration measured.
struct AdjustmentChange {
    double armLengthLeft = 0;   // L_arm left
    double armLengthRight = 0;  // L_arm right
    double legLength = 0;       // L_leg, and the hip joints' height where 2c measured them
    double torsoLength = 0;     // L_torso: the shoulder joints' height
    double shoulderWidth = 0;   // d
    Vec3 headCenter{0.0};       // C_head, in the HMD's local frame
    bool operator==(const AdjustmentChange&) const = default;
};

// Every field of the profile an adjustment changes, as calibration measured it, so that the
// adjustment can be undone exactly and made again on a profile measured anew.
struct MeasuredBody {
    Measurements measurements;
    JointCentres joints;
    Vec3 headCenter{0.0};
    std::optional<HipsInRoot> hips;
    std::optional<double> standingOff;      // walkin.standing_off
    std::optional<TrackerOffsets> offsets;  // taken with the measured body
};

struct Adjustments {
    AdjustmentChange change;
    MeasuredBody measured;
};

struct Profile {
    PerBodyPart<std::string> roles;  // device ids by body part
    Measurements measurements;
    JointCentres joints;
    Vec3 headCenter{0.0};  // C_head in the HMD's local frame (+X right, +Y up, -Z forward)
    std::optional<HipsInRoot> hips;
    std::array<std::optional<FitSummary>, kFitCount> fit;
    std::optional<TPoseRecord> tpose;
    std::optional<Walkin> walkin;
    std::optional<TrackerOffsets> offsets;
    std::optional<Adjustments> adjustments;  // none: the profile is as calibration measured it
};

}  // namespace fa
