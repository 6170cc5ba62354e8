// The embodiment exercises after the desktop session's calibration, with the simulated user
// doing them (desktop_session_exercises.h): it answers the touch prompts with its own body and
// each is judged on the fitted avatar's joints; it plays the basketball game with the hand of
// each ball's colour. A user who ignores the prompts meets none: the judging is not free.
#include <gtest/gtest.h>

#include "avatar_source.h"
#include "desktop_session_exercises.h"

namespace fa {
namespace {

// One calibration, shared: the guided session with the simulated user, seed 1.
struct Calibrated {
    GuidedSessionOptions options;
    GuidedSessionResult result;
    Avatar avatar = resolveAvatar("SA_male");
    Calibrated() { result = runGuidedSession(options, {}); }
};

const Calibrated& calibrated() {
    static const Calibrated c;
    return c;
}

EmbodimentExercises run(const ExercisePlan& plan, double maxSeconds) {
    const Calibrated& c = calibrated();
    EmbodimentExercises e(c.options, c.result, c.avatar, "SA_male", plan);
    for (double t = 0; t < maxSeconds && e.phase() != ExercisePhase::Done; t += 0.1) e.advanceTo(t);
    return e;
}

TEST(EmbodimentExercises, SimulatedUserMeetsEveryTouchPromptOnTheAvatar) {
    ExercisePlan plan;
    plan.freeSeconds = 3;
    plan.touchPrompts = int(touchPrompts().size());  // every prompt there is, each hand
    plan.balls = 0;
    const EmbodimentExercises e = run(plan, 400);
    ASSERT_EQ(e.phase(), ExercisePhase::Done);
    ASSERT_EQ(int(e.touchOutcomes().size()), plan.touchPrompts);
    EXPECT_EQ(e.touches().completed(), plan.touchPrompts);
    for (const TouchOutcome& o : e.touchOutcomes()) {
        EXPECT_TRUE(o.met) << o.text;
        // Read (0.8 s), reach (a hand's speed, a bend for the knees), hold (0.3 s).
        EXPECT_LT(o.seconds, 3.0) << o.text;
        // The user's own palm on its own joint's skin: the reach is real, not the avatar's alone.
        EXPECT_LT(o.userPalmToJoint, 0.08) << o.text;
    }
}

TEST(EmbodimentExercises, UserWhoIgnoresThePromptsMeetsNone) {
    ExercisePlan plan;
    plan.freeSeconds = 1;
    plan.touchPrompts = 3;
    plan.touchGiveUpSeconds = 5;
    plan.balls = 0;
    plan.simulatedUserAnswers = false;
    const EmbodimentExercises e = run(plan, 60);
    ASSERT_EQ(e.touchOutcomes().size(), 3u);
    for (const TouchOutcome& o : e.touchOutcomes()) EXPECT_FALSE(o.met) << o.text;
    EXPECT_EQ(e.touches().completed(), 0);
}

TEST(EmbodimentExercises, SimulatedUserPlaysBasketballWithEachBallsHand) {
    ExercisePlan plan;
    plan.freeSeconds = 1;
    plan.touchPrompts = 0;
    plan.balls = 6;
    const EmbodimentExercises e = run(plan, 400);
    ASSERT_EQ(e.phase(), ExercisePhase::Done);
    EXPECT_EQ(e.game().score(), 6);
    EXPECT_EQ(e.game().misses(), 0);
    EXPECT_EQ(e.game().wrongHand(), 0);
    // Six rounds, each a reach, a carry (turning and stepping to baskets behind) and a drop.
    EXPECT_LT(e.time(), 1 + 6 * 4.0);
}

TEST(EmbodimentExercises, UserWhoDoesNotPlayScoresNothing) {
    ExercisePlan plan;
    plan.freeSeconds = 0;
    plan.touchPrompts = 0;
    plan.balls = 2;
    plan.ballGiveUpSeconds = 6;
    plan.simulatedUserAnswers = false;
    const EmbodimentExercises e = run(plan, 30);
    EXPECT_EQ(e.phase(), ExercisePhase::Done);
    EXPECT_EQ(e.game().score(), 0);
    EXPECT_EQ(e.ballsPlayed(), 0);
}

}  // namespace
}  // namespace fa
