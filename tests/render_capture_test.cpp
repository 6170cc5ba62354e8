// Step 2's point clouds and fitted spheres (scene.h, the paper's Fig. 5) on a real Vulkan
// device with the validation layer on: each checked against its own geometry, projected with
// the camera that drew it. A pixel's ray passing inside a sphere must be tinted by its shell,
// one passing well outside must not; every captured point's pixel is drawn and every changed
// pixel lies at a point; the headset's cloud is seen from the eyes only in the mirror.
#include <algorithm>
#include <cmath>

#include "render_fixture.h"
#include "scene_geometry.h"
#include "stage_scene.h"
#include "test_support.h"

namespace fa::render {
namespace {

using namespace gpu_test;
using testing_support::kRadians;

const FrontView kFront{{0.2, 1.4, 3.0}, {0, 1.2, 0}, 50.0 * kRadians};

// How far from `centre` the ray through pixel (x, y)'s middle passes, metres.
double rayDistance(const Camera& camera, int x, int y, const Vec3& centre) {
    Vec3 from, dir;
    pixelRay(camera, x, y, from, dir);
    return glm::length(glm::cross(centre - from, dir));
}

int brightness(const RgbaImage& image, int x, int y) { return image.at(x, y)[0] + image.at(x, y)[1] + image.at(x, y)[2]; }

const FittedSphere kSphere{{0.1, 1.3, 0.0}, 0.5, {0.2, 0.4, 0.9}, false};

// The shell's silhouette, with room for its polygons (16 rings: a sagitta of 1 - cos(11.25°)
// of the radius) and 2.5 pixels of rasterisation and multisampling at its edge.
double silhouetteMargin(const FittedSphere& s) {
    return s.radius * (1 - std::cos(3.14159265358979 / 16)) +
           2.5 * kFront.pixelAt(glm::length(kFront.eye - s.centre));
}

// Pixels that differ must lie within `reach` pixels of one of `at`; returns how many differ.
size_t expectChangesOnlyNear(const RgbaImage& a, const RgbaImage& b, const std::vector<glm::dvec3>& at, int reach) {
    size_t differing = 0, stray = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) {
            if (difference(a, b, x, y) <= kDiffers) continue;
            ++differing;
            const bool near = std::any_of(at.begin(), at.end(), [&](const glm::dvec3& p) {
                return std::abs(p.x - (x + 0.5)) <= reach && std::abs(p.y - (y + 0.5)) <= reach;
            });
            stray += !near;
        }
    EXPECT_EQ(stray, 0u) << "of " << differing << " differing pixels";
    return differing;
}

// A ring of captured points facing the camera: 36 points 10° apart, 0.6 m around (0, 1.3, 0).
CapturedPoints ring() {
    CapturedPoints c;
    c.colour = roleColour(BodyPart::LeftHand);
    for (int k = 0; k < 36; ++k) {
        const double a = k * 10.0 * kRadians;
        c.points.push_back(Vec3(0.0, 1.3, 0.0) + 0.6 * Vec3(std::cos(a), std::sin(a), 0.0));
    }
    return c;
}

std::vector<glm::dvec3> projected(const Camera& camera, const std::vector<Vec3>& points) {
    std::vector<glm::dvec3> out;
    for (const Vec3& p : points) out.push_back(projectToPixel(camera, p, kW, kH));
    return out;
}

class RenderCapture : public GpuSuite {};

TEST_F(RenderCapture, TheSphereTintsExactlyItsSilhouetteAndItsCentreIsMarked) {
    RenderScene scene;  // the room only
    const Camera camera = kFront.camera();
    const RgbaImage without = renderer_->render(scene, camera);
    scene.fittedSpheres = {kSphere};
    const RgbaImage with = renderer_->render(scene, camera);

    const double margin = silhouetteMargin(kSphere);
    size_t insideCount = 0, insideTinted = 0, outsideChanged = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) {
            const double d = rayDistance(camera, x, y, kSphere.centre);
            const bool changed = difference(with, without, x, y) > kDiffers;
            if (d < kSphere.radius - margin) {
                ++insideCount;
                insideTinted += changed;
            } else if (d > kSphere.radius + margin) {
                outsideChanged += changed;
            }
        }
    // The sphere is about 55 pixels in radius here.
    EXPECT_GT(insideCount, 7000u);
    EXPECT_EQ(insideTinted, insideCount);
    EXPECT_EQ(outsideChanged, 0u);

    // The centre's cross is dark, opaque, against the shell's light tint beside it.
    const glm::dvec3 centre = projectToPixel(camera, kSphere.centre, kW, kH);
    const glm::dvec3 shell = projectToPixel(camera, kSphere.centre + Vec3(0.2, 0.2, 0.0), kW, kH);
    ASSERT_TRUE(onPicture(centre));
    EXPECT_LT(brightness(with, int(centre.x), int(centre.y)) + 150, brightness(with, int(shell.x), int(shell.y)));
    for (double sx : {-1.0, 1.0}) {  // and its arms, along the stage's axes
        const glm::dvec3 arm = projectToPixel(camera, kSphere.centre + Vec3(sx * 0.6 * kSphereCentreHalfSpan, 0, 0), kW, kH);
        EXPECT_LT(brightness(with, int(arm.x), int(arm.y)) + 150, brightness(with, int(shell.x), int(shell.y)));
    }
}

