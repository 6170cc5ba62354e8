// Pointing at the headset panel (app/xr_panel_pointer.h): the ray's hit as the panel's mouse,
// the trigger as its button, never while a calibration step runs, a trigger held into the
// panel's turn not taken until let go, one controller enough, the right leading.
#include <gtest/gtest.h>

#include "xr_panel_pointer.h"

namespace fa {
namespace {

const Pose kFacing{Vec3(0, 1.6, 0), Quat(1, 0, 0, 0)};
const PanelPlacement kPanel = panelBesideMirror(kFacing);

// A controller in front of the chest aiming its -Z at a panel pixel, or away from the panel.
ControllerAim aimingAt(const glm::dvec2& pixel, bool trigger, double side = 0.2) {
    const Vec3 at = kFacing.position + Vec3(side, -0.4, -0.3);
    return {true, {at, shortestArc(Vec3(0, 0, -1), panelPoint(kPanel, pixel) - at)}, trigger};
}
ControllerAim aimingAway(bool trigger) { return {true, {kFacing.position + Vec3(-0.2, -0.4, -0.3), Quat(1, 0, 0, 0)}, trigger}; }

const glm::dvec2 kButton = questionnaireAnswer(2, 5).centre();

TEST(PanelPointer, TheHitIsTheMouseAndTheTriggerItsButton) {
    PanelPointer p;
    PanelPointing r = p.update(kPanel, {aimingAway(false), aimingAt(kButton, false)}, true);
    ASSERT_TRUE(r.mouse);
    EXPECT_NEAR(r.mouse->x, kButton.x, 1e-6);
    EXPECT_NEAR(r.mouse->y, kButton.y, 1e-6);
    EXPECT_FALSE(r.mouseDown);
    // Both rays drawn: the right one to the panel, the left one its missed length.
    ASSERT_EQ(r.rays.size(), 2u);
    EXPECT_LT(glm::length(r.rays[1].to - panelPoint(kPanel, kButton)), 1e-9);
    EXPECT_NEAR(glm::length(r.rays[0].to - r.rays[0].from), kMissedRayMetres, 1e-9);
    r = p.update(kPanel, {aimingAway(false), aimingAt(kButton, true)}, true);
    EXPECT_TRUE(r.mouseDown);
}

TEST(PanelPointer, DuringCalibrationTheTriggerIsNotThePanels) {
    PanelPointer p;
    for (bool trigger : {false, true, false, true}) {
        const PanelPointing r = p.update(kPanel, {aimingAt(kButton, trigger, -0.2), aimingAt(kButton, trigger)}, false);
        EXPECT_FALSE(r.mouse);
        EXPECT_FALSE(r.mouseDown);
        EXPECT_TRUE(r.rays.empty());
    }
    // The calibration's last press still held when the panel's turn comes: not a click until
    // it has been let go and pressed again.
    PanelPointing r = p.update(kPanel, {aimingAway(false), aimingAt(kButton, true)}, true);
    EXPECT_TRUE(r.mouse);
    EXPECT_FALSE(r.mouseDown);
    r = p.update(kPanel, {aimingAway(false), aimingAt(kButton, false)}, true);
    EXPECT_FALSE(r.mouseDown);
    r = p.update(kPanel, {aimingAway(false), aimingAt(kButton, true)}, true);
    EXPECT_TRUE(r.mouseDown);
}

TEST(PanelPointer, OneControllerIsEnough) {
    PanelPointer p;
    // The right controller lost: the left one points and presses.
    const ControllerAim lost{};
    PanelPointing r = p.update(kPanel, {aimingAt(kButton, false, -0.2), lost}, true);
    ASSERT_TRUE(r.mouse);
    EXPECT_NEAR(r.mouse->x, kButton.x, 1e-6);
    EXPECT_EQ(r.rays.size(), 1u);
    r = p.update(kPanel, {aimingAt(kButton, true, -0.2), lost}, true);
    EXPECT_TRUE(r.mouseDown);
}

TEST(PanelPointer, TheRightLeadsAndAPressStaysWithItsController) {
    PanelPointer p;
    const glm::dvec2 other = questionnaireAnswer(7, 1).centre();
    p.update(kPanel, {aimingAt(other, false, -0.2), aimingAt(kButton, false)}, true);
    PanelPointing r = p.update(kPanel, {aimingAt(other, false, -0.2), aimingAt(kButton, false)}, true);
    ASSERT_TRUE(r.mouse);
    EXPECT_NEAR(r.mouse->y, kButton.y, 1e-6) << "both on the panel: the right one leads";
    // The left presses while the right points elsewhere off the panel: the left leads now and
    // keeps the press though the right comes back onto the panel.
    r = p.update(kPanel, {aimingAt(other, true, -0.2), aimingAway(false)}, true);
    ASSERT_TRUE(r.mouse && r.mouseDown);
    EXPECT_NEAR(r.mouse->y, other.y, 1e-6);
    r = p.update(kPanel, {aimingAt(other, true, -0.2), aimingAt(kButton, false)}, true);
    ASSERT_TRUE(r.mouse && r.mouseDown);
    EXPECT_NEAR(r.mouse->y, other.y, 1e-6);
    // A ray off the panel: no mouse, nothing pressed.
    r = p.update(kPanel, {aimingAway(false), aimingAway(true)}, true);
    EXPECT_FALSE(r.mouse);
    EXPECT_FALSE(r.mouseDown);
}

}  // namespace
}  // namespace fa
