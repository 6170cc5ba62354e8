// The headset's in-scene panel (issue 7) in `fitted-avatars session --xr`, through the real
// loader with the core validation layer (and, drawn, the Vulkan validation layer; any message
// fails): the panel is in both eyes' images where panel_layout.h stands it (against the same
// session drawn without it, FITTED_AVATARS_XR_PANEL=off), and the simulator's simulated user,
// after its calibration and exercises, answers the questionnaire by pointing its controller at
// the panel's buttons and pulling the trigger, its answers arriving in questionnaire.csv with
// the paper's scores. The answering runs headless: the panel's ImGui frames are laid out and
// clicked without drawing (panel_ui.h); xr_exercises_test's drawn session answers too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

#include "atomic_file.h"
#include "command_support.h"
#include "panel_layout.h"
#include "png_fixture.h"
#include "questionnaire.h"
#include "recording_io.h"
#include "xr_test_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

constexpr int kWidth = 160, kHeight = 180;

std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::vector<std::string> found;
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) found.push_back(line);
    return found;
}

class XrPanel : public ScratchDirTest {
protected:
    // every: keep every every-th frame's eye images, 0 none. view: WxH a view.
    CommandResult session(const std::string& recording, const std::string& tag, int every) {
        const std::string view = std::to_string(kWidth) + "x" + std::to_string(kHeight);
        useSimulatorRuntime(dir / ("validation_" + tag + ".txt"), recording);
        ScopedEnv env{{"FITTED_AVATARS_SIM_VIEW", view}, {"FA_VULKAN_VALIDATION", "1"}};
        if (every > 0) {
            env.set("FITTED_AVATARS_SIM_FRAMES", path("frames_" + tag));
            env.set("FITTED_AVATARS_SIM_FRAMES_EVERY", std::to_string(every));
        }
        // --avatar: no avatar chooser (xr_chooser_test's), whose preview avatar would stand in
        // the mirror beside the panel, in the session with the panel only.
        const CommandResult r =
            runFittedAvatars("session --xr --no-spectator --avatar SA_male --out " + path("live_" + tag), dir, tag);
        EXPECT_EQ(validationMessages(dir / ("validation_" + tag + ".txt")), "") << tag;
        for (const std::string* text : {&r.out, &r.err})
            for (const char* prefix : {"OpenXR WARNING", "OpenXR ERROR"})
                EXPECT_TRUE(linesStartingWith(*text, prefix).empty()) << *text;
        EXPECT_EQ(r.err.find("Vulkan validation"), std::string::npos) << r.err;
        // The Vulkan layer was on, so its silence counts.
        EXPECT_NE(r.out.find(", with VK_LAYER_KHRONOS_validation"), std::string::npos) << r.out;
        return r;
    }
};

