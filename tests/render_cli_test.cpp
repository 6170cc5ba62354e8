// `fitted-avatars render` end to end: a simulated calibration, its profile, and a picture of
// each view, with the Vulkan validation layer on (FA_VULKAN_VALIDATION=1: the verb fails on any
// warning or error); and every way the input can be wrong.
#include <gtest/gtest.h>

#include <cstdlib>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

#include "command_support.h"
#include "avatar_source.h"
#include "spring_avatar.h"
#include "spring_vrm.h"
#include "test_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using testing_support::CommandResult;

// One calibration recording and its profile for the whole file (the walk-in press is at
// 77.5 s of the calibration script).
class RenderCli : public testing_support::ScratchDirTest {
protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        ASSERT_EQ(run("simulate calibration --seed 3 --out " + path("cal.csv")).status, 0);
        ASSERT_EQ(run("calibrate " + path("cal.csv") + " --out " + path("p.json")).status, 0);
    }
    const testing_support::ScopedEnv validation_{"FA_VULKAN_VALIDATION", "1"};
    CommandResult run(const std::string& args) { return testing_support::runFittedAvatars(args, dir, "cmd"); }
    std::string render(const std::string& rest) {
        return "render " + path("cal.csv") + " --profile " + path("p.json") + " " + rest;
    }
};

size_t oneLine(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST_F(RenderCli, WritesAPngOfEachView) {
    for (const char* view : {"mirror", "top", "first-person"}) {
        const std::string out = path(std::string(view) + ".png");
        const CommandResult r = run(render("--time 78 --view " + std::string(view) + " --out " + out));
        ASSERT_EQ(r.status, 0) << view << ": " << r.err;
        EXPECT_NE(r.out.find(std::string(view) + " view of SA_male at 78 s"), std::string::npos) << r.out;
        int w = 0, h = 0, channels = 0;
        stbi_uc* pixels = stbi_load(out.c_str(), &w, &h, &channels, 4);
        ASSERT_NE(pixels, nullptr) << view;
        EXPECT_EQ(w, 1280);
        EXPECT_EQ(h, 720);
        // Not a blank picture: the room, the avatar and the devices give many colours.
        size_t changes = 0;
        for (int i = 1; i < w * h; ++i) changes += pixels[i * 4] != pixels[(i - 1) * 4];
        stbi_image_free(pixels);
        EXPECT_GT(changes, 5000u) << view;
        EXPECT_FALSE(fs::exists(out + ".tmp"));
    }
    // Another moment is another picture (the user is doing arm circles at 10 s).
    ASSERT_EQ(run(render("--time 10 --view mirror --out " + path("early.png"))).status, 0);
    EXPECT_NE(fs::file_size(path("early.png")), 0u);
    std::ifstream a(path("early.png"), std::ios::binary), b(path("mirror.png"), std::ios::binary);
    const std::string early((std::istreambuf_iterator<char>(a)), {}), late((std::istreambuf_iterator<char>(b)), {});
    EXPECT_NE(early, late);
}

// Where the picture shows a controller's colour (the left red, the right green): the mean x
// of its pixels, -1 when there are none.
double meanXOf(const std::string& png, bool red) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* p = stbi_load(png.c_str(), &w, &h, &channels, 4);
    if (!p) return -2;
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const stbi_uc* c = p + (size_t(y) * w + x) * 4;
            // By ratios: the mirror's tint pales the reflection (a red of 209,104,103), while
            // skin in shade stays under 1.5 times as red as green.
            const double r = c[0], g = c[1], b = c[2];
            const bool match = red ? (r > 1.6 * g && r > 1.6 * b && r > 80) : (g > 1.5 * r && g > 1.4 * b && g > 80);
            if (match) sum += x, ++n;
        }
    stbi_image_free(p);
    return n > 20 ? sum / n / w : -1;  // as a fraction of the width
}

