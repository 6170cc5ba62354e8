// The desktop window's choices (desktop_session_choice.h): an avatar chosen among the presets
// or from a file, a bad file named and the earlier choice kept; the chooser's countdown, which
// stops once someone touches it; the steps the window offers to redo, as --redo names them.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "avatar_source.h"
#include "desktop_session_choice.h"
#include "guided_session.h"
#include <unistd.h>

namespace fa {
namespace {

class AvatarChooser : public ::testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() / ("fa_test_" + std::to_string(getpid()) + "_AvatarChooser");
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    std::filesystem::path dir;
};

TEST_F(AvatarChooser, APresetIsLoadedAndABadFileIsNamedWithTheChoiceKept) {
    // Making a preset's mesh takes seconds: the test makes as few as it can.
    AvatarChoice choice("SA_male", Avatar{});
    ASSERT_EQ(AvatarChoice::presets().size(), 10u);  // the paper's ten (§4.1)
    EXPECT_TRUE(choice.choose("SA_female"));
    EXPECT_EQ(choice.name(), "SA_female");
    EXPECT_EQ(choice.avatar().skeleton.joints.size(), resolveAvatarSkeleton("SA_female").joints.size());
    EXPECT_FALSE(choice.avatar().primitives.empty());
    EXPECT_EQ(choice.avatar().name, "SA_female");
    EXPECT_TRUE(choice.error().empty());

    const std::string missing = path("nowhere.glb");
    EXPECT_FALSE(choice.choose(missing));
    EXPECT_NE(choice.error().find("nowhere.glb"), std::string::npos) << choice.error();
    EXPECT_EQ(choice.name(), "SA_female");  // kept

    { std::ofstream(path("broken.glb")) << "not a glb"; }
    EXPECT_FALSE(choice.choose(path("broken.glb")));
    EXPECT_NE(choice.error().find("broken.glb"), std::string::npos) << choice.error();
    EXPECT_EQ(choice.name(), "SA_female");

    EXPECT_FALSE(choice.choose(""));
    EXPECT_FALSE(choice.error().empty());
    EXPECT_TRUE(choice.choose("SA_male"));  // and a good choice clears the error
    EXPECT_EQ(choice.name(), "SA_male");
    EXPECT_TRUE(choice.error().empty());
}

TEST_F(AvatarChooser, ABuildOffTheThreadEndsInTheAvatarOrItsFailureOneAtATime) {
    AvatarChoice choice("SA_male", Avatar{});
    EXPECT_FALSE(choice.finishBuild());  // nothing building
    const std::string missing = path("gone.glb");
    ASSERT_TRUE(choice.startBuild(missing));
    EXPECT_EQ(choice.building(), missing);
    // One at a time: refused until the first is taken, however soon it ended.
    EXPECT_FALSE(choice.startBuild("SA_female"));
    EXPECT_NE(choice.error().find("still building"), std::string::npos) << choice.error();
    EXPECT_EQ(choice.building(), missing);
    bool ended = false;
    for (int i = 0; i < 10000 && !choice.building().empty(); ++i) {  // polled, as the window does
        ended = choice.finishBuild() || ended;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(choice.building().empty());
    EXPECT_FALSE(ended);  // a failure: the old choice stays, the file named
    EXPECT_EQ(choice.name(), "SA_male");
    EXPECT_NE(choice.error().find("gone.glb"), std::string::npos) << choice.error();
    EXPECT_FALSE(choice.startBuild(""));
    EXPECT_TRUE(choice.building().empty());
}

TEST(AvatarChooserClock, StartsByItselfUntilTouched) {
    ChooserClock clock{10.0};
    EXPECT_DOUBLE_EQ(*clock.left(0.0), 10.0);
    EXPECT_DOUBLE_EQ(*clock.left(4.0), 6.0);
    EXPECT_DOUBLE_EQ(*clock.left(25.0), 0.0);
    clock.touched = true;
    EXPECT_FALSE(clock.left(25.0));  // someone is choosing: it waits for Start
}

TEST(RedoChoice, TheWindowOffersEveryStepRedoTakes) {
    std::vector<std::string> labels;
    for (const auto& [label, step] : redoableSteps()) {
        labels.push_back(label);
        EXPECT_EQ(parseRedoStep(label), step) << label;
    }
    EXPECT_EQ(labels, (std::vector<std::string>{"1", "2a", "2b", "2c", "4"}));
}

}  // namespace
}  // namespace fa