// Four seconds of the calibration (the T-pose and into the arm circles), drawn with the panel
// and without it: the eye images differ inside the panel as its placement projects it (the
// mirror stands before the HMD's first pose then, and so does the panel), and nowhere else.
TEST_F(XrPanel, ThePanelIsInBothEyesWhereItsLayoutStandsIt) {
    ASSERT_EQ(runFittedAvatars("simulate calibration --seed 4 --out " + path("rec.csv"), dir, "simulate").status, 0);
    Recording rec = readRecording(path("rec.csv"));
    rec.frames.resize(360);
    rec.events.clear();
    writeRecording(path("short.csv"), rec);
    constexpr int kEvery = 90;
    const CommandResult with = session(path("short.csv"), "panel", kEvery);
    EXPECT_EQ(with.status, 1) << "the recording ends mid-calibration: " << with.err;
    const CommandResult without = [&] {
        const ScopedEnv noPanel("FITTED_AVATARS_XR_PANEL", "off");
        return session(path("short.csv"), "plain", kEvery);
    }();
    EXPECT_EQ(without.status, 1) << without.err;

    // The HMD of each frame, and the first one seen (which places the mirror and the panel).
    auto hmdAt = [&](size_t k) -> std::optional<Pose> {
        for (const DeviceSample& s : rec.frames[k].samples)
            if (rec.devices[s.device].kind == DeviceKind::Hmd) return s.pose;
        return std::nullopt;
    };
    std::optional<Pose> first;
    for (size_t k = 0; k < rec.frames.size() && !first; ++k) first = hmdAt(k);
    ASSERT_TRUE(first);
    const PanelPlacement panel = panelBesideMirror(*first);

    int compared = 0;
    for (size_t k = 0; k < rec.frames.size(); k += kEvery) {
        const std::optional<Pose> head = hmdAt(k);
        if (!head) continue;
        for (const char* side : {"left", "right"}) {
            char name[40];
            std::snprintf(name, sizeof name, "frame_%06zu_%s.png", k, side);
            ASSERT_TRUE(fs::exists(path("frames_panel") + "/" + name)) << name;
            ASSERT_TRUE(fs::exists(path("frames_plain") + "/" + name)) << name;
            const Picture a = loadPicture(path("frames_panel") + "/" + name), b = loadPicture(path("frames_plain") + "/" + name);
            ASSERT_EQ(a.width, kWidth);
            ASSERT_EQ(b.width, kWidth);
            const Pose eye = simEyePose(*head, side[0] == 'l' ? 0 : 1);
            int inside = 0, insideDiffer = 0, outside = 0, outsideDiffer = 0;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x) {
                    // Well inside: the ray through the pixel's middle meets the panel 8 panel
                    // pixels (8 mm) or more from its edge. Well outside: no ray through the
                    // pixel or its neighbours' middles meets it.
                    const std::optional<glm::dvec2> hit = rayHitPanel(panel, eye.position, simPixelRay(eye, x + 0.5, y + 0.5, kWidth, kHeight));
                    bool near = false;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx)
                            near = near || rayHitPanel(panel, eye.position, simPixelRay(eye, x + 0.5 + dx, y + 0.5 + dy, kWidth, kHeight));
                    const unsigned char *p = a.at(x, y), *q = b.at(x, y);
                    const bool differ = std::abs(p[0] - q[0]) > 8 || std::abs(p[1] - q[1]) > 8 || std::abs(p[2] - q[2]) > 8;
                    if (hit && hit->x > 8 && hit->x < kPanelPixelsWide - 8 && hit->y > 8 && hit->y < kPanelPixelsHigh - 8) {
                        ++inside;
                        insideDiffer += differ;
                    } else if (!near) {
                        ++outside;
                        outsideDiffer += differ;
                    }
                }
            // The panel covers a good part of the eye's picture (the left eye sees more of it).
            EXPECT_GT(inside, kWidth * kHeight / 50) << name;
            // A hand held out in the T-pose may stand before a little of it.
            EXPECT_GE(insideDiffer, 0.85 * inside) << name;
            EXPECT_EQ(outsideDiffer, 0) << name << ": the panel changed pixels outside itself";
            ++compared;
        }
    }
    EXPECT_GE(compared, 6);
}

// How many times a controller's trigger goes down in the recording (both at one row are one press).
int triggerPresses(const Recording& kept) {
    int presses = 0;
    std::vector<int> before(kept.devices.size(), -1);  // -1: not seen on the last row
    for (const Frame& f : kept.frames) {
        std::vector<int> now(kept.devices.size(), -1);
        for (const DeviceSample& d : f.samples)
            if (kept.devices[d.device].kind == DeviceKind::Controller) now[d.device] = d.trigger ? 1 : 0;
        bool pressed = false;
        for (size_t d = 0; d < now.size(); ++d) pressed = pressed || (now[d] == 1 && before[d] == 0);
        presses += pressed;
        before = now;
    }
    return presses;
}

// The questionnaire line the session prints for `answers`, scored as the paper does.
std::string scoredLine(const Answers& answers) {
    const EmbodimentScores want = scoreEmbodiment(answers);
    char line[200];
    std::snprintf(line, sizeof line, "questionnaire: change %.1f, resize accuracy %.1f, ownership %.1f, agency %.1f, SoE %.2f",
                  want.change, want.resizeAccuracy, want.ownership, want.agency, want.soe);
    return line;
}

