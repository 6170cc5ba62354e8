// The guide panel's "Fine adjustment" section (desktop_adjustment_panel.h) in a real window on
// an X server (ctest runs this under xvfb-run), driven as a person would: the mouse pressed on a
// slider and dragged through ImGui's own input (WindowTarget::beginUi's, as
// desktop_chooser_test does), then Reset and Save clicked. A slider dragged past its end gives
// exactly its bound (never a hair beyond, which the profile would refuse); the panel is drawn
// each frame from the change it gave, as the session does. Validation on and silent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include <imgui.h>
#include <imgui_internal.h>

#include "desktop_panel.h"
#include "profile_adjustment.h"
#include "window_rig.h"

namespace fa {
namespace {

constexpr int kWidth = 640, kHeight = 900;
constexpr float kPanel = 420;
constexpr const char* kPanelName = "fitted-avatars";  // desktop_panel.cpp's guide panel

struct AdjustmentWindow {
    render::WindowRig rig;
    GuideState state;

    void open() {
        rig.open(kWidth, kHeight);
        state.title = "Calibrated";
        Measurements m;
        m.armLengthLeft = m.armLengthRight = 0.60;   // bound 10 cm (20 % would be 12)
        m.legLength = 0.90;
        m.torsoLength = 0.45;
        m.shoulderWidth = 0.35;                      // bound 7 cm: 20 % of it
        state.adjustment = FineAdjustmentView{{}, m, ""};
    }

    // One frame with the mouse at `mouse`, its left button `down`; a change given back is
    // taken into the state, as DesktopSessionState::adjust does.
    GuideInput frame(ImVec2 mouse, bool down) {
        rig.target->beginUi([&](ImGuiIO& io) {
            io.MousePos = mouse;
            io.MouseDown[0] = down;
        });
        const GuideInput in = drawGuidePanel(state, kPanel, float(kHeight));
        if (in.adjustment.changed) state.adjustment->change = *in.adjustment.changed;
        EXPECT_TRUE(rig.frame());
        return in;
    }

    // Where the widget with `id` is: the mouse moved down the panel `x` pixels in (24: every
    // slider's left part and Reset; Save stands beside Reset) until ImGui says it hovers it.
    std::optional<ImVec2> find(ImGuiID id, float x = 24) {
        for (float y = 2; y < kHeight; y += 4) {
            frame({x, y}, false);
            if (ImGui::GetCurrentContext()->HoveredId == id) return ImVec2(x, y);
        }
        return std::nullopt;
    }
    std::optional<ImVec2> findBeside(ImGuiID id) {
        for (float x : {60.0f, 80.0f, 100.0f, 130.0f})
            if (auto at = find(id, x)) return at;
        return std::nullopt;
    }
    ImGuiWindow* panel() {
        frame({-1, -1}, false);
        return ImGui::FindWindowByName(kPanelName);
    }
    // A slider's id: its label under the PushID of the profile's key.
    ImGuiID sliderId(const char* key, const char* words) { return ImHashStr(words, 0, panel()->GetID(key)); }

    // Pressed at `at`, dragged to x, released there: the change of the last frame held.
    AdjustmentChange drag(ImVec2 at, float x) {
        frame(at, true);
        frame({x, at.y}, true);
        frame({x, at.y}, true);
        frame({x, at.y}, false);
        return state.adjustment->change;
    }
    GuideInput click(ImVec2 at) {
        GuideInput in = frame(at, true);
        const GuideInput released = frame(at, false);
        in.adjustment.save = in.adjustment.save || released.adjustment.save;
        if (released.adjustment.changed) in.adjustment.changed = released.adjustment.changed;
        return in;
    }
};

TEST(DesktopAdjustment, SlidersDraggedToTheirEndsGiveTheBoundsThenResetAndSave) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    AdjustmentWindow w;
    w.open();
    if (HasFatalFailure()) return w.rig.close();
    ASSERT_NE(w.panel(), nullptr);

    const std::optional<ImVec2> arm = w.find(w.sliderId("arm_length_left", "left arm"));
    ASSERT_TRUE(arm) << "no left arm slider in the panel";
    EXPECT_EQ(w.drag(*arm, 5000).armLengthLeft, 0.10);
    EXPECT_EQ(w.drag(*arm, -5000).armLengthLeft, -0.10);
    EXPECT_EQ(w.state.adjustment->change.armLengthRight, 0.0);  // the others stay

    const std::optional<ImVec2> width = w.find(w.sliderId("shoulder_width", "shoulder width"));
    ASSERT_TRUE(width) << "no shoulder width slider";
    const AdjustmentChange wide = w.drag(*width, 5000);
    EXPECT_EQ(wide.shoulderWidth, lengthChangeBound(w.state.adjustment->measured, AdjustedLength::ShoulderWidth));
    EXPECT_FALSE(findAdjustmentFault(wide, w.state.adjustment->measured)) << "the panel gave a change the profile refuses";

    const std::optional<ImVec2> back = w.find(w.sliderId("head_center_z", "head centre, back"));
    ASSERT_TRUE(back) << "no head centre slider";
    EXPECT_EQ(w.drag(*back, 5000).headCenter.z, kMaxHeadCentreChange);

    // Save says so and changes nothing; Reset gives every slider back its zero.
    const std::optional<ImVec2> save = w.findBeside(w.panel()->GetID("Save"));
    ASSERT_TRUE(save) << "no Save button";
    const GuideInput saved = w.click(*save);
    EXPECT_TRUE(saved.adjustment.save);
    EXPECT_FALSE(saved.adjustment.changed);
    const std::optional<ImVec2> reset = w.find(w.panel()->GetID("Reset"));
    ASSERT_TRUE(reset) << "no Reset button";
    const GuideInput resetIn = w.click(*reset);
    ASSERT_TRUE(resetIn.adjustment.changed);
    EXPECT_EQ(*resetIn.adjustment.changed, AdjustmentChange{});
    EXPECT_EQ(w.state.adjustment->change, AdjustmentChange{});
    w.rig.close();
}

}  // namespace
}  // namespace fa
