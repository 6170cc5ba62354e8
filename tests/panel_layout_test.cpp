// The headset panel's geometry (engine/exercises/panel_layout.h): where it stands beside the mirror, a
// ray's hit as panel pixels (and the misses: outside, parallel, behind, from the back), the
// questionnaire's buttons, and the simulated user's aim at a button.
#include <gtest/gtest.h>

#include <cmath>

#include "camera.h"
#include "panel_layout.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// Users standing at several places and turned several ways: the panel moves with them.
std::vector<Pose> facings() {
    std::vector<Pose> out;
    for (double yawDeg : {0.0, 35.0, -120.0, 180.0})
        for (const Vec3& at : {Vec3(0, 1.6, 0), Vec3(1.3, 1.75, -2.1)})
            out.push_back({at, glm::angleAxis(glm::radians(yawDeg), Vec3(0, 1, 0)) *
                                   glm::angleAxis(glm::radians(-10.0), Vec3(1, 0, 0))});  // looking a little down
    return out;
}

TEST(PanelLayout, StandsLeftOfTheMirrorFacingTheUser) {
    for (const Pose& facing : facings()) {
        const PanelPlacement p = panelBesideMirror(facing);
        const render::Mirror mirror = render::mirrorInFront(facing, 1.5);
        const Vec3 floor(facing.position.x, 0, facing.position.z);
        EXPECT_NEAR(p.centre.y, kPanelCentreHeightMetres, 1e-12);
        // Upright, its face toward the user's floor point, a right-handed frame.
        EXPECT_NEAR(glm::dot(p.up, Vec3(0, 1, 0)), 1.0, 1e-12);
        Vec3 toUser = floor - p.centre;
        toUser.y = 0;
        EXPECT_NEAR(glm::dot(p.normal, glm::normalize(toUser)), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(glm::cross(p.right, p.up) - p.normal), 0.0, 1e-12);
        // On the user's left of the mirror, and its nearer edge further left (seen from the
        // user) than the glass's left edge: the panel never hides the mirror.
        const Vec3 glassLeft = mirror.centre - 0.5 * mirror.width * mirror.right();
        const Vec3 panelRightEdge = p.centre + 0.5 * p.width * p.right;
        auto leftAngle = [&](const Vec3& q) {
            const Vec3 d = q - floor;
            return std::atan2(-glm::dot(d, mirror.right()), glm::dot(d, -mirror.normal));
        };
        EXPECT_GT(leftAngle(panelRightEdge), leftAngle(glassLeft) + glm::radians(1.0));
        // Within 50 degrees of where they face (the simulator's eyes see 49.8 either way).
        EXPECT_LT(leftAngle(p.centre - 0.5 * p.width * p.right), glm::radians(48.0));
    }
}

TEST(PanelLayout, ARayAtAPixelHitsThatPixel) {
    for (const Pose& facing : facings()) {
        const PanelPlacement p = panelBesideMirror(facing);
        for (const glm::dvec2 pixel : {glm::dvec2(0.5, 0.5), glm::dvec2(320, 360), glm::dvec2(639.5, 10),
                                       questionnaireAnswer(10, 7).centre(), questionnaireDone().centre()}) {
            const Vec3 target = panelPoint(p, pixel);
            for (const Vec3& from : {facing.position, facing.position + Vec3(0.3, -0.4, -0.2)}) {
                const std::optional<glm::dvec2> hit = rayHitPanel(p, from, 3.7 * (target - from));
                ASSERT_TRUE(hit) << pixel.x << ", " << pixel.y;
                // A thousandth of a pixel: the hit is the pixel, not near it.
                EXPECT_NEAR(hit->x, pixel.x, 1e-3);
                EXPECT_NEAR(hit->y, pixel.y, 1e-3);
            }
        }
        // The corners: (0, 0) is the top-left as the user sees it.
        EXPECT_LT(glm::length(panelPoint(p, {0, 0}) - (p.centre - 0.5 * p.width * p.right + 0.5 * p.height * p.up)), 1e-12);
    }
}

TEST(PanelLayout, MissesParallelBehindAndFromTheBackGiveNothing) {
    const Pose facing{Vec3(0, 1.6, 0), Quat(1, 0, 0, 0)};
    const PanelPlacement p = panelBesideMirror(facing);
    const Vec3 eye = facing.position;
    // Just outside each edge.
    for (const glm::dvec2 pixel : {glm::dvec2(-1, 360), glm::dvec2(641, 360), glm::dvec2(320, -1), glm::dvec2(320, 721)})
        EXPECT_FALSE(rayHitPanel(p, eye, panelPoint(p, pixel) - eye)) << pixel.x << ", " << pixel.y;
    // Along the panel's plane, from a point in it and from one in front of it.
    EXPECT_FALSE(rayHitPanel(p, p.centre - 0.2 * p.right, p.right));
    EXPECT_FALSE(rayHitPanel(p, p.centre + 0.5 * p.normal, p.up));
    // Pointing away: the panel is behind the controller.
    EXPECT_FALSE(rayHitPanel(p, eye, eye - p.centre));
    // From behind the panel through its middle (its back is not a face).
    EXPECT_FALSE(rayHitPanel(p, p.centre - 0.5 * p.normal, p.normal));
    // A zero or non-finite direction.
    EXPECT_FALSE(rayHitPanel(p, eye, Vec3(0.0)));
    EXPECT_FALSE(rayHitPanel(p, eye, Vec3(std::nan(""), 0, -1)));
    // And the same ray the right way round does hit.
    EXPECT_TRUE(rayHitPanel(p, eye, p.centre - eye));
}