TEST_F(RenderCapture, EveryPointIsDrawnWhereItProjectsAndNothingElseChanges) {
    RenderScene scene;
    const Camera camera = kFront.camera();
    const RgbaImage without = renderer_->render(scene, camera);
    scene.capturedPoints = {ring()};
    const RgbaImage with = renderer_->render(scene, camera);
    const std::vector<glm::dvec3> at = projected(camera, scene.capturedPoints[0].points);
    for (const glm::dvec3& px : at) {
        ASSERT_TRUE(onPicture(px));
        EXPECT_GT(difference(with, without, int(px.x), int(px.y)), 60) << px.x << "," << px.y;
    }
    // A dot is kCapturedDotRadius, about 1.3 pixels here: within 4 of its point.
    const size_t differing = expectChangesOnlyNear(with, without, at, 4);
    EXPECT_GE(differing, at.size() * 3);
}

TEST_F(RenderCapture, RemovingThePointsOrTheSphereChangesOnlyTheirPixels) {
    RenderScene scene;
    const Camera camera = kFront.camera();
    scene.capturedPoints = {ring()};
    scene.fittedSpheres = {kSphere};
    const RgbaImage both = renderer_->render(scene, camera);

    RenderScene noPoints = scene;
    noPoints.capturedPoints.clear();
    expectChangesOnlyNear(both, renderer_->render(noPoints, camera), projected(camera, scene.capturedPoints[0].points), 4);

    RenderScene noSphere = scene;
    noSphere.fittedSpheres.clear();
    const RgbaImage pointsOnly = renderer_->render(noSphere, camera);
    const double margin = silhouetteMargin(kSphere);
    size_t outside = 0, inside = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x)
            if (difference(both, pointsOnly, x, y) > kDiffers)
                ++(rayDistance(camera, x, y, kSphere.centre) > kSphere.radius + margin ? outside : inside);
    EXPECT_EQ(outside, 0u);
    EXPECT_GT(inside, 7000u);
}

TEST_F(RenderCapture, TheHeadsetsCloudIsSeenFromTheEyesOnlyInTheMirror) {
    // The user faces -Z. A cloud marked the headset's is hidden from the eyes wherever it lies:
    // here a ring 40 cm ahead of and a little below them, well inside the view, with its sphere.
    const Pose hmd{{0, 1.6, 0}, {1, 0, 0, 0}};
    PerBodyPart<Pose> devices;
    devices.fill(Pose{{0, 1.0, 0}, {1, 0, 0, 0}});
    devices[index(BodyPart::Head)] = hmd;
    Shot shot = stageShot(devices, hmd, {}, View::Mirror, double(kW) / kH);
    shot.scene.devices.clear();
    const Vec3 neck = hmd.position + Vec3(0, -0.1, -0.4);
    CapturedPoints cloud;
    cloud.colour = roleColour(BodyPart::Head);
    cloud.withHeadset = true;
    for (int k = 0; k < 24; ++k) {
        const double a = k * 15.0 * kRadians;
        cloud.points.push_back(neck + 0.1 * Vec3(std::cos(a), std::sin(a), 0.0));
    }
    const RgbaImage without = renderer_->render(shot.scene, shot.camera);
    shot.scene.capturedPoints = {cloud};
    shot.scene.fittedSpheres = {{neck, 0.1, roleColour(BodyPart::Head), true}};
    const RgbaImage withHeadset = renderer_->render(shot.scene, shot.camera);

    // Only inside the glass (the reflection), and there at the reflected neck.
    const Mirror& m = *shot.scene.mirror;
    double left = kW, right = 0, top = kH, bottom = 0;
    for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) {
            const glm::dvec3 c = projectToPixel(shot.camera, m.centre + sx * m.width / 2 * m.right() + sy * m.height / 2 * Vec3(0, 1, 0), kW, kH);
            left = std::min(left, c.x), right = std::max(right, c.x), top = std::min(top, c.y), bottom = std::max(bottom, c.y);
        }
    size_t inGlass = 0, outside = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x)
            if (difference(withHeadset, without, x, y) > kDiffers)
                ++(x >= left - 1 && x <= right + 1 && y >= top - 1 && y <= bottom + 1 ? inGlass : outside);
    EXPECT_EQ(outside, 0u);
    EXPECT_GT(inGlass, 100u);
    const glm::dvec3 image = projectToPixel(shot.camera, Vec3(reflectionAbout(m) * glm::dvec4(neck, 1.0)), kW, kH);
    ASSERT_TRUE(onPicture(image));
    EXPECT_GT(difference(withHeadset, without, int(image.x), int(image.y)), 60);

    // Not marked as the headset's, the same cloud and sphere are seen before the eyes.
    shot.scene.capturedPoints[0].withHeadset = false;
    shot.scene.fittedSpheres[0].withHeadset = false;
    const RgbaImage aroundEyes = renderer_->render(shot.scene, shot.camera);
    size_t changed = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) changed += difference(aroundEyes, withHeadset, x, y) > kDiffers;
    EXPECT_GT(changed, 2000u);
}

