// The perceptual study (§4.1, §4.2.2): the questionnaire scored as the paper does, the balanced
// Latin square's balance, DA chosen away from the participant, and the study CSV.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "atomic_file.h"
#include "command_support.h"
#include "questionnaire.h"
#include "study_design.h"
#include "test_support.h"

namespace fa {
namespace {

using ::testing::HasSubstr;
using testing_support::inputErrorOf;

TEST(Questionnaire, ScoredAsThePaperDoes) {
    // CH 2,3,4,5,6 -> Change 4; OW 7,6,5 -> 6; AG 1,2,3 -> 2.
    const Answers a{2, 3, 4, 5, 6, 7, 6, 5, 1, 2, 3};
    const EmbodimentScores s = scoreEmbodiment(a);
    EXPECT_DOUBLE_EQ(s.change, 4.0);
    EXPECT_DOUBLE_EQ(s.resizeAccuracy, 3.0);  // 7 - Change
    EXPECT_DOUBLE_EQ(s.ownership, 6.0);
    EXPECT_DOUBLE_EQ(s.agency, 2.0);
    EXPECT_DOUBLE_EQ(s.soe, (3.0 + 6.0 + 2.0) / 3.0);
    const EmbodimentScores best = scoreEmbodiment({1, 1, 1, 1, 1, 7, 7, 7, 7, 7, 7});
    // The scale's top (nothing changed, fully owned and agent): ResizeAccuracy tops out at 6.
    EXPECT_DOUBLE_EQ(best.resizeAccuracy, 6.0);
    EXPECT_DOUBLE_EQ(best.soe, 20.0 / 3.0);
    EXPECT_EQ(embodimentQuestions()[3].id, std::string("CH4"));
    EXPECT_THAT(inputErrorOf([] { scoreEmbodiment({1, 1, 1, 1, 1, 1, 1, 8, 1, 1, 1}); }), HasSubstr("OW3"));
    EXPECT_THAT(inputErrorOf([] { scoreEmbodiment({0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}); }), HasSubstr("CH1"));
}

TEST(LatinSquare, BalancedForOrderAndCarryOver) {
    for (int n : {2, 3, 4, 5, 6}) {
        const auto rows = balancedLatinSquare(n);
        ASSERT_EQ(rows.size(), size_t(n % 2 ? 2 * n : n)) << n;
        std::map<std::pair<int, int>, int> follows;
        std::vector<std::map<int, int>> atPosition(n);
        for (const auto& row : rows) {
            ASSERT_EQ(std::set<int>(row.begin(), row.end()).size(), size_t(n));  // each once per row
            for (int k = 0; k < n; ++k) {
                ++atPosition[k][row[k]];
                if (k) ++follows[std::make_pair(row[k - 1], row[k])];
            }
        }
        for (int k = 0; k < n; ++k)
            for (int c = 0; c < n; ++c) EXPECT_EQ(atPosition[k][c], int(rows.size()) / n) << n;
        const int expected = n % 2 ? 2 : 1;
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) {
                if (a == b) continue;
                EXPECT_EQ(follows[std::make_pair(a, b)], expected) << n << ": " << a << " then " << b;
            }
    }
    EXPECT_THROW(balancedLatinSquare(0), std::invalid_argument);
}

TEST(LatinSquare, FourParticipantsSeeEveryConditionInEveryPosition) {
    std::map<std::string, std::set<int>> positions;
    for (int p = 0; p < 4; ++p) {
        const auto order = conditionOrder(p);
        ASSERT_EQ(order.size(), 4u);
        for (int k = 0; k < 4; ++k) positions[order[k].name()].insert(k);
    }
    EXPECT_EQ(positions.size(), 4u);
    for (const auto& [name, at] : positions) EXPECT_EQ(at.size(), 4u) << name;
    EXPECT_EQ(conditionOrder(5)[0].name(), conditionOrder(1)[0].name());  // the square repeats
}

Profile participant(double eye, double shoulders, double hipHeight) {
    Profile p;
    p.measurements.eyeHeight = eye;
    p.measurements.shoulderWidth = shoulders;
    p.measurements.legLength = hipHeight;
    return p;
}

TEST(DifferentAvatar, TakesTheFurtherOfEachPair) {
    const AvatarProportions sa = *presetProportions("SA_male");
    // Broad shoulders and long legs: DA gets narrow shoulders and short legs.
    DifferentAvatar da = differentAvatar(participant(1.62, 0.42, 0.95), BodyGender::Male);
    EXPECT_FALSE(da.wideShoulders);
    EXPECT_FALSE(da.longLegs);
    EXPECT_EQ(da.name, "DA_narrow_short_male");
    EXPECT_DOUBLE_EQ(da.proportions.shoulderWidth, presetProportions("N_SA_male")->shoulderWidth);
    EXPECT_DOUBLE_EQ(da.proportions.legLength, presetProportions("S_LA_male")->legLength);
    EXPECT_DOUBLE_EQ(da.proportions.stature, sa.stature);  // otherwise SA
    EXPECT_DOUBLE_EQ(da.proportions.upperArmLength, sa.upperArmLength);
    // Narrow shoulders and short legs: the opposite.
    da = differentAvatar(participant(1.62, 0.30, 0.80), BodyGender::Female);
    EXPECT_EQ(da.name, "DA_wide_long_female");
    EXPECT_DOUBLE_EQ(da.proportions.shoulderWidth, presetProportions("W_SA_female")->shoulderWidth);
    // The leg swings' hip joints, where there are some, win over L_leg.
    Profile p = participant(1.62, 0.30, 0.80);
    p.joints.leftHip = Vec3(-0.09, 0.99, 0);
    p.joints.rightHip = Vec3(0.09, 0.99, 0);
    EXPECT_FALSE(differentAvatar(p, BodyGender::Female).longLegs);
    EXPECT_FALSE(proportionsFault(da.proportions).has_value());  // make-avatar can build it
}

class StudyCsv : public testing_support::ScratchDirTest {};

TEST_F(StudyCsv, OneRowPerParticipantAndConditionReplacedWhenAnsweredAgain) {
    const std::string file = path("study.csv");
    QuestionnaireResponse r{"P01", 1, "DA_fitted", "DA_wide_long_male", {2, 2, 2, 2, 2, 6, 6, 6, 6, 6, 6}};
    recordResponse(file, r);
    r.condition = "SA_uniform";
    r.order = 2;
    r.avatar = "SA_male";
    recordResponse(file, r);
    r.answers[0] = 7;  // SA_uniform answered again
    recordResponse(file, r);
    const std::string text = readWholeFile(file);
    EXPECT_EQ(text.substr(0, text.find('\n')), questionnaireCsvHeader());
    EXPECT_THAT(text, HasSubstr("P01,1,DA_fitted,DA,fitted,DA_wide_long_male,2,2,2,2,2,6,6,6,6,6,6,2.0000,5.0000,"
                                "6.0000,6.0000,5.6667\n"));
    EXPECT_THAT(text, HasSubstr("P01,2,SA_uniform,SA,uniform,SA_male,7,2,"));
    EXPECT_EQ(text.find("SA_uniform,SA,uniform,SA_male,2,"), std::string::npos);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
    r.participant = "P,02";
    EXPECT_THAT(inputErrorOf([&] { recordResponse(file, r); }), HasSubstr("participant"));
    r.participant = "P02";
    writeFileAtomically(path("other.csv"), "a,b\n1,2\n");
    EXPECT_THAT(inputErrorOf([&] { recordResponse(path("other.csv"), r); }), HasSubstr("header"));
}

}  // namespace
}  // namespace fa

