// The headset's in-scene panel (scene_panel.h) in the mirror, through the renderer directly on a
// real Vulkan device with the validation layer on: where panel_layout.h stands it (beside the
// glass, a little in front of its plane), a camera off to the side sees its reflection in the
// glass exactly where the mirror's geometry projects the reflected quad, with the picture's left
// half where the reflected quad's left half is (so its text reads backwards there), and nothing
// else in the glass changes; a panel standing behind the glass's plane is not reflected (the
// reflection keeps the user's side of the plane, as the reflected room does); and the spectator
// window's views show the headset's props and panel.
#include <imgui.h>

#include <cmath>
#include <memory>
#include <optional>

#include "panel_layout.h"
#include "render_fixture.h"
#include "scene_panel.h"
#include "stage_scene.h"

namespace fa::render {
namespace {

using namespace gpu_test;

// The user facing -Z from the stage origin: the mirror 1.5 m ahead, the panel beside it.
const Pose kFacing{{0, 1.6, 0}, {1, 0, 0, 0}};
// Close to the glass and to the right of its middle, looking at its left edge: the panel's
// reflection shows in the glass's left part, the panel itself further left.
const FrontView kSide{{0.3, 1.5, -1.2}, {-0.7, 1.35, -1.5}, 0.9};
// The picture: its left half white, its right half the board's dark.
constexpr uint32_t kPictureW = 160, kPictureH = 180;

struct Hit {
    double u = 0, v = 0;  // fractions of the quad from its top-left corner
};

// Where a ray meets the quad, from either side; nothing when it misses or runs away from it.
std::optional<Hit> rayHitQuad(const PanelQuad& q, const Vec3& from, const Vec3& dir) {
    const Vec3 normal = glm::cross(q.right, q.up);
    const double along = glm::dot(dir, normal);
    if (std::abs(along) < 1e-9) return std::nullopt;
    const double t = glm::dot(q.centre - from, normal) / along;
    if (t <= 0) return std::nullopt;
    const Vec3 p = from + t * dir - q.centre;
    const Hit h{glm::dot(p, q.right) / q.width + 0.5, 0.5 - glm::dot(p, q.up) / q.height};
    if (h.u < 0 || h.u > 1 || h.v < 0 || h.v > 1) return std::nullopt;
    return h;
}

// Where a ray meets the glass, as the point there; nothing when it misses the glass.
std::optional<Vec3> rayHitGlass(const Mirror& m, const Vec3& from, const Vec3& dir) {
    const double along = glm::dot(dir, m.normal);
    if (along >= 0) return std::nullopt;  // the glass faces the user
    const double t = glm::dot(m.centre - from, m.normal) / along;
    const Vec3 p = from + t * dir;
    if (std::abs(glm::dot(p - m.centre, m.right())) > m.width / 2 || std::abs(p.y - m.centre.y) > m.height / 2)
        return std::nullopt;
    return p;
}

// A pixel's ray after the glass: from where it meets the glass, turned about the glass's plane.
std::optional<Hit> reflectedHit(const RenderScene& s, const Camera& camera, double x, double y) {
    Vec3 from, dir;
    pixelRay(camera, int(x), int(y), from, dir);
    const std::optional<Vec3> onGlass = rayHitGlass(*s.mirror, from, dir);
    if (!onGlass) return std::nullopt;
    if (rayHitQuad(*s.panel, from, dir)) return std::nullopt;  // the panel itself stands before it
    const Vec3 turned = dir - 2.0 * glm::dot(dir, s.mirror->normal) * s.mirror->normal;
    return rayHitQuad(*s.panel, *onGlass, turned);
}

PanelQuad quadOf(const PanelPlacement& p) { return {p.centre, p.right, p.up, p.width, p.height}; }

class RenderPanel : public GpuSuite {
protected:
    void SetUp() override {
        auto p = ScenePanel::build(*context_, kPictureW, kPictureH);
        ASSERT_TRUE(p) << p.error();
        panel_ = std::move(p.value());
        pipelines_ = panel_->pipelinesFor(renderer_->renderPass(), context_->pictureSamples());
        panel_->beginUi(std::nullopt, false, 1.0 / 90);
        ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(0, 0), ImVec2(kPictureW / 2.0f, float(kPictureH)),
                                                      IM_COL32(255, 255, 255, 255));
        panel_->endUi();
        context_->submitAndWait([&](VkCommandBuffer cmd) { panel_->recordPicture(cmd); });
        ASSERT_TRUE(panel_->hasPicture());
    }
    void TearDown() override {
        pipelines_.reset();
        panel_.reset();
        GpuSuite::TearDown();
    }
    // The room and the mirror before kFacing, as stage_scene.h places them, and no one in it.
    static RenderScene room() {
        RenderScene s;
        s.mirror = mirrorInFront(kFacing, 1.5);
        s.room.forward = Vec3(0, 0, -1);
        s.room.centre = Vec3(0, 0, -0.5);
        return s;
    }
    RgbaImage draw(const RenderScene& s, const Camera& camera) {
        const SceneExtras extras = panel_->extras(*pipelines_, s, camera);
        return renderer_->render(s, camera, &extras);
    }