TEST_F(RenderCapture, FromAboveTheSpheresAndPointsShowAndTheDeviceMarkersStayOnTop) {
    // The top view of the arm circles: both shoulders' spheres about the user, points around
    // the hands; the devices are markers drawn over everything, the shells' tint included.
    const Pose hmd{{0, 1.6, 0}, {1, 0, 0, 0}};
    PerBodyPart<Pose> devices;
    devices[index(BodyPart::Head)] = hmd;
    devices[index(BodyPart::LeftHand)] = {{-0.75, 1.4, 0}, {1, 0, 0, 0}};
    devices[index(BodyPart::RightHand)] = {{0.75, 1.4, 0}, {1, 0, 0, 0}};
    devices[index(BodyPart::Root)] = {{0, 1.0, 0.1}, {1, 0, 0, 0}};
    devices[index(BodyPart::LeftFoot)] = {{-0.12, 0.05, 0}, {1, 0, 0, 0}};
    devices[index(BodyPart::RightFoot)] = {{0.12, 0.05, 0}, {1, 0, 0, 0}};
    Shot shot = stageShot(devices, hmd, {}, View::Top, double(kW) / kH);
    const RgbaImage without = renderer_->render(shot.scene, shot.camera);
    const FittedSphere left{{-0.18, 1.4, 0}, 0.6, roleColour(BodyPart::LeftHand), false};
    const FittedSphere right{{0.18, 1.4, 0}, 0.6, roleColour(BodyPart::RightHand), false};
    shot.scene.fittedSpheres = {left, right};
    CapturedPoints ahead;  // in front of the user, clear of the markers
    ahead.colour = roleColour(BodyPart::LeftHand);
    for (int k = 0; k < 8; ++k) ahead.points.push_back(Vec3(-0.6 + 0.05 * k, 1.4, -0.55));
    shot.scene.capturedPoints = {ahead};
    const RgbaImage with = renderer_->render(shot.scene, shot.camera);
    for (int part = 0; part < kBodyPartCount; ++part) {  // each marker's middle: untouched by the shells
        // The headset's box sits 7 cm ahead of the eyes (scene_geometry.cpp); the others' on the pose.
        const Vec3 at = transformPoint(devices[part], part == index(BodyPart::Head) ? Vec3(0, 0, -0.07) : Vec3(0.0));
        const glm::dvec3 px = projectToPixel(shot.camera, at, kW, kH);
        ASSERT_TRUE(onPicture(px));
        EXPECT_LE(difference(with, without, int(px.x), int(px.y)), kDiffers) << bodyPartName(BodyPart(part));
    }
    for (const FittedSphere& s : {left, right}) {  // the centres' crosses, dark within the tint
        const glm::dvec3 centre = projectToPixel(shot.camera, s.centre, kW, kH);
        const glm::dvec3 shell = projectToPixel(shot.camera, s.centre + Vec3(0, 0, 0.3), kW, kH);
        EXPECT_GT(difference(with, without, int(shell.x), int(shell.y)), 20);  // tinted
        EXPECT_LT(brightness(with, int(centre.x), int(centre.y)) + 100, brightness(with, int(shell.x), int(shell.y)));
    }
    for (const glm::dvec3& px : projected(shot.camera, ahead.points))
        EXPECT_GT(difference(with, without, int(px.x), int(px.y)), 60);
}

TEST_F(RenderCapture, ASphereWithoutARadiusOrTooManyPointsIsRefusedAndDrawingGoesOn) {
    RenderScene scene;
    const Camera camera = kFront.camera();
    for (double r : {0.0, -0.3, double(NAN), double(INFINITY)}) {
        scene.fittedSpheres = {{{0, 1, 0}, r, {1, 1, 1}, false}};
        EXPECT_THROW(renderer_->render(scene, camera), std::invalid_argument) << r;
    }
    scene.fittedSpheres.clear();
    CapturedPoints many;
    many.points.assign(3000, Vec3(0, 1, 0));  // 72 000 vertices of dots
    scene.capturedPoints = {many};
    try {
        renderer_->render(scene, camera);
        ADD_FAILURE() << "3000 points drawn into a 65536-vertex buffer";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("3000 captured points"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("65536"), std::string::npos) << e.what();
    }
    scene.capturedPoints = {ring()};
    const RgbaImage after = renderer_->render(scene, camera);
    EXPECT_EQ(after.width, int(kW));
}

}  // namespace
}  // namespace fa::render