#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "simulation.h"
#include "study_session.h"

namespace fa {
namespace {

// The answer model: a fitted avatar with hands on the controllers feels like one's own body,
// a badly proportioned one whose hands miss does not. Each answer within one step of its level.
TEST(StudySession, TheSimulatedParticipantsAnswersFollowWhatItFelt) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        const Answers good = simulatedAnswers({0.002, 0.0}, seed);
        const Answers bad = simulatedAnswers({0.05, 0.15}, seed);
        for (int i = 0; i < 5; ++i) {
            EXPECT_LE(good[i], 3) << "CH" << i + 1;
            EXPECT_GE(bad[i], 6) << "CH" << i + 1;
        }
        for (int i = 5; i < 11; ++i) {
            EXPECT_GE(good[i], 5) << embodimentQuestions()[i].id;
            EXPECT_LE(bad[i], 3) << embodimentQuestions()[i].id;
        }
        EXPECT_GT(scoreEmbodiment(good).soe, scoreEmbodiment(bad).soe + 2.5);
        EXPECT_EQ(simulatedAnswers({0.01, 0.05}, seed), simulatedAnswers({0.01, 0.05}, seed));  // reproducible
    }
}

class StudySessionRun : public testing_support::ScratchDirTest {};

TEST_F(StudySessionRun, AParticipantSeesTheFourConditionsInTheirLatinSquareRowIntoOneCsv) {
    StudyParticipant who;
    who.id = "P07";
    who.index = 1;
    who.gender = BodyGender::Female;
    who.profile = calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, 1).recording, {});
    coupleAvatar(who.profile, resolveAvatarSkeleton("SA_female"), "SA_female", ScalingMethod::Fitted, WalkinMode::Measured);
    const std::filesystem::path csv = dir / "study.csv";
    const std::vector<StudyConditionResult> results = runStudySession(who, csv, dir);
    ASSERT_EQ(results.size(), 4u);
    const std::vector<StudyCondition> order = conditionOrder(1);
    const DifferentAvatar da = differentAvatar(who.profile, BodyGender::Female);
    for (size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(results[k].condition.name(), order[k].name()) << k;
        EXPECT_EQ(results[k].order, static_cast<int>(k) + 1);
        EXPECT_EQ(results[k].avatar, results[k].condition.avatar == StudyAvatar::SA ? "SA_female" : da.name);
        // The fitted avatars' hands are on the controllers (the accuracy evaluation's figure is
        // under 0.5 cm); the uniform ones' are centimetres off, and their proportions are not the user's.
        if (results[k].condition.method == ScalingMethod::Fitted) {
            EXPECT_LT(results[k].impression.handErrorMetres, 0.01) << results[k].condition.name();
            EXPECT_LT(results[k].impression.proportionMismatch, 1e-9) << results[k].condition.name();
        } else {
            EXPECT_GT(results[k].impression.handErrorMetres, 0.01) << results[k].condition.name();
            EXPECT_GT(results[k].impression.proportionMismatch, 0.02) << results[k].condition.name();
        }
    }
    EXPECT_TRUE(std::filesystem::exists(dir / ("P07_" + da.name + ".glb")));
    // One row per condition, in the order shown.
    std::vector<std::string> lines;
    std::istringstream text(readWholeFile(csv));
    for (std::string line; std::getline(text, line);) lines.push_back(line);
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0], questionnaireCsvHeader());
    for (size_t k = 0; k < 4; ++k) EXPECT_THAT(lines[k + 1], HasSubstr("P07," + std::to_string(k + 1) + "," + order[k].name() + ","));
    EXPECT_EQ(participantsBefore(csv, "P08"), 1);
    EXPECT_EQ(participantsBefore(csv, "P07"), 0);

    // Without the walk-in there are no offsets to show any avatar with.
    who.profile.walkin.reset();
    EXPECT_THAT(inputErrorOf([&] { runStudySession(who, csv, dir); }), HasSubstr("walkin: missing"));
}

}  // namespace
}  // namespace fa
