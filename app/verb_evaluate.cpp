// `fitted-avatars evaluate --calibration REC.csv --arms ARMS.csv --legs LEGS.csv
//  [--truth-arms T.csv --truth-legs T.csv] --out DIR`
#include <cstdio>
#include <filesystem>
#include <optional>

#include "accuracy_evaluation.h"
#include "arguments.h"
#include "atomic_file.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "error.h"
#include "evaluation_report.h"
#include "procedural_avatar.h"
#include "recording_io.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kEvaluateHelp = R"(usage: fitted-avatars evaluate --calibration REC.csv --arms ARMS.csv --legs LEGS.csv [--truth-arms T.csv --truth-legs T.csv] --out DIR

The seed paper's accuracy evaluation (section 4.2.1, metrics of section 5.1). The calibration
recording is calibrated (steps 1 to 4, fitted stopping rule); then the user's two exercises
are replayed through each of the ten preset avatars (five types by two genders), resized by
both methods, each condition with its own walk-in offsets:
  Hand_Dist  controller's wrist point to the avatar's wrist joint   (--arms: ArmsMovExercise)
  Leg_Dist   controller's wrist point to the avatar's hip joint     (--legs: LegsMovExercise)
  Knee_Ang   the angle at the avatar's knee, 180 = straight         (--legs)
Prints Table 1 (mean ± sd; cm and degrees) for the left side, as the paper does, and the
right side, and writes into DIR:
  evaluation.json   every condition, both sides (metres, degrees), as cli.md specifies
  hand_dist.svg     boxplots like the paper's Fig. 12      leg_dist.svg  like Fig. 15
  knee_angle.svg    the knee angle over time like Fig. 13
--truth-arms, --truth-legs  the true joints of a simulated user (`simulate --truth`): each
                   avatar joint's error against the truth is printed and added to the JSON.
The exercise recordings must hold the calibration's devices (the same ids).
)";

namespace {

RecordedExercise loadExercise(const std::string& path, const Profile& profile, const std::string& profileName,
                              const JointsTable* truth) {
    const Recording recording = readRecording(path);
    RecordedExercise e;
    e.samples = samplesByRole(recording, profile, profileName, path);
    if (e.samples.times.empty()) throw InputError(path + ": no sample at which all six devices were tracked");
    e.wristOffset = recording.wristOffset;
    e.truth = truth;
    return e;
}

}  // namespace

int runEvaluate(const VerbArgs& argv) {
    const Arguments args(argv, {"--calibration", "--arms", "--legs", "--truth-arms", "--truth-legs", "--out"});
    if (args.help()) {
        std::fputs(kEvaluateHelp, stdout);
        return 0;
    }
    if (!args.positionals().empty()) throw UsageError("takes no positional arguments, found '" + args.positionals()[0] + "'");
    const std::string calibrationPath = args.required("--calibration");
    const std::string armsPath = args.required("--arms"), legsPath = args.required("--legs");
    const std::filesystem::path out = args.required("--out");
    if (args.has("--truth-arms") != args.has("--truth-legs"))
        throw UsageError("--truth-arms and --truth-legs go together");

    // Every input is read before any work, so bad input fails at once.
    std::optional<JointsTable> armsTruth, legsTruth;
    if (auto t = args.value("--truth-arms")) armsTruth = readJointsCsv(*t);
    if (auto t = args.value("--truth-legs")) legsTruth = readJointsCsv(*t);
    const Recording calibration = readRecording(calibrationPath);
    const Profile profile = calibrateRecording(calibration, {});
    const std::string profileName = calibrationPath + " (its calibration)";
    const RecordedExercise arms = loadExercise(armsPath, profile, profileName, armsTruth ? &*armsTruth : nullptr);
    const RecordedExercise legs = loadExercise(legsPath, profile, profileName, legsTruth ? &*legsTruth : nullptr);
    std::printf("evaluate: %s calibrated (eye height %.1f cm, arm length %.1f cm); %zu arms and %zu legs samples\n",
                calibrationPath.c_str(), profile.measurements.eyeHeight * 100.0,
                (profile.measurements.armLengthLeft + profile.measurements.armLengthRight) * 50.0, arms.samples.times.size(), legs.samples.times.size());

    std::vector<EvaluationCondition> conditions;
    for (const std::string& preset : presetNames())
        for (ScalingMethod method : {ScalingMethod::Uniform, ScalingMethod::Fitted})
            conditions.push_back(evaluateCondition(profile, resolveAvatarSkeleton(preset), preset, method, arms, legs));

    std::printf("\n%s\n%s", formatTable1(conditions, 0).c_str(), formatTable1(conditions, 1).c_str());
    if (const std::string truth = formatTruthTable(conditions); !truth.empty()) std::printf("\n%s", truth.c_str());

    // The user's own left knee angle, for the knee figure.
    std::vector<double> kneeTimes, kneeAngle;
    if (legsTruth) {
        const int hip = legsTruth->jointIndex("leftUpperLeg"), knee = legsTruth->jointIndex("leftLowerLeg"),
                  ankle = legsTruth->jointIndex("leftFoot");
        if (hip >= 0 && knee >= 0 && ankle >= 0)
            for (size_t k = 0; k < legsTruth->times.size(); ++k) {
                const auto& p = legsTruth->positions[k];
                kneeTimes.push_back(legsTruth->times[k]);
                kneeAngle.push_back(kneeAngleDegrees(p[hip], p[knee], p[ankle]));
            }
    }

    std::error_code made;
    std::filesystem::create_directories(out, made);
    if (made) throw InputError(out.string() + ": cannot be made (" + made.message() + ")");
    writeFileAtomically(out / "evaluation.json", evaluationJson(conditions));
    for (const FigureFile& f : evaluationFigures(conditions, kneeTimes, kneeAngle)) writeFileAtomically(out / f.name, f.svg);
    std::printf("\nwritten to %s: evaluation.json, hand_dist.svg, leg_dist.svg, knee_angle.svg\n", out.string().c_str());
    return 0;
}

}  // namespace fa
