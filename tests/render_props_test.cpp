// The embodiment exercises' props (scene.h: the basketball game's ball and the basket's rim)
// on a real Vulkan device with the validation layer on, each checked against its own geometry
// projected with the camera that drew it: the ball covers exactly its silhouette, in its
// colour; the rim changes only pixels on the torus and shows all the way round; both are seen
// in the mirror at their reflections and in the top view; bad props are refused by name.
#include <algorithm>
#include <cmath>

#include "exercise_props.h"
#include "render_fixture.h"
#include "stage_scene.h"
#include "test_support.h"

namespace fa::render {
namespace {

using namespace gpu_test;
using testing_support::kRadians;

const FrontView kFront{{0.2, 1.6, 2.5}, {0, 1.1, 0}, 50.0 * kRadians};

// The least distance from the ray to the ring's centre circle (sampled finely along the ray).
double rayToCircle(const Vec3& from, const Vec3& dir, const Ring& r) {
    double best = 1e9;
    for (double t = 0; t < 6.0; t += 0.002) {
        const Vec3 p = from + t * dir - r.centre;
        const double across = std::hypot(p.x, p.z) - r.radius;
        best = std::min(best, std::hypot(across, p.y));
    }
    return best;
}

const ColouredSphere kBall{{-0.2, 1.0, 0.3}, 0.09, {0.80f, 0.06f, 0.05f}};
const Ring kRim{{0.3, 1.2, 0.0}, 0.16, 0.012, {0.95f, 0.35f, 0.05f}};

class RenderProps : public GpuSuite {};

TEST_F(RenderProps, TheBallCoversExactlyItsSilhouetteInItsColour) {
    RenderScene scene;
    const Camera camera = kFront.camera();
    const RgbaImage without = renderer_->render(scene, camera);
    scene.spheres = {kBall};
    const RgbaImage with = renderer_->render(scene, camera);
    // 12 rings: a sagitta of 1 - cos(7.5°) of the radius, and 2.5 pixels of rasterisation.
    const double margin = kBall.radius * (1 - std::cos(3.14159265358979 / 12)) +
                          2.5 * kFront.pixelAt(glm::length(kFront.eye - kBall.centre));
    size_t inside = 0, insideRed = 0, outsideChanged = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) {
            Vec3 from, dir;
            pixelRay(camera, x, y, from, dir);
            const double d = glm::length(glm::cross(kBall.centre - from, dir));
            const auto& px = with.at(x, y);
            if (d < kBall.radius - margin) {
                ++inside;
                insideRed += difference(with, without, x, y) > kDiffers && px[0] > px[1] + 40 && px[0] > px[2] + 40;
            } else if (d > kBall.radius + margin) {
                outsideChanged += difference(with, without, x, y) > kDiffers;
            }
        }
    EXPECT_GT(inside, 250u);  // about 11 pixels in radius here
    EXPECT_EQ(insideRed, inside);
    EXPECT_EQ(outsideChanged, 0u);
}

TEST_F(RenderProps, TheRimChangesOnlyTheTorusAndShowsAllRound) {
    RenderScene scene;
    const Camera camera = kFront.camera();  // from above the rim's height: an ellipse
    const RgbaImage without = renderer_->render(scene, camera);
    scene.rings = {kRim};
    const RgbaImage with = renderer_->render(scene, camera);
    const double margin = kRim.tube + 2.5 * kFront.pixelAt(glm::length(kFront.eye - kRim.centre));
    size_t stray = 0, changed = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) {
            if (difference(with, without, x, y) <= kDiffers) continue;
            ++changed;
            Vec3 from, dir;
            pixelRay(camera, x, y, from, dir);
            stray += rayToCircle(from, dir, kRim) > margin;
        }
    EXPECT_EQ(stray, 0u) << "of " << changed;
    // Every twelfth of the way round, the tube is drawn where it faces the camera.
    for (int k = 0; k < 12; ++k) {
        const double a = k * 30.0 * kRadians;
        const Vec3 middle = kRim.centre + kRim.radius * Vec3(std::cos(a), 0, std::sin(a));
        const glm::dvec3 px = projectToPixel(camera, middle + kRim.tube * glm::normalize(kFront.eye - middle), kW, kH);
        ASSERT_TRUE(onPicture(px));
        EXPECT_GT(difference(with, without, int(px.x), int(px.y)), kDiffers) << k * 30 << " degrees";
    }
    // And its middle is left open: the room shows through the basket.
    const glm::dvec3 middle = projectToPixel(camera, kRim.centre, kW, kH);
    EXPECT_LE(difference(with, without, int(middle.x), int(middle.y)), kDiffers);
}

