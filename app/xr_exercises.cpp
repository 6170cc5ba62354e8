#include "xr_exercises.h"

#include <stdexcept>

#include "app_environment.h"

namespace fa {

ExercisePlan headsetExercisePlan(ScalingMethod method) {
    const HeadsetExerciseTimes t;
    ExercisePlan plan;
    plan.freeSeconds = t.freeSeconds;
    plan.touchPrompts = t.touchPrompts;
    plan.touchGiveUpSeconds = t.touchGiveUpSeconds;
    plan.balls = t.balls;
    plan.ballGiveUpSeconds = t.ballGiveUpSeconds;
    plan.readSeconds = t.readSeconds;
    plan.questionnaire = false;  // the in-scene panel's, after these (xr_session.cpp)
    plan.scaling = method;
    return plan;
}

ExerciseStart exerciseStartAtWalkin(const Profile& profile) {
    if (!profile.walkin) throw std::logic_error("the headset's exercises before the walk-in");
    return {profile.walkin->time, profile.walkin->devices[index(BodyPart::Root)],
            profile.walkin->devices[index(BodyPart::Head)]};
}

std::unique_ptr<ExerciseRun> headsetExercises(const ExerciseRunOptions::File& file, const Profile& profile,
                                              const Skeleton& skeleton, const std::string& avatarName,
                                              const Vec3& wristOffset, const std::vector<RecordedDevice>& devices,
                                              const ExerciseStart& start, CalibrationLog print, ScalingMethod method,
                                              bool followWhenDone) {
    ExerciseRunOptions options;
    options.startTime = start.time;
    options.recordTo = file;
    options.followWhenDone = followWhenDone;
    const ExerciseSetup setup{profile,
                              skeleton,
                              avatarName,
                              wristOffset,
                              exerciseRoomAt(start.root, start.hmd),
                              parseExerciseSeed(appHook(AppHook::ExerciseSeed)),
                              headsetExercisePlan(method)};
    return std::make_unique<ExerciseRun>(setup, devices, std::move(options), std::move(print));
}

}  // namespace fa