    std::unique_ptr<ScenePanel> panel_;
    std::unique_ptr<PanelPipelines> pipelines_;
};

// Against the same room drawn without the panel: inside the glass, the pixels whose rays, turned
// by the glass, meet the panel well inside its edges differ, bright where they meet its white
// left half and dark where they meet its right; no other pixel of the glass differs.
TEST_F(RenderPanel, TheMirrorShowsThePanelWhereItsReflectionStands) {
    const Camera camera = kSide.camera();
    const RenderScene plain = room();
    RenderScene with = plain;
    with.panel = quadOf(panelBesideMirror(kFacing));
    // Where panel_layout.h stands it: wholly on the user's side of the glass's plane.
    const glm::dvec4 plane = mirrorPlane(*plain.mirror);
    for (const double su : {-0.5, 0.5})
        for (const double sv : {-0.5, 0.5})
            ASSERT_GT(glm::dot(plane, glm::dvec4(with.panel->centre + su * with.panel->width * with.panel->right +
                                                     sv * with.panel->height * with.panel->up,
                                                 1.0)),
                      0.0);
    const RgbaImage a = draw(with, camera), b = draw(plain, camera);

    int inside = 0, insideDiffer = 0, bright = 0, brightWant = 0, dark = 0, darkWant = 0, clear = 0, clearDiffer = 0;
    for (uint32_t y = 1; y + 1 < kH; ++y)
        for (uint32_t x = 1; x + 1 < kW; ++x) {
            Vec3 from, dir;
            pixelRay(camera, int(x), int(y), from, dir);
            // Only the glass's own pixels, and not those at its edge or at the panel's.
            bool glassAround = true, nearPanel = false, nearReflection = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    Vec3 f, d;
                    pixelRay(camera, int(x) + dx, int(y) + dy, f, d);
                    glassAround = glassAround && rayHitGlass(*plain.mirror, f, d);
                    nearPanel = nearPanel || rayHitQuad(*with.panel, f, d);
                    nearReflection = nearReflection || reflectedHit(with, camera, x + dx, y + dy);
                }
            if (!glassAround || nearPanel) continue;
            const bool differ = difference(a, b, int(x), int(y)) > kDiffers;
            const std::optional<Hit> hit = reflectedHit(with, camera, x, y);
            if (hit && hit->u > 0.03 && hit->u < 0.97 && hit->v > 0.03 && hit->v < 0.97) {
                ++inside;
                insideDiffer += differ;
                const std::uint8_t* p = a.at(int(x), int(y));
                const int level = (p[0] + p[1] + p[2]) / 3;
                if (hit->u < 0.45) {
                    ++brightWant;
                    bright += level > 150;
                } else if (hit->u > 0.55) {
                    ++darkWant;
                    dark += level < 90;
                }
            } else if (!nearReflection) {
                ++clear;
                clearDiffer += differ;
            }
        }
    // From here the reflection is a strip of the glass's left part, its white half the nearer
    // the glass's edge.
    EXPECT_GT(inside, 1500);
    EXPECT_GT(brightWant, 300);
    EXPECT_GT(darkWant, 300);
    EXPECT_EQ(insideDiffer, inside);
    EXPECT_EQ(bright, brightWant) << "the picture's left half is where its reflection's is";
    EXPECT_EQ(dark, darkWant);
    EXPECT_GT(clear, 10000);
    EXPECT_EQ(clearDiffer, 0) << "the panel changed the glass outside its reflection";
}

