// `study --xr --headless` (issue 7): one participant's four conditions in one OpenXR session,
// through the real loader with the core validation layer and the simulator runtime, whose
// built-in user (calibrated in an earlier session, FITTED_AVATARS_SIM_START=exercises) does
// each condition's exercises and answers each questionnaire by pointing, each condition from
// the previous "done" (FITTED_AVATARS_SIM_CONDITIONS, sim_conditions.h). The rows go into the
// study's one CSV beside those the headless and desktop study file.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "command_support.h"
#include "profile_io.h"
#include "questionnaire.h"
#include "recording_io.h"
#include "study_design.h"
#include "xr_profile_fixture.h"
#include "xr_test_support.h"

namespace fa {
namespace {

using namespace testing_support;
namespace fs = std::filesystem;

int linesWith(const std::string& text, const std::string& part) {
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.find(part) != std::string::npos;
    return n;
}

std::vector<std::string> linesOf(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

class XrStudy : public ScratchDirTest {
protected:
    std::string calibratedProfile() { return calibratedHeadsetProfile(dir); }
    // study --xr --headless with the runtime's user doing `conditions` conditions.
    CommandResult study(const std::string& args, const std::string& tag, const std::string& conditions = "4") {
        useSimulatorRuntime(dir / ("validation_" + tag + ".txt"));
        const testing_support::ScopedEnv env{{"FITTED_AVATARS_SIM_START", "exercises"},
                                             {"FITTED_AVATARS_SIM_EXERCISES", "play"},
                                             {"FITTED_AVATARS_SIM_CONDITIONS", conditions},
                                             {"FITTED_AVATARS_SIM_ANSWERS", "3,2,2,3,2,5,6,5,6,6,5"},
                                             {"FITTED_AVATARS_EXERCISE_SEED", "3"}};
        return runFittedAvatars("study " + args, dir, tag);
    }
    const Answers pointed = {3, 2, 2, 3, 2, 5, 6, 5, 6, 6, 5};
};

// Participant P2 arrives second (a first participant's row is in the CSV already, as the
// headless study files it): row 1 of the Latin square, each condition's avatar, the answers
// the runtime's user pointed at, in the order shown, after the first participant's row.
TEST_F(XrStudy, FourConditionsInTheLatinSquareOrderIntoTheStudyCsv) {
    const std::string profile = calibratedProfile();
    const QuestionnaireResponse first{"P1", 1, "SA_uniform", "SA_male", {4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4}};
    fs::create_directories(path("out"));
    recordResponse(path("out/study.csv"), first);
    const CommandResult r =
        study("--xr --headless --profile " + profile + " --participant P2 --gender male --out " + path("out"), "four");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    expectNoXrValidationMessages(dir / "validation_four.txt", r.out, r.err);
    const std::vector<StudyCondition> order = conditionOrder(1);
    const DifferentAvatar da = differentAvatar(readProfile(profile), BodyGender::Male);
    std::string csv = questionnaireCsvHeader() + "\n" + questionnaireCsvRow(first) + "\n";
    for (size_t k = 0; k < order.size(); ++k) {
        const std::string avatar = order[k].avatar == StudyAvatar::SA ? "SA_male" : da.name;
        csv += questionnaireCsvRow({"P2", int(k) + 1, order[k].name(), avatar, pointed}) + "\n";
        // A line as each condition begins, and its exercises played to the end.
        EXPECT_EQ(linesWith(r.out, "condition " + std::to_string(k + 1) + " of 4: " + order[k].name() + ", the avatar " +
                                       avatar),
                  1)
            << r.out;
    }
    EXPECT_EQ(readWholeFile(path("out/study.csv")), csv);
    EXPECT_TRUE(fs::exists(path("out/P2_" + da.name + ".glb")));
    EXPECT_EQ(linesWith(r.out, "touch prompts met, 3 balls in and 0 missed, ended in done"), 4) << r.out;
    EXPECT_EQ(linesWith(r.out, "questionnaire: saved to"), 4) << r.out;
    // Each condition's exercises recorded, for `animate` with that condition's avatar.
    for (size_t k = 0; k < order.size(); ++k) {
        const std::string file = path("out/P2_" + std::to_string(k + 1) + "_" + order[k].name() + "_exercises.csv");
        ASSERT_TRUE(fs::exists(file)) << file;
        EXPECT_GT(readRecording(file).frames.size(), 90u * 20) << file;
    }
}

// A runtime user who stops after two conditions leaves the study unfinished: said, status 1,
// the two rows answered kept. The simulator's variable is checked too.
TEST_F(XrStudy, ASessionEndedEarlyKeepsTheAnswersGiven) {
    const std::string profile = calibratedProfile();
    const std::string args = "--xr --headless --profile " + profile + " --participant P3 --gender female --index 2 --out " +
                             path("out");
    const CommandResult r = study(args, "two", "2");
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const std::vector<StudyCondition> order = conditionOrder(2);
    EXPECT_NE(r.err.find("fitted-avatars study: the OpenXR session ended during condition 3 of 4 (" + order[2].name() +
                         "): 2 questionnaires saved to"),
              std::string::npos)
        << r.err;
    const std::vector<std::string> rows = linesOf(readWholeFile(path("out/study.csv")));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2].rfind("P3,2," + order[1].name() + ",", 0), 0u) << rows[2];
    const CommandResult bad = study(args, "bad", "four");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("FITTED_AVATARS_SIM_CONDITIONS 'four' is not a number of conditions 1..8"), std::string::npos)
        << bad.err;
}

