// `study --desktop` (ctest runs this under xvfb-run): the four conditions in the window, each
// with its avatar and fitting, the simulated user doing the exercises, the questionnaire
// answered by the simulated participant (FITTED_AVATARS_STUDY_ANSWERS=simulated) through the
// same panel state the mouse fills, each response in the study CSV in the participant's
// Latin-square order, the same order and avatars the headless study gives; with no display the
// study runs headless and says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "command_support.h"

namespace fa {
namespace {

using testing_support::runFittedAvatars;

class DesktopStudy : public testing_support::ScratchDirTest {
protected:
    // One participant's calibration for every test: a simulated one, calibrated by `calibrate`.
    static void SetUpTestSuite() {
        profileDir() = std::filesystem::temp_directory_path() / ("fa_test_" + std::to_string(getpid()) + "_DesktopStudyProfile");
        std::filesystem::create_directories(profileDir());
        const std::string rec = (profileDir() / "rec.csv").string();
        ASSERT_EQ(runFittedAvatars("simulate calibration --seed 2 --out " + rec, profileDir(), "simulate").status, 0);
        ASSERT_EQ(runFittedAvatars("calibrate " + rec + " --out " + (profileDir() / "profile.json").string(), profileDir(),
                                   "calibrate")
                      .status,
                  0);
    }
    static void TearDownTestSuite() { std::filesystem::remove_all(profileDir()); }
    static std::filesystem::path& profileDir() {
        static std::filesystem::path dir;
        return dir;
    }
    std::string study(const std::string& how, const std::string& csv) const {
        return "study " + how + " --profile " + (profileDir() / "profile.json").string() +
               " --participant P7 --gender male --index 2 --csv " + path(csv) + " --out " + path("out");
    }
};

// Each row's participant, order, condition and avatar (the answers differ: the window's user
// did other exercises than the headless one's).
std::vector<std::string> rowsOf(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> rows;
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string participant, order, condition, type, method, avatar;
        std::getline(s, participant, ',');
        std::getline(s, order, ',');
        std::getline(s, condition, ',');
        std::getline(s, type, ',');
        std::getline(s, method, ',');
        std::getline(s, avatar, ',');
        rows.push_back(participant + " " + order + " " + condition + " " + avatar);
    }
    return rows;
}

const char* kScripted = "FITTED_AVATARS_SIM_PACE=fast FITTED_AVATARS_STUDY_ANSWERS=simulated "
                        "FITTED_AVATARS_WINDOW=480x270 FA_VULKAN_VALIDATION=1 ";

TEST_F(DesktopStudy, FourConditionsInTheWindowInTheLatinSquaresOrder) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const auto r = runFittedAvatars(study("--desktop", "window.csv"), dir, "window", kScripted);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("in a desktop window"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    // The exercises ran in every condition, judged on that condition's avatar.
    size_t conditions = 0, met = 0;
    for (size_t at = 0; (at = r.out.find("touch prompts: 3 of 3 met", at)) != std::string::npos; ++at) ++met;
    for (size_t at = 0; (at = r.out.find("condition ", at)) != std::string::npos; ++at) ++conditions;
    EXPECT_EQ(met, 4u) << r.out;
    EXPECT_GE(conditions, 4u) << r.out;

    const auto h = runFittedAvatars(study("--headless", "headless.csv"), dir, "headless");
    ASSERT_EQ(h.status, 0) << h.err;
    const std::vector<std::string> window = rowsOf(path("window.csv")), headless = rowsOf(path("headless.csv"));
    ASSERT_EQ(window.size(), 4u);
    EXPECT_EQ(window, headless);
    // Row 3 of the square: the participant's order is not the square's first row.
    EXPECT_NE(window[0].find(" 1 "), std::string::npos);
    std::vector<std::string> conditionsSeen;
    for (const std::string& row : window) conditionsSeen.push_back(row.substr(row.find(' ', 3) + 1, 10));
    std::sort(conditionsSeen.begin(), conditionsSeen.end());
    EXPECT_TRUE(std::adjacent_find(conditionsSeen.begin(), conditionsSeen.end()) == conditionsSeen.end());
}

TEST_F(DesktopStudy, WithoutADisplayTheStudyRunsHeadless) {
    const auto r = runFittedAvatars(study("--desktop", "study.csv"), dir, "nodisplay", "env -u DISPLAY -u WAYLAND_DISPLAY ");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("no display to open a window on; running the study headless instead"), std::string::npos) << r.out;
    EXPECT_EQ(rowsOf(path("study.csv")).size(), 4u);
}

TEST_F(DesktopStudy, ABadAnswersSettingIsNamed) {
    const auto r = runFittedAvatars(study("--desktop", "study.csv"), dir, "bad", "FITTED_AVATARS_STUDY_ANSWERS=mouse ");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("FITTED_AVATARS_STUDY_ANSWERS: 'mouse' is not 'simulated'"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("study.csv")));
}

// A --csv that is not the study's is refused before anything runs: before the window opens
// (once only after the first condition's exercises and questionnaire), before the different
// avatar is made, and the same headless; the file is left as it was.
TEST_F(DesktopStudy, ACsvThatIsNotTheStudysIsRefusedBeforeAnyCondition) {
    const std::string text = "name,age\nAda,36\n";
    std::ofstream(path("people.csv")) << text;
    for (const char* how : {"--desktop", "--headless"}) {
        SCOPED_TRACE(how);
        const auto r = runFittedAvatars(study(how, "people.csv"), dir, "notstudy", kScripted);
        EXPECT_EQ(r.status, 2) << r.out << r.err;
        EXPECT_EQ(r.err, path("people.csv") + ":1: not the study's questionnaire CSV (header differs)\n");
        EXPECT_EQ(r.out.find("condition 1"), std::string::npos) << r.out;
        EXPECT_FALSE(std::filesystem::exists(path("out"))) << "made the avatars of a study that cannot be saved";
        std::ifstream in(path("people.csv"));
        EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), text);
    }
}

}  // namespace
}  // namespace fa
