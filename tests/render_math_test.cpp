// The renderer's mathematics and choices that need no GPU: device selection against made-up
// devices (vk-bootstrap's fake-device tests), the cameras, the mirror's reflection, the room's
// geometry.
#include <random>

#include <gtest/gtest.h>

#include "camera.h"
#include "glass_on_screen.h"
#include "gpu_context.h"
#include "scene_geometry.h"
#include "test_support.h"

namespace fa::render {
namespace {

using testing_support::kRadians;

DeviceCandidate usable(const char* name, VkPhysicalDeviceType type) {
    return {name, type, true, true, true};
}

TEST(DeviceSelection, PrefersADiscreteGpuOverLavapipe) {
    std::string reason;
    const std::vector<DeviceCandidate> devices = {usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU),
                                                  usable("integrated", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
                                                  usable("H100", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)};
    EXPECT_EQ(chooseDevice(devices, reason), 2);
}

TEST(DeviceSelection, FallsBackToLavapipeWhenTheGpuCannotDraw) {
    std::string reason;
    DeviceCandidate gpu = usable("compute-only", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    gpu.hasGraphicsQueue = false;
    EXPECT_EQ(chooseDevice({gpu, usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)}, reason), 1);
    EXPECT_NE(reason.find("compute-only: no graphics queue"), std::string::npos) << reason;
}

TEST(DeviceSelection, NoDeviceSaysWhy) {
    std::string reason;
    EXPECT_EQ(chooseDevice({}, reason), -1);
    EXPECT_EQ(reason, "the Vulkan loader found no physical device");
    DeviceCandidate noClip = usable("old", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU);
    noClip.hasClipDistance = false;
    EXPECT_EQ(chooseDevice({noClip}, reason), -1);
    EXPECT_EQ(reason, "old: no shaderClipDistance");
}

TEST(Mirror, StandsAheadOfTheUserFacingThem) {
    // A user at (2, 1.6, 1) looking along +X (yaw -90 degrees), head tilted down a little.
    const Quat yaw = glm::angleAxis(-90.0 * kRadians, Vec3(0, 1, 0));
    const Quat pitch = glm::angleAxis(-20.0 * kRadians, Vec3(1, 0, 0));
    const Pose hmd{{2, 1.6, 1}, yaw * pitch};
    const Mirror m = mirrorInFront(hmd, 1.5, 1.2, 2.0, 0.05);
    EXPECT_NEAR(m.centre.x, 3.5, 1e-9);
    EXPECT_NEAR(m.centre.y, 1.05, 1e-9);
    EXPECT_NEAR(m.centre.z, 1.0, 1e-9);
    EXPECT_NEAR(glm::length(m.normal - Vec3(-1, 0, 0)), 0.0, 1e-9);
    // Facing the glass (+X), the user's right is +Z.
    EXPECT_NEAR(glm::length(m.right() - Vec3(0, 0, 1)), 0.0, 1e-9);
}

TEST(Mirror, ReflectionSwapsSidesAndKeepsThePlane) {
    Mirror m;
    m.centre = {0, 1, -1.5};
    m.normal = {0, 0, 1};
    const glm::dmat4 r = reflectionAbout(m);
    EXPECT_NEAR(glm::determinant(r), -1.0, 1e-12);  // why the mirrored pass flips its winding
    const Vec3 hand(-0.8, 1.4, 0.0);                // the user's left hand, 1.5 m before the glass
    const Vec3 image(r * glm::dvec4(hand, 1.0));
    EXPECT_NEAR(glm::length(image - Vec3(-0.8, 1.4, -3.0)), 0.0, 1e-12);  // as far behind it, same side
    const Vec3 onGlass(0.3, 0.2, -1.5);
    EXPECT_NEAR(glm::length(Vec3(r * glm::dvec4(onGlass, 1.0)) - onGlass), 0.0, 1e-12);
    EXPECT_GT(glm::dot(mirrorPlane(m), glm::dvec4(hand, 1.0)), 0.0);  // the user's side is kept
    EXPECT_LT(glm::dot(mirrorPlane(m), glm::dvec4(image, 1.0)), 0.0);
}

// Whether the pixel at fractions (u, v) of camera c's picture sees the glass: its ray from the
// eye meets the glass's plane inside the glass's rectangle.
bool seesGlass(const Camera& c, const Mirror& m, double u, double v) {
    const glm::dmat4 toStage = glm::inverse(c.viewProjection());
    const glm::dvec4 nearClip = toStage * glm::dvec4(2 * u - 1, 2 * v - 1, 0.0, 1.0);
    const glm::dvec4 farClip = toStage * glm::dvec4(2 * u - 1, 2 * v - 1, 1.0, 1.0);
    const Vec3 a = Vec3(nearClip) / nearClip.w, b = Vec3(farClip) / farClip.w;
    const double da = glm::dot(a - m.centre, m.normal), db = glm::dot(b - m.centre, m.normal);
    if (da * db > 0) return false;
    const Vec3 hit = a + (b - a) * (da / (da - db)) - m.centre;
    return std::abs(glm::dot(hit, m.right())) <= m.width / 2 && std::abs(hit.y) <= m.height / 2;
}

// Every point of the rectangle (a grid over it, its edges a ten-thousandth of the picture in,
// where the renderer takes two pixels off: its corners may lie on the outline) sees the glass.
void expectInsideTheGlass(const Camera& c, const Mirror& m, const glm::vec4& r) {
    const double e = 1e-4;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j) {
            const double u = r.x + e + (r.z - r.x - 2 * e) * i / 20.0, v = r.y + e + (r.w - r.y - 2 * e) * j / 20.0;
            EXPECT_TRUE(seesGlass(c, m, u, v)) << "(" << u << ", " << v << ")";
        }
}

TEST(GlassOnScreen, TheInsideRectangleSeesOnlyGlass) {
    Mirror m;
    m.centre = {0, 1.05, -1.5};
    m.normal = {0, 0, 1};
    // Head on, the whole glass in the picture: the outline is upright and the inside all of it.
    const Camera ahead = lookAtCamera({0, 1.05, 0.5}, m.centre, 90.0 * kRadians, 1.0);
    const glm::vec4 outer = glassOnScreen(ahead, m), inner = glassInsideOnScreen(ahead, m);
    ASSERT_GT(inner.z, inner.x);
    ASSERT_GT(inner.w, inner.y);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(inner[k], outer[k], 1e-6);
    expectInsideTheGlass(ahead, m, inner);
    // From the eyes, looking down at it and from one side: a trapezoid, running off the picture;
    // the inside is narrower than its bounds and still sees only glass.
    const Camera oblique = lookAtCamera({0.6, 1.6, 0.0}, {0, 0.9, -1.5}, 70.0 * kRadians, 16.0 / 9.0);
    const glm::vec4 bounds = glassOnScreen(oblique, m), inside = glassInsideOnScreen(oblique, m);
    ASSERT_GT(inside.z, inside.x);
    ASSERT_GT(inside.w, inside.y);
    EXPECT_LT(inside.z - inside.x, bounds.z - bounds.x - 0.01);
    expectInsideTheGlass(oblique, m, inside);
    // Heads anywhere before the glass, turned and rolled every way: a rectangle is only given
    // where it holds, and it is given for most.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int given = 0;
    for (int k = 0; k < 300; ++k) {
        const Vec3 eye(1.5 * unit(random), 1.05 + 0.8 * unit(random), -0.9 + 1.4 * unit(random) + 0.6);
        const Quat turn = glm::angleAxis(50.0 * kRadians * unit(random), Vec3(0, 1, 0)) *
                          glm::angleAxis(40.0 * kRadians * unit(random), Vec3(1, 0, 0)) *
                          glm::angleAxis(70.0 * kRadians * unit(random), Vec3(0, 0, 1));
        const Camera c = poseCamera({eye, turn}, 90.0 * kRadians, 16.0 / 9.0);
        const glm::vec4 r = glassInsideOnScreen(c, m);
        if (r.z <= r.x || r.w <= r.y) continue;
        ++given;
        expectInsideTheGlass(c, m, r);
    }
    EXPECT_GT(given, 100);
}

TEST(GlassOnScreen, NoInsideFromBehindTheGlassOrLevelWithIt) {
    Mirror m;
    m.centre = {0, 1.05, -1.5};
    m.normal = {0, 0, 1};
    const glm::vec4 behind = glassInsideOnScreen(lookAtCamera({0, 1.2, -3.0}, m.centre, 70.0 * kRadians, 1.0), m);
    EXPECT_LE(behind.z, behind.x);  // the glass is culled from behind: nothing hides the room
    const glm::vec4 level = glassInsideOnScreen(lookAtCamera({3, 1.2, -1.5}, m.centre, 70.0 * kRadians, 1.0), m);
    EXPECT_LE(level.z, level.x);
    EXPECT_LE(glassInsideOnScreen(topCamera({0, 0, -1}, {0, 0, -1}, 2.0, 1.0), m).z, 0.0f);  // orthographic
    // Leaning into the glass, nearer than the near plane (5 cm) from some of it or all: the near
    // plane cuts the glass, which then hides nothing there.
    for (const double gap : {0.03, 0.08}) {
        SCOPED_TRACE(gap);
        const Camera leaning = lookAtCamera({0.3, 1.2, -1.5 + gap}, {0.0, 1.05, -1.5}, 90.0 * kRadians, 1.0);
        const glm::vec4 r = glassInsideOnScreen(leaning, m);
        if (r.z > r.x && r.w > r.y) expectInsideTheGlass(leaning, m, r);
        const Camera ahead = lookAtCamera({0, 1.05, -1.5 + gap}, {0, 1.05, -3}, 90.0 * kRadians, 1.0);
        const glm::vec4 straight = glassInsideOnScreen(ahead, m);
        if (gap < 0.05) EXPECT_LE(straight.z, straight.x);  // all of it nearer than the near plane
        else expectInsideTheGlass(ahead, m, straight);
    }
}

TEST(Camera, LooksAtItsTargetAndPutsTheLeftOnTheLeft) {
    const Camera c = lookAtCamera({0, 1.6, 0}, {0, 1.6, -2}, 50.0 * kRadians, 4.0 / 3.0);
    const glm::dvec3 centre = projectToPixel(c, {0, 1.6, -2}, 400, 300);
    EXPECT_NEAR(centre.x, 200.0, 1e-9);
    EXPECT_NEAR(centre.y, 150.0, 1e-9);
    EXPECT_LT(projectToPixel(c, {-0.5, 1.6, -2}, 400, 300).x, 200.0);  // -X, the viewer's left
    EXPECT_LT(projectToPixel(c, {0, 2.0, -2}, 400, 300).y, 150.0);     // up is up the picture
    EXPECT_LT(projectToPixel(c, {0, 1.6, 1}, 400, 300).z, 0.0);        // behind: not in the picture
}

TEST(Camera, TopViewIsOrthographicWithTheFacingUp) {
    const Camera c = topCamera({1, 0.9, 2}, {1, 0, 0}, 1.4, 2.0);
    const glm::dvec3 mid = projectToPixel(c, {1, 0, 2}, 800, 400);
    EXPECT_NEAR(mid.x, 400.0, 1e-9);
    EXPECT_NEAR(mid.y, 200.0, 1e-9);
    // Straight down: a point's height does not move it in the picture.
    const glm::dvec3 high = projectToPixel(c, {1.5, 1.7, 2.3}, 800, 400), low = projectToPixel(c, {1.5, 0, 2.3}, 800, 400);
    EXPECT_NEAR(high.x, low.x, 1e-9);
    EXPECT_NEAR(high.y, low.y, 1e-9);
    EXPECT_LT(high.z, low.z);  // but it is nearer
    EXPECT_NEAR(projectToPixel(c, {1 + 1.4, 0, 2}, 800, 400).y, 0.0, 1e-9);  // 1.4 m ahead: the top edge
    EXPECT_GT(projectToPixel(c, {1, 0, 2.5}, 800, 400).x, 400.0);            // facing +X, +Z is to the right
}

TEST(SceneGeometry, EveryTriangleFacesOutOfItsBox) {
    std::vector<SceneVertex> v;
    const Pose pose{{1, 2, 3}, glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3)))};
    appendBox(v, pose, {0.1, 0, 0}, {0.2, 0.1, 0.05}, {1, 0, 0});
    ASSERT_EQ(v.size(), 36u);
    const glm::vec3 centre(transformPoint(pose, {0.1, 0, 0}));
    for (size_t t = 0; t < v.size(); t += 3) {
        const glm::vec3 n = glm::cross(v[t + 1].position - v[t].position, v[t + 2].position - v[t].position);
        EXPECT_GT(glm::dot(n, v[t].position - centre), 0.0f) << "triangle " << t / 3;  // counter-clockwise outside
        EXPECT_GT(glm::dot(n, v[t].normal), 0.0f);
    }
}

TEST(SceneGeometry, TheRoomFacesInAndTheFloorUp) {
    std::vector<SceneVertex> v;
    Room room;
    room.centre = {1, 0, -1};
    room.forward = {1, 0, 1};
    appendRoom(v, room);
    ASSERT_GE(v.size(), 30u);
    for (size_t t = 0; t < 30; t += 3) {  // the floor and the four walls come first
        const glm::vec3 n = glm::cross(v[t + 1].position - v[t].position, v[t + 2].position - v[t].position);
        const glm::vec3 middle = (v[t].position + v[t + 1].position + v[t + 2].position) / 3.0f;
        const glm::vec3 inward = glm::vec3(room.centre.x, 1.4f, room.centre.z) - middle;
        EXPECT_GT(glm::dot(n, inward), 0.0f) << "triangle " << t / 3;
    }
    EXPECT_EQ(v[0].colour.a, 0.0f);  // the floor carries the grid
}

}  // namespace
}  // namespace fa::render
