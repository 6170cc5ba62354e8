#pragma once
// The seed paper's accuracy evaluation (§4.2.1, metrics of §5.1): one user's ArmsMovExercise
// and LegsMovExercise replayed through an avatar condition (avatar type x scaling method),
// each condition with its own walk-in offsets, measuring
//   Hand_Dist: controller's wrist point to the avatar's wrist joint (arms exercise),
//   Leg_Dist:  controller's wrist point to the avatar's hip joint, same side (legs exercise),
//   Knee_Ang:  the angle at the avatar's knee joint (legs exercise), 180 = straight,
// and, given the true joints of a simulated user, every joint's distance to the truth: the
// comparison the paper could not make without a motion-capture suit.
#include <array>
#include <string>
#include <vector>

#include "joints_csv.h"
#include "profile.h"
#include "role_samples.h"
#include "skeleton_fit.h"

namespace fa {

// One exercise, one condition, sample by sample. Index 0 is the left side, 1 the right.
struct ExerciseSeries {
    std::vector<double> times;                       // seconds
    std::array<std::vector<double>, 2> handDist;     // metres
    std::array<std::vector<double>, 2> legDist;      // metres
    std::array<std::vector<double>, 2> kneeAngleDeg; // degrees
    std::vector<std::string> truthJoints;            // compared with the truth; empty without it
    std::vector<std::vector<double>> truthError;     // [joint][sample], metres
};

struct EvaluationCondition {
    std::string avatar;
    ScalingMethod method = ScalingMethod::Fitted;
    ExerciseSeries arms, legs;
};

// A recorded exercise: the devices by role, the recording's wrist offset and, for a simulated
// user, the true joints (null when there are none).
struct RecordedExercise {
    RoleSamples samples;
    Vec3 wristOffset{0.0};          // metres, controller frame
    const JointsTable* truth = nullptr;
};

// The angle at `knee` between the thigh and the shank, degrees (180 = straight).
double kneeAngleDegrees(const Vec3& hip, const Vec3& knee, const Vec3& ankle);

// Resizes `avatar` by `method`, takes its walk-in offsets from the profile (measured joints
// where the profile has its T-pose record, else as the paper does) and replays both exercises.
// Truth samples are matched by time; samples without a truth row are left out of truthError
// only. Throws InputError when the profile lacks what the method needs.
EvaluationCondition evaluateCondition(const Profile& profile, const Skeleton& avatar, const std::string& avatarName,
                                      ScalingMethod method, const RecordedExercise& arms,
                                      const RecordedExercise& legs);

// Descriptive statistics of one variable, as Table 1 and the boxplots need them.
struct Statistics {
    size_t count = 0;
    double mean = 0, sd = 0;           // sd: sample standard deviation (n - 1)
    double min = 0, max = 0;
    double q1 = 0, median = 0, q3 = 0; // linear interpolation between order statistics
    double whiskerLow = 0, whiskerHigh = 0;  // Tukey: furthest values within 1.5 IQR
    std::vector<double> outliers;      // values beyond the whiskers
};
// Throws std::invalid_argument for no values (a bug: every exercise has samples).
Statistics describe(std::vector<double> values);

}  // namespace fa