// The built-in simulated user calibrates, plays the exercises, then answers the questionnaire
// by pointing, in a headless session (nothing drawn, the panel's ImGui frames laid out and
// clicked all the same): the answers asked of it (FITTED_AVATARS_SIM_ANSWERS) arrive in
// questionnaire.csv, scored as the paper does, filed under --participant; and only after the
// profile was saved.
TEST_F(XrPanel, TheSimulatedUsersAnswersArriveInQuestionnaireCsv) {
    const Answers answers = {4, 5, 6, 7, 1, 2, 3, 4, 5, 6, 7};
    useSimulatorRuntime(dir / "validation_pointed.txt");
    // The questionnaire's turn comes after the exercises, which the user plays first.
    const ScopedEnv env{{"FITTED_AVATARS_SIM_ANSWERS", "4,5,6,7,1,2,3,4,5,6,7"}, {"FITTED_AVATARS_SIM_EXERCISES", "play"}};
    const CommandResult s =
        runFittedAvatars("session --xr --headless --participant P07 --out " + path("live_pointed"), dir, "pointed");
    ASSERT_EQ(s.status, 0) << s.out << s.err;
    EXPECT_EQ(validationMessages(dir / "validation_pointed.txt"), "");
    const std::string csv = readWholeFile(path("live_pointed/questionnaire.csv"));
    EXPECT_EQ(csv, questionnaireCsvHeader() + "\n" + questionnaireCsvRow({"P07", 1, "SA_fitted", "SA_male", answers}) + "\n")
        << csv;
    const size_t scored = s.out.find(scoredLine(answers)), saved = s.out.find("profile written to");
    ASSERT_NE(scored, std::string::npos) << s.out;
    ASSERT_NE(saved, std::string::npos) << s.out;
    EXPECT_LT(saved, scored) << "the questionnaire came after the calibration";
    // The simulator said it pointed, and the recording holds only the calibration's two presses.
    EXPECT_NE(s.err.find("answers the questionnaire by pointing (4,5,6,7,1,2,3,4,5,6,7)"), std::string::npos) << s.err;
    EXPECT_EQ(triggerPresses(readRecording(path("live_pointed/recording.csv"))), 2)
        << "the T-pose's and the walk-in's: the questionnaire's presses are not the calibration's";
    // Headless there is no walk-in spot to measure from: no distance from it is claimed.
    EXPECT_EQ(s.out.find("cm from the avatar's joints"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("no avatar waited at a walk-in spot"), std::string::npos) << s.out;
    EXPECT_EQ(s.out.find("with the avatar at x"), std::string::npos) << "the format's default spot is not an avatar's";
    EXPECT_NE(s.out.find("(no avatar stood at a walk-in spot)"), std::string::npos) << s.out;
}

// Without --participant the answers are filed under "headset"; a participant id the CSV
// cannot hold is refused before any runtime is asked for anything.
TEST_F(XrPanel, WithoutParticipantTheAnswersAreFiledUnderHeadset) {
    useSimulatorRuntime(dir / "validation_plain.txt");
    const ScopedEnv standing("FITTED_AVATARS_SIM_EXERCISES", "stand");
    const CommandResult s = runFittedAvatars("session --xr --headless --out " + path("live"), dir, "plain");
    const CommandResult bad = runFittedAvatars("session --xr --headless --participant a,b --out " + path("bad"), dir, "bad");
    ASSERT_EQ(s.status, 0) << s.out << s.err;
    const std::string csv = readWholeFile(path("live/questionnaire.csv"));
    const Answers defaults = {2, 2, 1, 2, 2, 6, 6, 5, 7, 6, 6};  // the built-in user's (sim_pointing.h)
    EXPECT_EQ(csv, questionnaireCsvHeader() + "\n" + questionnaireCsvRow({"headset", 1, "SA_fitted", "SA_male", defaults}) +
                       "\n")
        << csv;
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("--participant 'a,b' must be non-empty, without commas"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(path("bad")));
}

// A bad answer list fails the runtime's instance creation, naming the item.
TEST_F(XrPanel, ABadAnswerListIsNamed) {
    useSimulatorRuntime(dir / "validation.txt");
    ScopedEnv answers("FITTED_AVATARS_SIM_ANSWERS", "4,5,x,1,1,1,1,1,1,1,1");
    const CommandResult s = runFittedAvatars("session --xr --headless --out " + path("live"), dir, "bad");
    answers.set("FITTED_AVATARS_SIM_ANSWERS", "4,5");
    const CommandResult few = runFittedAvatars("session --xr --headless --out " + path("live"), dir, "few");
    EXPECT_EQ(s.status, 1);
    EXPECT_NE(s.err.find("FITTED_AVATARS_SIM_ANSWERS: item 3 'x' is not an answer 1..7"), std::string::npos) << s.err;
    EXPECT_EQ(few.status, 1);
    EXPECT_NE(few.err.find("FITTED_AVATARS_SIM_ANSWERS: 2 answers, the questionnaire has 11"), std::string::npos)
        << few.err;
}

}  // namespace
}  // namespace fa
