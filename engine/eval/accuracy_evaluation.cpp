#include "accuracy_evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pose_solver.h"
#include "walkin_offsets.h"

namespace fa {

namespace {

constexpr HumanBone kWrist[2] = {HumanBone::LeftHand, HumanBone::RightHand};
constexpr HumanBone kHip[2] = {HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg};
constexpr HumanBone kKnee[2] = {HumanBone::LeftLowerLeg, HumanBone::RightLowerLeg};
constexpr HumanBone kAnkle[2] = {HumanBone::LeftFoot, HumanBone::RightFoot};
constexpr BodyPart kController[2] = {BodyPart::LeftHand, BodyPart::RightHand};

ExerciseSeries replay(const FittedSkeleton& fitted, const TrackerOffsets& offsets, const Profile& profile,
                      const RecordedExercise& exercise) {
    const PoseSolver solver(fitted, offsets, profile, exercise.wristOffset);
    const Skeleton& s = fitted.skeleton;
    ExerciseSeries out;
    out.times = exercise.samples.times;

    // The avatar's joints that the truth also has, by index in both.
    std::vector<std::pair<int, int>> compared;  // (skeleton joint, truth column)
    if (exercise.truth)
        for (HumanBone b : jointsCsvBones(s)) {
            const int column = exercise.truth->jointIndex(humanBoneName(b));
            if (column < 0) continue;
            compared.emplace_back(s.bone[index(b)], column);
            out.truthJoints.emplace_back(humanBoneName(b));
        }
    out.truthError.resize(compared.size());

    std::vector<glm::dmat4> world;
    auto at = [&](HumanBone b) { return Vec3(world[s.bone[index(b)]][3]); };
    for (size_t k = 0; k < out.times.size(); ++k) {
        const PerBodyPart<Pose>& devices = exercise.samples.devices[k];
        solver.solve(devices, world);
        for (int side = 0; side < 2; ++side) {
            const Vec3 wristPoint = transformPoint(devices[index(kController[side])], exercise.wristOffset);
            out.handDist[side].push_back(glm::distance(wristPoint, at(kWrist[side])));
            out.legDist[side].push_back(glm::distance(wristPoint, at(kHip[side])));
            out.kneeAngleDeg[side].push_back(kneeAngleDegrees(at(kHip[side]), at(kKnee[side]), at(kAnkle[side])));
        }
        if (compared.empty()) continue;
        const int t = exercise.truth->sampleAt(out.times[k]);
        if (t < 0) continue;
        for (size_t c = 0; c < compared.size(); ++c)
            out.truthError[c].push_back(
                glm::distance(Vec3(world[compared[c].first][3]), exercise.truth->positions[t][compared[c].second]));
    }
    return out;
}

double quantile(const std::vector<double>& sorted, double q) {
    const double at = q * double(sorted.size() - 1);
    const size_t below = static_cast<size_t>(std::floor(at));
    const size_t above = std::min(below + 1, sorted.size() - 1);
    return sorted[below] + (at - double(below)) * (sorted[above] - sorted[below]);
}

}  // namespace

double kneeAngleDegrees(const Vec3& hip, const Vec3& knee, const Vec3& ankle) {
    const Vec3 thigh = hip - knee, shank = ankle - knee;
    // atan2 of the cross and dot products stays accurate near 180 degrees, where acos does not.
    return glm::degrees(std::atan2(glm::length(glm::cross(thigh, shank)), glm::dot(thigh, shank)));
}

EvaluationCondition evaluateCondition(const Profile& profile, const Skeleton& avatar, const std::string& avatarName,
                                      ScalingMethod method, const RecordedExercise& arms,
                                      const RecordedExercise& legs) {
    const FittedSkeleton fitted = fitSkeleton(avatar, profile, method);
    const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
    const TrackerOffsets offsets = computeWalkinOffsets(profile, fitted, avatarName, method, mode).offsets;
    EvaluationCondition c;
    c.avatar = avatarName;
    c.method = method;
    c.arms = replay(fitted, offsets, profile, arms);
    c.legs = replay(fitted, offsets, profile, legs);
    return c;
}

Statistics describe(std::vector<double> values) {
    if (values.empty()) throw std::invalid_argument("describe: no values");
    std::sort(values.begin(), values.end());
    Statistics s;
    s.count = values.size();
    double sum = 0;
    for (double v : values) sum += v;
    s.mean = sum / double(s.count);
    double squares = 0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = s.count > 1 ? std::sqrt(squares / double(s.count - 1)) : 0.0;
    s.min = values.front();
    s.max = values.back();
    s.q1 = quantile(values, 0.25);
    s.median = quantile(values, 0.5);
    s.q3 = quantile(values, 0.75);
    const double reach = 1.5 * (s.q3 - s.q1);
    s.whiskerLow = s.max;
    s.whiskerHigh = s.min;
    for (double v : values) {
        if (v < s.q1 - reach || v > s.q3 + reach) {
            s.outliers.push_back(v);
            continue;
        }
        s.whiskerLow = std::min(s.whiskerLow, v);
        s.whiskerHigh = std::max(s.whiskerHigh, v);
    }
    return s;
}

}  // namespace fa