// A panel standing square behind the glass, 0.3 m beyond its plane, seen from where the user
// stands: the glass hides it, and its reflection, which would stand 0.3 m before the glass in the
// middle of the picture, is not drawn (nothing behind a mirror comes out of it). The picture is
// the room's without the panel, pixel for pixel.
TEST_F(RenderPanel, APanelBehindTheGlassIsNotReflected) {
    const Camera camera = lookAtCamera(kFacing.position, {0, 1.3, -1.5}, 0.9, double(kW) / kH);
    const RenderScene plain = room();
    RenderScene with = plain;
    with.panel = PanelQuad{{0, 1.35, -1.8}, {1, 0, 0}, {0, 1, 0}, kPanelWidthMetres, kPanelHeightMetres};
    const Mirror& m = *plain.mirror;
    PanelQuad image = *with.panel;
    image.centre += 2.0 * glm::dot(m.centre - image.centre, m.normal) * m.normal;
    ASSERT_GT(glm::dot(mirrorPlane(m), glm::dvec4(image.centre, 1.0)), 0.25);
    const RgbaImage a = draw(with, camera), b = draw(plain, camera);
    int reflectedWouldShow = 0, differ = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            Vec3 from, dir;
            pixelRay(camera, int(x), int(y), from, dir);
            // Where the unclipped reflection would show: inside the glass, where the ray meets
            // the panel's mirror image (0.3 m before the glass).
            if (rayHitGlass(*plain.mirror, from, dir) && rayHitQuad(image, from, dir)) ++reflectedWouldShow;
            differ += difference(a, b, int(x), int(y)) > kDiffers;
        }
    EXPECT_GT(reflectedWouldShow, 10000);
    EXPECT_EQ(differ, 0);
}

// The spectator window's two views (stage_scene.h's addEyesExtras, as app/xr_spectator.cpp adds
// them, and the panel's extras): the mirror view from the HMD shows the eyes' ball and the panel
// standing at its left (against the same view without them: the pixels whose rays meet the
// panel well inside its edges differ, and those about the ball's middle); the top view shows
// the ball and has no panel.
TEST_F(RenderPanel, TheSpectatorsViewsShowTheHeadsetsPropsAndPanel) {
    PerBodyPart<Pose> devices;
    for (Pose& d : devices) d = Pose{{0.0, 1.0, 0.0}, {1, 0, 0, 0}};
    devices[index(BodyPart::Head)] = kFacing;
    RenderScene eyes;
    eyes.spheres.push_back({{-0.25, 1.3, -0.8}, 0.09, {0.80f, 0.06f, 0.05f}});
    eyes.rings.push_back({{0.3, 1.2, -0.8}, 0.16, 0.012, {0.95f, 0.35f, 0.05f}});
    eyes.panel = quadOf(panelBesideMirror(kFacing));
    for (const View view : {View::Mirror, View::Top}) {
        const Shot shot = stageShot(devices, kFacing, {}, view, double(kW) / kH);
        RenderScene with = shot.scene;
        addEyesExtras(eyes, view, with);
        ASSERT_EQ(with.spheres.size(), 1u) << viewName(view);
        ASSERT_EQ(with.rings.size(), 1u) << viewName(view);
        ASSERT_EQ(with.panel.has_value(), view == View::Mirror) << viewName(view);
        const RgbaImage a = draw(with, shot.camera), b = renderer_->render(shot.scene, shot.camera);
        const glm::dvec3 ball = projectToPixel(shot.camera, eyes.spheres[0].centre, int(kW), int(kH));
        ASSERT_TRUE(onPicture(ball)) << viewName(view);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                EXPECT_GT(difference(a, b, int(ball.x) + dx, int(ball.y) + dy), kDiffers) << viewName(view);
        if (view != View::Mirror) continue;
        int inside = 0, insideDiffer = 0;
        for (uint32_t y = 0; y < kH; ++y)
            for (uint32_t x = 0; x < kW; ++x) {
                Vec3 from, dir;
                pixelRay(shot.camera, int(x), int(y), from, dir);
                const std::optional<Hit> hit = rayHitQuad(*with.panel, from, dir);
                if (!hit || hit->u < 0.03 || hit->u > 0.97 || hit->v < 0.03 || hit->v > 0.97) continue;
                ++inside;
                insideDiffer += difference(a, b, int(x), int(y)) > kDiffers;
            }
        // The panel's inner part, at the picture's left edge.
        EXPECT_GT(inside, 2000);
        EXPECT_GE(insideDiffer, 0.95 * inside);
    }
}

}  // namespace
}  // namespace fa::render
