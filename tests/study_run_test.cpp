// The study's core (app/study_run.h), which the headless, window and headset studies share:
// the conditions in the participant's Latin-square row, each with its avatar, one CSV row per
// condition in the order shown, a session ended early keeping the rows given, and a surface
// that files out of turn stopped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "atomic_file.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "simulation.h"
#include "scratch_dir.h"
#include "study_run.h"
#include "test_support.h"

namespace fa {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing_support::inputErrorOf;

class StudyRunTest : public testing_support::ScratchDirTest {
protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        who.id = "P05";
        who.index = 2;
        who.gender = BodyGender::Male;
        who.profile = calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, 1).recording, {});
        coupleAvatar(who.profile, resolveAvatarSkeleton("SA_male"), "SA_male", ScalingMethod::Fitted,
                     WalkinMode::Measured);
    }
    // The CSV's lines after its header.
    std::vector<std::string> rows() const {
        std::vector<std::string> lines;
        std::istringstream text(readWholeFile(dir / "study.csv"));
        for (std::string line; std::getline(text, line);) lines.push_back(line);
        EXPECT_FALSE(lines.empty());
        EXPECT_EQ(lines.front(), questionnaireCsvHeader());
        return {lines.begin() + 1, lines.end()};
    }
    // Condition k's answers, told apart by the first item (k + 1).
    static Answers answersOf(int k) { return {k + 1, 2, 2, 2, 2, 6, 6, 6, 6, 6, 6}; }
    // One condition run through as a surface does: its exercises, then its answers.
    static void answerOne(StudyRun& run) {
        ASSERT_EQ(run.stage(), StudyStage::Exercises);
        run.exercisesOver();
        ASSERT_EQ(run.stage(), StudyStage::Questionnaire);
        run.record(answersOf(run.current()));
        ASSERT_EQ(run.stage(), StudyStage::Answered);
    }
    StudyParticipant who;
};

// Row 2 of the Latin square, each condition with its avatar, one row per condition in the
// order shown, then no fifth condition.
TEST_F(StudyRunTest, TheConditionsInTheParticipantsRowOneCsvRowEach) {
    StudyRun run(who, dir / "study.csv", dir);
    const std::string da = run.makeAvatars().daName;
    EXPECT_EQ(da, differentAvatar(who.profile, BodyGender::Male).name);
    EXPECT_TRUE(std::filesystem::exists(dir / ("P05_" + da + ".glb")));
    const std::vector<StudyCondition> order = conditionOrder(2);
    ASSERT_EQ(run.conditions(), 4);
    for (int k = 0; k < 4; ++k) {
        ASSERT_TRUE(run.beginNext()) << k;
        EXPECT_EQ(run.current(), k);
        EXPECT_EQ(run.placeInOrder(), k + 1);
        EXPECT_EQ(run.condition().name(), order[k].name()) << k;
        EXPECT_EQ(run.avatarName(), order[k].avatar == StudyAvatar::SA ? "SA_male" : da) << k;
        EXPECT_EQ(&run.avatar(), &run.avatars().of(order[k].avatar)) << k;
        answerOne(run);
        EXPECT_EQ(run.answered(), k + 1);
    }
    EXPECT_FALSE(run.beginNext());
    EXPECT_TRUE(run.complete());
    EXPECT_EQ(run.saved(), 4);
    const std::vector<std::string> lines = rows();
    ASSERT_EQ(lines.size(), 4u);
    for (int k = 0; k < 4; ++k) {
        const std::string avatar = order[k].avatar == StudyAvatar::SA ? "SA_male" : da;
        EXPECT_THAT(lines[k], StartsWith("P05," + std::to_string(k + 1) + "," + order[k].name() + ","));
        EXPECT_THAT(lines[k], HasSubstr("," + avatar + "," + std::to_string(k + 1) + ",2,2,2,2,6,")) << lines[k];
    }
}

// Ended during the third condition's exercises: the two rows answered stay, nothing of the
// third is written, and the run says how far it came.
TEST_F(StudyRunTest, EndedAfterTwoConditionsKeepsTheirRows) {
    StudyRun run(who, dir / "study.csv", dir);
    run.makeAvatars();
    for (int k = 0; k < 2; ++k) {
        ASSERT_TRUE(run.beginNext());
        answerOne(run);
    }
    ASSERT_TRUE(run.beginNext());
    EXPECT_FALSE(run.complete());
    EXPECT_EQ(run.answered(), 2);
    EXPECT_EQ(run.current(), 2);
    EXPECT_EQ(run.stage(), StudyStage::Exercises);
    const std::vector<StudyCondition> order = conditionOrder(2);
    const std::vector<std::string> lines = rows();
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_THAT(lines[0], StartsWith("P05,1," + order[0].name() + ","));
    EXPECT_THAT(lines[1], StartsWith("P05,2," + order[1].name() + ","));
}

// A surface's bug is stopped, not filed: an answer before the questionnaire's turn or twice, a
// condition begun while one is open, a condition before the avatars. A CSV that is not the
// study's is refused and counts nothing; a row the headset's panel could not save counts as
// answered, not saved.
TEST_F(StudyRunTest, OutOfTurnIsStoppedAndARefusedRowIsNotCounted) {
    StudyRun run(who, dir / "study.csv", dir);
    EXPECT_THROW(run.beginNext(), std::logic_error);
    run.makeAvatars();
    ASSERT_TRUE(run.beginNext());
    EXPECT_THROW(run.record(answersOf(0)), std::logic_error);
    EXPECT_THROW(run.beginNext(), std::logic_error);
    run.exercisesOver();
    EXPECT_THROW(run.beginNext(), std::logic_error);
    run.record(answersOf(0));
    EXPECT_THROW(run.record(answersOf(0)), std::logic_error);
    run.exercisesOver();  // said again once answered: nothing changes
    EXPECT_EQ(run.stage(), StudyStage::Answered);

    writeFileAtomically(dir / "notes.csv", "a,b\n1,2\n");
    StudyRun other(who, dir / "notes.csv", dir);
    other.makeAvatars();
    ASSERT_TRUE(other.beginNext());
    other.exercisesOver();
    EXPECT_THAT(inputErrorOf([&] { other.record(answersOf(0)); }), HasSubstr("header"));
    EXPECT_EQ(other.answered(), 0);
    EXPECT_EQ(other.stage(), StudyStage::Questionnaire);
    other.submitted(false);
    EXPECT_EQ(other.answered(), 1);
    EXPECT_EQ(other.saved(), 0);
    EXPECT_EQ(readWholeFile(dir / "notes.csv"), "a,b\n1,2\n");
}

// The modelled answers are the study's model for the condition running: its avatar shown with
// its method (the fitted rule leaves no mismatch, the uniform one does) and its own seed.
TEST_F(StudyRunTest, ModelledAnswersAreTheConditionsOwn) {
    StudyRun run(who, dir / "study.csv", dir);
    run.makeAvatars();
    while (run.beginNext()) {
        const SimulatedImpression im = run.impression(0.004);
        EXPECT_EQ(im.handErrorMetres, 0.004);
        if (run.condition().method == ScalingMethod::Fitted) EXPECT_LT(im.proportionMismatch, 1e-9);
        else EXPECT_GT(im.proportionMismatch, 0.02) << run.condition().name();
        EXPECT_EQ(run.modelledAnswers(im), simulatedAnswers(im, conditionAnswerSeed("P05", run.condition())));
        run.exercisesOver();
        run.submitted(true);
    }
}

}  // namespace
}  // namespace fa
