// The desktop window's avatar chooser (desktop_chooser.h) in a real window on an X server
// (ctest runs this under xvfb-run), driven as a person would: the mouse moved over the panel and
// clicked, through ImGui's own input (WindowTarget::beginUi's input, after GLFW's backend has
// read the real mouse), never by calling the choice. A preset clicked is built while the
// window keeps drawing, then used; a file that is not there is named in the panel and the
// choice kept; Start starts the session on the avatar chosen. Validation on and silent.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include <imgui.h>
#include <imgui_internal.h>

#include "avatar_source.h"
#include "desktop_chooser.h"
#include "window_rig.h"

namespace fa {
namespace {

constexpr int kWidth = 640, kHeight = 560;
constexpr float kPanel = 300;          // the chooser's width on the window's left
constexpr const char* kPanelName = "choose an avatar";  // desktop_panel.cpp's window

struct ChooserWindow {
    render::WindowRig rig;  // the window, its context (validation on), a renderer, the target
    std::optional<AvatarChooserPanel> chooser;
    double clock = 0;
    int framesWhileBuilding = 0;

    void open() {
        rig.open(kWidth, kHeight);
        // Starting on an avatar with no mesh: the test builds as few meshes as it can (seconds
        // each); what it clicks is built for real. Never starting by itself.
        Avatar start;
        start.name = "SA_male";
        chooser.emplace("SA_male", std::move(start), 1e9);
    }

    // One frame of the window with the mouse at `mouse`, its left button `down`, and `typed`
    // given as keyboard characters; the session's part done as desktop_session.cpp does it.
    AvatarChooserPanel::Outcome frame(ImVec2 mouse, bool down, const std::string& typed = "") {
        rig.target->beginUi([&](ImGuiIO& io) {
            io.MousePos = mouse;
            io.MouseDown[0] = down;
            for (char ch : typed) io.AddInputCharacter(static_cast<unsigned char>(ch));
        });
        const AvatarChooserPanel::Outcome out = chooser->frame(clock, kPanel, float(kHeight));
        if (out.avatarChanged) rig.renderer->setAvatar(chooser->choice().avatar());
        if (!chooser->choice().building().empty()) ++framesWhileBuilding;
        EXPECT_TRUE(rig.frame());
        clock += 1.0 / 60;
        return out;
    }

    // Where the widget `label` of the chooser's panel is: the mouse moved down the panel, 24
    // pixels in (on every widget's left part: radio labels, the path field, load, Start), until
    // ImGui says the widget is under it; every widget is over 5 pixels tall. nullopt when never.
    std::optional<ImVec2> find(const char* label) {
        frame({-1, -1}, false);  // the panel exists, laid out
        ImGuiWindow* panel = ImGui::FindWindowByName(kPanelName);
        if (!panel) return std::nullopt;
        const ImGuiID id = panel->GetID(label);
        for (float y = 2; y < kHeight; y += 5) {
            frame({24, y}, false);
            if (ImGui::GetCurrentContext()->HoveredId == id) return ImVec2(24, y);
        }
        return std::nullopt;
    }

    // A click: pressed one frame, released the next (ImGui's buttons act on the release).
    AvatarChooserPanel::Outcome click(ImVec2 at) {
        AvatarChooserPanel::Outcome out = frame(at, true);
        const AvatarChooserPanel::Outcome released = frame(at, false);
        out.avatarChanged = out.avatarChanged || released.avatarChanged;
        out.started = out.started || released.started;
        return out;
    }

    // Frames until the build going ends (at most `seconds` of wall time); whether the avatar
    // changed at its end.
    bool drawUntilBuilt(double seconds) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        bool changed = false;
        while (!chooser->choice().building().empty() && std::chrono::steady_clock::now() < until)
            changed = frame({-1, -1}, false).avatarChanged || changed;
        return changed;
    }

    void close() {
        chooser.reset();
        rig.close();
    }
};

TEST(DesktopChooser, APresetClickedIsBuiltWhileTheWindowDrawsThenUsedAndStarted) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    ChooserWindow w;
    w.open();
    if (HasFatalFailure()) return w.close();

    const std::optional<ImVec2> female = w.find("SA_female");
    ASSERT_TRUE(female) << "no SA_female button in the chooser";
    const AvatarChooserPanel::Outcome clicked = w.click(*female);
    EXPECT_FALSE(clicked.started);
    // Building (a moment where the build's .glb is there, seconds where the preset is made
    // anew): the click returns at once, the window goes on drawing frames, and the chosen
    // avatar stays until done.
    EXPECT_EQ(w.chooser->choice().building(), "SA_female");
    EXPECT_EQ(w.chooser->choice().name(), "SA_male");
    EXPECT_TRUE(w.drawUntilBuilt(120.0));
    EXPECT_GE(w.framesWhileBuilding, 1);
    EXPECT_TRUE(w.chooser->choice().building().empty());
    EXPECT_TRUE(w.chooser->choice().error().empty()) << w.chooser->choice().error();
    // The avatar used from here (the renderer has it, as the session's do) is the preset's.
    const Avatar& used = w.chooser->choice().avatar();
    EXPECT_EQ(w.chooser->choice().name(), "SA_female");
    EXPECT_EQ(used.name, "SA_female");
    EXPECT_FALSE(used.primitives.empty());
    const Skeleton preset = resolveAvatarSkeleton("SA_female");
    ASSERT_EQ(used.skeleton.joints.size(), preset.joints.size());
    for (size_t j = 0; j < preset.joints.size(); ++j) {  // its proportions, not SA_male's
        EXPECT_EQ(used.skeleton.joints[j].name, preset.joints[j].name);
        EXPECT_LT(glm::length(used.skeleton.joints[j].translation - preset.joints[j].translation), 1e-9)
            << preset.joints[j].name;
    }

    // A file that is not there, typed and loaded: named in the panel, the preset kept.
    const std::optional<ImVec2> path = w.find("##path");
    ASSERT_TRUE(path) << "no path field in the chooser";
    w.click(*path);
    w.frame(*path, false, "/nowhere/avatar.glb");
    const std::optional<ImVec2> load = w.find("load");
    ASSERT_TRUE(load) << "no load button in the chooser";
    w.click(*load);
    EXPECT_FALSE(w.drawUntilBuilt(30.0));
    EXPECT_NE(w.chooser->choice().error().find("/nowhere/avatar.glb"), std::string::npos)
        << w.chooser->choice().error();
    EXPECT_EQ(w.chooser->choice().name(), "SA_female");

    // Start: the session starts on the avatar chosen.
    const std::optional<ImVec2> start = w.find("Start");
    ASSERT_TRUE(start) << "no Start button in the chooser";
    EXPECT_TRUE(w.click(*start).started);
    EXPECT_EQ(w.chooser->choice().name(), "SA_female");
    w.close();
}

}  // namespace
}  // namespace fa