TEST(PanelLayout, TheQuestionnaireButtonsAreOnThePanelAndApart) {
    std::vector<PanelRect> all;
    for (int item = 0; item < kPanelQuestionCount; ++item)
        for (int v = 1; v <= 7; ++v) all.push_back(questionnaireAnswer(item, v));
    all.push_back(questionnaireDone());
    for (size_t a = 0; a < all.size(); ++a) {
        const PanelRect& r = all[a];
        EXPECT_GE(r.x, 0);
        EXPECT_GE(r.y, 0);
        EXPECT_LE(r.x + r.width, kPanelPixelsWide);
        EXPECT_LE(r.y + r.height, kPanelPixelsHigh);
        // At least 2 cm a side: a hand can hold a ray on it.
        EXPECT_GE(r.width * kPanelWidthMetres / kPanelPixelsWide, 0.02);
        EXPECT_GE(r.height * kPanelHeightMetres / kPanelPixelsHigh, 0.02);
        for (size_t b = a + 1; b < all.size(); ++b) EXPECT_FALSE(all[b].contains(r.centre())) << a << " " << b;
    }
    // 1 on the left, 7 on the right; item 0 at the top.
    EXPECT_LT(questionnaireAnswer(3, 1).x, questionnaireAnswer(3, 7).x);
    EXPECT_LT(questionnaireAnswer(0, 4).y, questionnaireAnswer(10, 4).y);
    // The statement's line sits above its answers.
    EXPECT_LE(questionnaireItemText(5).y + questionnaireItemText(5).height, questionnaireAnswer(5, 1).y);
    EXPECT_THROW(questionnaireAnswer(11, 1), std::out_of_range);
    EXPECT_THROW(questionnaireAnswer(0, 0), std::out_of_range);
    EXPECT_THROW(questionnaireAnswer(0, 8), std::out_of_range);
}

TEST(PanelLayout, AGripAimedAtAButtonPointsItsAimThere) {
    // The simulator's aim offset: 5 cm ahead, pitched down 40 degrees (sim_spaces.cpp).
    const Pose aimInGrip{Vec3(0, 0, -0.05), glm::angleAxis(-0.7, Vec3(1, 0, 0))};
    const Pose facing{Vec3(0.2, 1.7, 0.4), glm::angleAxis(0.3, Vec3(0, 1, 0))};
    const PanelPlacement p = panelBesideMirror(facing);
    for (int item : {0, 6, 10})
        for (int v : {1, 4, 7}) {
            const glm::dvec2 want = questionnaireAnswer(item, v).centre();
            const Pose grip = gripAimingAt(facing.position + Vec3(0.25, -0.45, -0.3), panelPoint(p, want), aimInGrip);
            const Pose aim = compose(grip, aimInGrip);
            const std::optional<glm::dvec2> hit = rayHitPanel(p, aim.position, forwardOf(aim));
            ASSERT_TRUE(hit);
            // Within a tenth of a millimetre on the panel (a tenth of a pixel).
            EXPECT_LT(glm::length(*hit - want), 0.1) << item << " " << v;
            EXPECT_LT(glm::length(grip.position - (facing.position + Vec3(0.25, -0.45, -0.3))), kMm * 1e-6);
        }
}

// The walk-in's top view: the way the avatar faces is up the panel, its right to the right, the
// spot in the middle, kWalkinTopViewMetres across the square; height dropped.
TEST(PanelLayout, TheWalkinTopViewPutsTheAvatarsForwardUpAndItsRightRight) {
    const PanelRect area = walkinTopView();
    EXPECT_EQ(area.width, area.height);
    EXPECT_LE(area.y + area.height, kPanelPixelsHigh);
    EXPECT_GE(area.x, 0);
    const double perMetre = area.width / kWalkinTopViewMetres;
    // An avatar at (1, 0, 2) facing +X (yaw -90 degrees): its forward is +X, its right +Z.
    const Vec3 centre(1, 0, 2), forward(3, 0, 0);
    const glm::dvec2 mid = walkinTopViewPixel(centre, forward, centre + Vec3(0, 1.7, 0));
    EXPECT_LT(glm::length(mid - area.centre()), 1e-9);
    const glm::dvec2 ahead = walkinTopViewPixel(centre, forward, centre + Vec3(0.5, 0, 0));
    EXPECT_LT(glm::length(ahead - (area.centre() + glm::dvec2(0, -0.5 * perMetre))), 1e-9);
    const glm::dvec2 toItsRight = walkinTopViewPixel(centre, forward, centre + Vec3(0, 0, 0.25));
    EXPECT_LT(glm::length(toItsRight - (area.centre() + glm::dvec2(0.25 * perMetre, 0))), 1e-9);
    // Facing -Z (yaw 0), a user 0.8 m to its left (-X) shows left of the middle.
    const glm::dvec2 user = walkinTopViewPixel(Vec3(0.0), Vec3(0, 0, -1), Vec3(-0.8, 1.6, 0));
    EXPECT_NEAR(user.x, area.centre().x - 0.8 * perMetre, 1e-9);
    EXPECT_NEAR(user.y, area.centre().y, 1e-9);
}

}  // namespace
}  // namespace fa