// Refused up front, before a condition runs: a profile whose devices the runtime lacks (after
// the runtime is asked), a CSV that is not the study's, a profile without the T-pose record,
// and a simulated body (the runtime's user is the participant).
TEST_F(XrStudy, WhatCannotRunIsRefused) {
    const std::string profile = calibratedProfile();
    Profile foreign = readProfile(profile), older = readProfile(profile);
    foreign.roles[index(BodyPart::RightFoot)] = "user_vive_tracker_htcx_role_chest";
    older.tpose.reset();
    writeProfile(path("foreign.json"), foreign);
    writeProfile(path("older.json"), older);
    const std::string who = " --participant P4 --gender male --out " + path("out");
    const CommandResult a = study("--xr --headless --profile " + path("foreign.json") + who, "foreign");
    EXPECT_EQ(a.status, 2) << a.out << a.err;
    EXPECT_NE(a.err.find("the profile's right_foot device 'user_vive_tracker_htcx_role_chest' is not one of this OpenXR "
                         "session's devices"),
              std::string::npos)
        << a.err;
    const CommandResult b = study("--xr --headless --profile " + path("older.json") + who, "older");
    EXPECT_EQ(b.status, 2);
    EXPECT_NE(b.err.find("older.json: the profile has no T-pose record"), std::string::npos) << b.err;
    writeFileAtomically(path("notes.csv"), "participant,remark\nP1,hello\n");
    const CommandResult c = study("--xr --headless --profile " + profile + who + " --csv " + path("notes.csv"), "csv");
    EXPECT_EQ(c.status, 2);
    EXPECT_NE(c.err.find("notes.csv:1: not the study's questionnaire CSV"), std::string::npos) << c.err;
    const CommandResult d = study("--xr --headless --simulate body.json --profile " + profile + who, "simulate");
    EXPECT_EQ(d.status, 2);
    EXPECT_NE(d.err.find("--simulate with --xr: the OpenXR runtime's user is the participant"), std::string::npos)
        << d.err;
    for (const CommandResult* r : {&a, &b, &c, &d}) {
        EXPECT_FALSE(fs::exists(path("out/study.csv"))) << r->err;
        EXPECT_EQ(linesWith(r->out, "condition 1 of 4"), 0) << r->out;
    }
    EXPECT_EQ(readWholeFile(path("notes.csv")), "participant,remark\nP1,hello\n");
}

}  // namespace
}  // namespace fa