TEST_F(RenderProps, SeenInTheMirrorAtTheirReflectionsAndFromAbove) {
    const Pose hmd{{0, 1.6, 0}, {1, 0, 0, 0}};
    PerBodyPart<Pose> devices;
    devices.fill(Pose{{0, 1.0, 0}, {1, 0, 0, 0}});
    devices[index(BodyPart::Head)] = hmd;
    // Beside the user, at arm's length: in the mirror's view, the ball and the basket.
    const ColouredSphere ball{{-0.35, 1.1, -0.3}, 0.09, {0.06f, 0.18f, 0.85f}};
    const Ring rim{{0.4, 1.1, -0.2}, 0.16, 0.012, {0.95f, 0.35f, 0.05f}};
    for (View view : {View::Mirror, View::Top}) {
        Shot shot = stageShot(devices, hmd, {}, view, double(kW) / kH);
        shot.scene.devices.clear();
        const RgbaImage without = renderer_->render(shot.scene, shot.camera);
        shot.scene.spheres = {ball};
        shot.scene.rings = {rim};
        const RgbaImage with = renderer_->render(shot.scene, shot.camera);
        std::vector<Vec3> ballAt = {ball.centre}, rimAt = {rim.centre + Vec3(rim.radius, rim.tube, 0)};
        if (view == View::Mirror) {  // the mirror camera sees the glass: the props' reflections
            const glm::dmat4 reflect = reflectionAbout(*shot.scene.mirror);
            ballAt = {Vec3(reflect * glm::dvec4(ball.centre, 1.0))};
            rimAt = {Vec3(reflect * glm::dvec4(rimAt[0], 1.0))};
        }
        const glm::dvec3 b = projectToPixel(shot.camera, ballAt[0], kW, kH), r = projectToPixel(shot.camera, rimAt[0], kW, kH);
        ASSERT_TRUE(onPicture(b) && onPicture(r)) << (view == View::Mirror ? "mirror" : "top");
        if (view == View::Mirror) {  // not where the ball itself is seen: the reflection
            const glm::dvec3 direct = projectToPixel(shot.camera, ball.centre, kW, kH);
            EXPECT_GT(std::hypot(direct.x - b.x, direct.y - b.y), 20.0);
        }
        const auto& px = with.at(int(b.x), int(b.y));
        EXPECT_GT(difference(with, without, int(b.x), int(b.y)), 60) << (view == View::Mirror ? "mirror" : "top");
        EXPECT_GT(int(px[2]), int(px[0]) + 40) << "a blue ball";
        EXPECT_GT(difference(with, without, int(r.x), int(r.y)), kDiffers) << (view == View::Mirror ? "mirror" : "top");
    }
}

TEST_F(RenderProps, BadPropsAreRefusedByName) {
    RenderScene scene;
    const Camera camera = kFront.camera();
    scene.spheres = {{{0, 1, 0}, 0.0, {1, 0, 0}}};
    try {
        renderer_->render(scene, camera);
        ADD_FAILURE() << "a ball of radius 0 was drawn";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("sphere of radius 0"), std::string::npos) << e.what();
    }
    scene.spheres.clear();
    scene.rings = {{{0, 1, 0}, 0.1, 0.2, {1, 1, 1}}};
    try {
        renderer_->render(scene, camera);
        ADD_FAILURE() << "a ring with its tube wider than itself was drawn";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("0 < tube < radius"), std::string::npos) << e.what();
    }
    scene.rings.assign(100, kRim);  // more than the scene's vertex capacity holds
    EXPECT_THROW(renderer_->render(scene, camera), std::invalid_argument);
    // Refused before anything changed: the renderer still draws.
    scene.rings = {kRim};
    EXPECT_NO_THROW(renderer_->render(scene, camera));
}

}  // namespace
}  // namespace fa::render
