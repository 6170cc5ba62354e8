// The embodiment exercises after the desktop session's calibration, with the simulated user
// doing them (embodiment_exercises.h): it answers the touch prompts with its own body and
// each is judged on the fitted avatar's joints; it plays the basketball game with the hand of
// each ball's colour; it answers the questionnaire as the study mode models it, and a person's
// answers at the desk stand. A user who ignores the prompts meets none: the judging is not free.
#include <gtest/gtest.h>

#include <memory>

#include "avatar_source.h"
#include "calibrated_user_fixture.h"
#include "embodiment_exercises.h"
#include "exercising_user_devices.h"
#include "error.h"
#include "study_session.h"

namespace fa {
namespace {

// One calibration, shared (calibrated_user_fixture.h).
using Calibrated = testing_support::CalibratedUser;
const Calibrated& calibrated() { return testing_support::calibratedUser(); }

// The parts of a plan each test chooses: seconds of free movement before the mirror, then the
// touch prompts and the basketball rounds; the rest as ExercisePlan has it.
ExercisePlan planOf(double freeSeconds, int touchPrompts, int balls) {
    ExercisePlan plan;
    plan.freeSeconds = freeSeconds;
    plan.touchPrompts = touchPrompts;
    plan.balls = balls;
    return plan;
}

// The window's exercises: the exercises' core fed by the simulated user (exercising_user_devices.h).
std::unique_ptr<WindowExercises> run(const ExercisePlan& plan, double maxSeconds) {
    const Calibrated& c = calibrated();
    auto e = std::make_unique<WindowExercises>(c.options, c.result, c.avatar, "SA_male", plan);
    for (double t = 0; t < maxSeconds && e->exercises().phase() != ExercisePhase::Done; t += 0.1) e->advanceTo(t);
    return e;
}

TEST(EmbodimentExercises, SimulatedUserMeetsEveryTouchPromptOnTheAvatar) {
    ExercisePlan plan = planOf(3, int(touchPrompts().size()), 0);  // every prompt there is, each hand
    const auto played = run(plan, 400);
    const EmbodimentExercises& e = played->exercises();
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
    ExercisePlan plan = planOf(1, 3, 0);
    plan.touchGiveUpSeconds = 5;
    plan.simulatedUserAnswers = false;
    const auto played = run(plan, 60);
    const EmbodimentExercises& e = played->exercises();
    ASSERT_EQ(e.touchOutcomes().size(), 3u);
    for (const TouchOutcome& o : e.touchOutcomes()) EXPECT_FALSE(o.met) << o.text;
    EXPECT_EQ(e.touches().completed(), 0);
}

TEST(EmbodimentExercises, SimulatedUserPlaysBasketballWithEachBallsHand) {
    ExercisePlan plan = planOf(1, 0, 6);
    const auto played = run(plan, 400);
    const EmbodimentExercises& e = played->exercises();
    ASSERT_EQ(e.phase(), ExercisePhase::Done);
    EXPECT_EQ(e.game().score(), 6);
    EXPECT_EQ(e.game().misses(), 0);
    EXPECT_EQ(e.game().wrongHand(), 0);
    // Six rounds, each a reach, a carry (turning and stepping to baskets behind) and a drop.
    EXPECT_LT(e.time(), 1 + 6 * 4.0);
}

TEST(EmbodimentExercises, UserWhoDoesNotPlayScoresNothing) {
    ExercisePlan plan = planOf(0, 0, 2);
    plan.ballGiveUpSeconds = 6;
    plan.simulatedUserAnswers = false;
    plan.questionnaire = false;
    const auto played = run(plan, 30);
    const EmbodimentExercises& e = played->exercises();
    EXPECT_EQ(e.phase(), ExercisePhase::Done);
    EXPECT_EQ(e.game().score(), 0);
    EXPECT_EQ(e.ballsPlayed(), 0);
}

ExercisePlan questionnaireOnly() { return planOf(2, 0, 0); }

TEST(EmbodimentExercises, SimulatedUserAnswersAsTheStudyModelsIt) {
    const auto played = run(questionnaireOnly(), 60);
    const EmbodimentExercises& e = played->exercises();
    ASSERT_EQ(e.phase(), ExercisePhase::Done);
    ASSERT_TRUE(e.response());
    const QuestionnaireResponse& r = *e.response();
    EXPECT_EQ(r.participant, "simulated-1");
    EXPECT_EQ(r.order, 1);
    EXPECT_EQ(r.condition, "SA_fitted");
    EXPECT_EQ(r.avatar, "SA_male");
    // The fitted avatar's wrists follow the controllers to within a couple of centimetres...
    EXPECT_GT(e.meanHandError(), 0.0);
    EXPECT_LT(e.meanHandError(), 0.03);
    // ...and the answers are the study's model of that, with no proportion mismatch.
    const Answers modelled = simulatedAnswers({e.meanHandError(), 0.0}, 1);
    EXPECT_EQ(r.answers, modelled);
    EXPECT_EQ(e.answers(), modelled);
    // 2 s of free movement, 0.8 s reading, 0.6 s an item and "done": about 9.4 s.
    EXPECT_LT(e.time(), 11.0);
}

TEST(EmbodimentExercises, AnswersGivenAtTheDeskStandAndBadOnesAreNamed) {
    const Calibrated& c = calibrated();
    WindowExercises played(c.options, c.result, c.avatar, "SA_male", questionnaireOnly());
    EmbodimentExercises& e = played.exercises();
    e.answer(3, 2);  // before the questionnaire: ignored
    played.advanceTo(2.1);
    ASSERT_EQ(e.phase(), ExercisePhase::Questionnaire);
    EXPECT_EQ(e.answers()[3], 0);
    EXPECT_FALSE(e.submit());  // not every item answered: nothing kept
    EXPECT_FALSE(e.response());
    e.answer(3, 2);   // CH4, before the simulated user reaches it
    e.answer(10, 7);  // AG3
    try {
        e.answer(5, 8);
        ADD_FAILURE() << "an answer of 8 was taken";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("OW1: answer 8 is not on the 1-7 scale"), std::string::npos) << error.what();
    }
    EXPECT_THROW(e.answer(11, 4), InputError);
    for (double t = 2.1; t < 30 && e.phase() != ExercisePhase::Done; t += 0.1) played.advanceTo(t);
    ASSERT_TRUE(e.response());
    const Answers modelled = simulatedAnswers({e.meanHandError(), 0.0}, 1);
    for (int i = 0; i < kQuestionCount; ++i)
        EXPECT_EQ(e.response()->answers[i], i == 3 ? 2 : i == 10 ? 7 : modelled[i]) << embodimentQuestions()[i].id;
    const EmbodimentScores s = scoreEmbodiment(e.response()->answers);
    EXPECT_NEAR(s.resizeAccuracy, 7.0 - s.change, 1e-12);
}

double leftReach(const Skeleton& s, const std::vector<glm::dmat4>* posed = nullptr) {
    auto at = [&](HumanBone b) {
        return posed ? Vec3((*posed)[s.bone[index(b)]][3]) : restPosition(s, b);
    };
    return glm::distance(at(HumanBone::LeftUpperArm), at(HumanBone::LeftLowerArm)) +
           glm::distance(at(HumanBone::LeftLowerArm), at(HumanBone::LeftHand));
}

TEST(EmbodimentExercises, FineAdjustmentRefitsTheAvatarLiveCountingFromTheMeasured) {
    const Calibrated& c = calibrated();
    WindowExercises played(c.options, c.result, c.avatar, "SA_male", planOf(30, 0, 0));
    EmbodimentExercises& e = played.exercises();
    played.advanceTo(1.0);
    const double before = leftReach(e.fitted().skeleton);
    e.refit({.armLengthLeft = 0.02});
    EXPECT_NEAR(leftReach(e.fitted().skeleton) - before, 0.02, 1e-9);
    e.refit({.armLengthLeft = 0.02});  // a slider held still: the same change, not twice it
    EXPECT_NEAR(leftReach(e.fitted().skeleton) - before, 0.02, 1e-9);
    ASSERT_TRUE(e.profile().adjustments);
    // The solver drives the refitted avatar: its posed arm is the new length (no stretching).
    played.advanceTo(2.0);
    ASSERT_TRUE(e.posed());
    EXPECT_NEAR(leftReach(e.fitted().skeleton, &e.joints()), before + 0.02, 1e-6);
    // Out of bounds: refused, the fit kept; zero: the measured fit again.
    EXPECT_THROW(e.refit({.legLength = 0.5}), InputError);
    EXPECT_NEAR(leftReach(e.fitted().skeleton) - before, 0.02, 1e-9);
    e.refit({});
    EXPECT_NEAR(leftReach(e.fitted().skeleton), before, 1e-12);
    EXPECT_FALSE(e.profile().adjustments);
}

}  // namespace
}  // namespace fa