TEST_F(RenderCli, AtTheWalkInTheLeftControllerIsOnTheLeftOfTheMirrorAndOfTheTopView) {
    // 78 s: the user stands in the T-pose where they pressed at the walk-in, facing the mirror.
    for (const char* view : {"mirror", "top"}) {
        const std::string out = path(std::string(view) + ".png");
        ASSERT_EQ(run(render("--time 78 --view " + std::string(view) + " --out " + out)).status, 0) << view;
        const double left = meanXOf(out, true), right = meanXOf(out, false);
        EXPECT_GT(left, 0.0) << view << ": no red controller in the picture";
        EXPECT_LT(left, 0.5) << view;
        EXPECT_GT(right, 0.5) << view;
    }
}

TEST_F(RenderCli, BadTimeIsExitTwoWithOneLine) {
    for (const char* t : {"abc", "12s", "nan", "-1", "1000"}) {
        const CommandResult r = run(render(std::string("--time ") + t + " --view top --out " + path("x.png")));
        EXPECT_EQ(r.status, 2) << t;
        EXPECT_EQ(oneLine(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find("--time"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("x.png")));
    }
}

TEST_F(RenderCli, MissingOrUnknownViewIsExitTwo) {
    CommandResult r = run(render("--time 78 --out " + path("x.png")));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--view is required"), std::string::npos) << r.err;
    r = run(render("--time 78 --view sideways --out " + path("x.png")));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--view 'sideways'"), std::string::npos) << r.err;
    EXPECT_EQ(run(render("--view top --out " + path("x.png"))).status, 2);  // no --time
    EXPECT_EQ(run("render " + path("cal.csv") + " --time 78 --view top --out " + path("x.png")).status, 2);
    EXPECT_EQ(run(render("--time 78 --view top --avatar XL_male --out " + path("x.png"))).status, 2);
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(RenderCli, NoVulkanDeviceIsAClearErrorAndExitOne) {
    // The loader finds no driver: nothing to render with, which is not the input's fault.
    const testing_support::ScopedEnv noDriver("VK_ICD_FILENAMES", "/nonexistent/fitted-avatars-icd.json");
    const CommandResult r = run(render("--time 78 --view mirror --out " + path("x.png")));
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("no Vulkan device"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(RenderCli, HelpDescribesTheViews) {
    const CommandResult r = run("render --help");
    EXPECT_EQ(r.status, 0);
    for (const char* word : {"--time", "--profile", "--avatar", "mirror", "first-person", "top", "FA_VULKAN_VALIDATION"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

std::string bytesOf(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Spring bones (issue 21): a VRM 0.x avatar with hair cards on spring joints. The springs are
// stepped from the recording's start, so the same moment gives the same picture, byte for
// byte; off, the hair rests as modelled, which is another picture.
TEST_F(RenderCli, SpringBonesGiveTheSamePictureAtTheSameMomentAndTheSwitchTurnsThemOff) {
    Avatar hair = resolveAvatar("SA_male");  // the build's .glb, not made anew (3 s under ASan)
    const int firstHair = static_cast<int>(hair.skeleton.joints.size());
    testing_support::addHair(hair, {.strands = 8, .jointsPerStrand = 4, .colliders = 1, .drawn = true});
    std::vector<int> roots;
    for (int s = 0; s < 8; ++s) roots.push_back(firstHair + 4 * s);
    {
        std::ofstream out(path("hair.vrm"), std::ios::binary);
        out << testing_support::joinGlb(testing_support::vrm0WithSprings(hair, roots));
    }
    const std::string common = "--time 78 --view mirror --avatar " + path("hair.vrm");
    for (const char* name : {"on1.png", "on2.png"}) {
        const CommandResult r = run(render(common + " --out " + path(name)));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    const CommandResult off = run(render(common + " --spring-bones off --out " + path("off.png")));
    ASSERT_EQ(off.status, 0) << off.err;
    EXPECT_EQ(bytesOf(path("on1.png")), bytesOf(path("on2.png")));
    EXPECT_NE(bytesOf(path("on1.png")), bytesOf(path("off.png")));
    const CommandResult bad = run(render(common + " --spring-bones sideways --out " + path("bad.png")));
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--spring-bones 'sideways' is neither on nor off"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace fa
