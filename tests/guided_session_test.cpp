// The guided session with the simulated user following its prompts (app/guided_session.h):
// a first-time user's whole calibration and how long its exercises take, devices dropping
// out mid-session, and one step redone without the others. Against the simulated truth.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration_goals.h"
#include "calibration_truth.h"
#include "error.h"
#include "guided_session.h"

namespace fa {
namespace {

using namespace testing_support;

void expectWithinGoals(const Profile& p, const CalibrationTruth& truth, const std::string& name) {
    testing_support::expectWithinGoals(compareWithTruth(p, truth), name, HipGoal::Checked);
}

double promptTime(const GuidedSessionResult& r, SessionPrompt p) {
    for (const auto& [t, prompt] : r.prompts)
        if (prompt == p) return t;
    ADD_FAILURE() << "no prompt " << sessionPromptText(p);
    return 0;
}

const SimActivitySpan* span(const GuidedSessionResult& r, SimActivity a) {
    for (const SimActivitySpan& s : r.activities)
        if (s.activity == a) return &s;
    ADD_FAILURE() << "the user never did " << simActivityName(a);
    return nullptr;
}

bool did(const GuidedSessionResult& r, SimActivity a) {
    for (const SimActivitySpan& s : r.activities)
        if (s.activity == a) return true;
    return false;
}

void expectSameProfile(const Profile& a, const Profile& b, const std::string& name) {
    EXPECT_NEAR(a.measurements.armLengthLeft, b.measurements.armLengthLeft, 1e-9) << name;
    EXPECT_NEAR(a.measurements.armLengthRight, b.measurements.armLengthRight, 1e-9) << name;
    EXPECT_NEAR(a.measurements.neckLength, b.measurements.neckLength, 1e-9) << name;
    EXPECT_LT(glm::distance(a.joints.leftShoulder, b.joints.leftShoulder), 1e-9) << name;
    EXPECT_LT(glm::distance(a.joints.neck, b.joints.neck), 1e-9) << name;
    EXPECT_LT(glm::distance(a.headCenter, b.headCenter), 1e-9) << name;
    ASSERT_TRUE(a.walkin && b.walkin) << name;
    EXPECT_NEAR(a.walkin->time, b.walkin->time, 1e-12) << name;
}

TEST(GuidedSession, AFirstTimeUserCalibratesWithinTheGoalsInUnderAMinuteOfExercise) {
    for (std::uint64_t seed : {1, 2, 3, 4}) {
        const std::string name = "seed " + std::to_string(seed);
        GuidedSessionOptions o;
        o.seed = seed;
        const GuidedSessionResult r = runGuidedSession(o, {});
        ASSERT_TRUE(r.truth) << name;
        expectWithinGoals(r.profile, *r.truth, name);
        ASSERT_EQ(r.exercises.size(), 3u) << name;
        EXPECT_GT(r.exerciseSeconds, 10.0) << name;   // no exercise converges at once
        EXPECT_LT(r.exerciseSeconds, 60.0) << name;   // the paper's figure
        EXPECT_EQ(r.pauses, 0) << name;               // 1-5 sample dropouts never pause it
        // The recording calibrates offline to the same profile (session-flow.md).
        expectSameProfile(calibrateRecording(r.recording, {}), r.profile, name);
    }
}

// The user starts each exercise after its prompt and stops soon after the flow moves on.
TEST(GuidedSession, TheUserCirclesItsArmsFromThePromptUntilTheShouldersConverge) {
    const GuidedSessionResult r = runGuidedSession({}, {});
    const SimActivitySpan* circles = span(r, SimActivity::ArmCircles);
    const SimActivitySpan* head = span(r, SimActivity::HeadRotations);
    ASSERT_TRUE(circles && head);
    const double asked = promptTime(r, SessionPrompt::ArmCircles), stop = promptTime(r, SessionPrompt::HeadRotations);
    EXPECT_GE(circles->start, asked + 0.5);
    EXPECT_LE(circles->start, asked + 1.0);
    EXPECT_GT(circles->end, stop);
    EXPECT_LE(circles->end, stop + 1.3);   // a moment to notice, then winding down
    // The head prompt is the shoulders' convergence: the step ended there.
    EXPECT_NEAR(r.times.armCircles, stop, 0.02);
    EXPECT_GE(head->start, stop + 0.5);
    EXPECT_LE(span(r, SimActivity::LeftLegSwings)->end, promptTime(r, SessionPrompt::RightLegSwings) + 1.3);
}

TEST(GuidedSession, DevicesDroppingOutPauseTheSessionByRoleAndItResumes) {
    GuidedSessionOptions o;
    o.seed = 2;
    // A controller during the arm circles, the waist tracker during the head rotations, and a
    // foot tracker before step 1 (no roles yet: named by its kind).
    o.simulation.outages = {{BodyPart::LeftHand, 4.0, 2.0}, {BodyPart::Root, 14.0, 1.5}, {BodyPart::LeftFoot, 0.5, 1.0}};
    std::vector<std::string> log;
    const GuidedSessionResult r = runGuidedSession(o, [&](const std::string& l) { log.push_back(l); });
    auto said = [&](const std::string& text) {
        for (const std::string& l : log)
            if (l.find(text) != std::string::npos) return true;
        return false;
    };
    EXPECT_EQ(r.pauses, 3);
    EXPECT_TRUE(said("session paused at")) << "no pause";
    EXPECT_TRUE(said("a tracker (")) << "the foot tracker before step 1, by kind";
    EXPECT_TRUE(said("the left controller (" + r.profile.roles[index(BodyPart::LeftHand)] + ") is not tracked"));
    EXPECT_TRUE(said("the waist tracker (" + r.profile.roles[index(BodyPart::Root)] + ") is not tracked"));
    EXPECT_TRUE(said("session resumed at"));
    // Each pause lasts the outage (and the moment it takes to notice, 0.25 s), not more.
    EXPECT_NEAR(r.pausedSeconds, 2.0 + 1.5 + 1.0 - 3 * 0.25, 0.1);
    ASSERT_TRUE(r.truth);
    expectWithinGoals(r.profile, *r.truth, "with dropouts");
    // The exercise time leaves the pauses out, and the recording holds them, so it calibrates
    // offline to the same profile.
    EXPECT_LT(r.exerciseSeconds, 60.0);
    int events = 0;
    for (const RecordingEvent& e : r.recording.events) events += e.name == "pause" || e.name == "resume";
    EXPECT_EQ(events, 6);
    expectSameProfile(calibrateRecording(r.recording, {}), r.profile, "offline");
}

TEST(GuidedSession, RedoingOneStepRunsOnlyItsExerciseAndReplacesOnlyItsMeasurements) {
    GuidedSessionOptions first;
    first.seed = 4;
    const GuidedSessionResult full = runGuidedSession(first, {});
    ASSERT_TRUE(full.truth);
    // A profile whose head rotations went wrong: the neck 4 cm off, the head centre too.
    Profile previous = full.profile;
    previous.joints.neck += Vec3(0.0, 0.04, 0.0);
    previous.headCenter = Vec3(0.03, 0.0, 0.15);

    GuidedSessionOptions o = first;
    o.previous = &previous;
    o.redo = CalibrationStep::HeadRotations;
    const GuidedSessionResult r = runGuidedSession(o, {});
    ASSERT_EQ(r.exercises.size(), 1u);
    EXPECT_EQ(r.exercises[0].step, CalibrationStep::HeadRotations);
    EXPECT_FALSE(did(r, SimActivity::ArmCircles)) << "circled the arms while only 2b was redone";
    EXPECT_FALSE(did(r, SimActivity::LeftLegSwings)) << "swung a leg while only 2b was redone";
    // The new neck is the truth's again; the arms, shoulders and hips are the previous profile's.
    const CalibrationErrors e = compareWithTruth(r.profile, *full.truth);
    EXPECT_LT(e.neckCentre, kNeckTolerance);
    EXPECT_LT(e.headCentre, 0.02);  // the grid's figure in the README is 1.3 cm on 24 users
    EXPECT_GT(glm::distance(r.profile.headCenter, previous.headCenter), 0.03) << "the wrong head centre kept";
    EXPECT_EQ(r.profile.measurements.armLengthLeft, previous.measurements.armLengthLeft);
    EXPECT_LT(glm::distance(r.profile.joints.leftShoulder, previous.joints.leftShoulder), 0.005);
    ASSERT_TRUE(r.profile.hips);
    EXPECT_EQ(r.profile.hips->leftInRoot, previous.hips->leftInRoot);
    EXPECT_EQ(r.profile.fit[static_cast<int>(FitName::LeftShoulder)]->points,
              previous.fit[static_cast<int>(FitName::LeftShoulder)]->points);
    ASSERT_TRUE(r.profile.walkin);  // the walk-in redone
    EXPECT_LT(r.profile.walkin->time, full.profile.walkin->time);  // a shorter session

    // The walk-in alone: no T-pose, no exercise, the measurements untouched.
    o.previous = &full.profile;
    o.redo = CalibrationStep::WalkIn;
    const GuidedSessionResult w = runGuidedSession(o, {});
    EXPECT_TRUE(w.exercises.empty());
    EXPECT_FALSE(did(w, SimActivity::TPose)) << "a T-pose of step 1 before the walk-in alone";
    EXPECT_EQ(w.profile.measurements.armLengthRight, full.profile.measurements.armLengthRight);
    EXPECT_EQ(w.profile.joints.neck, full.profile.joints.neck);
    ASSERT_TRUE(w.profile.walkin);
    EXPECT_LT(w.profile.walkin->time, 12.0);
}

TEST(GuidedSession, RedoStepsAreTheOnesWithAnExercise) {
    EXPECT_EQ(parseRedoStep("2a"), CalibrationStep::ArmCircles);
    EXPECT_EQ(parseRedoStep("4"), CalibrationStep::WalkIn);
    EXPECT_EQ(parseRedoStep("1"), CalibrationStep::TPose);
    EXPECT_FALSE(parseRedoStep("3"));
    EXPECT_FALSE(parseRedoStep("2d"));
    EXPECT_FALSE(parseRedoStep(""));
}


// A device that never comes back: the session waits, and in the end says for what.
TEST(GuidedSession, ADeviceThatNeverReturnsIsNamedWhenTheSessionGivesUp) {
    GuidedSessionOptions o;
    o.maxSeconds = 60;
    o.simulation.outages = {{BodyPart::RightFoot, 10.0, 1e6}};
    try {
        runGuidedSession(o, {});
        ADD_FAILURE() << "finished without the right foot tracker";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("had not finished after 60 s"), std::string::npos) << what;
        EXPECT_NE(what.find("the right foot tracker ("), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace fa
