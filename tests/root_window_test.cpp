// The leg swings' averaged root frame (calibration/root_window.h): points wait for the root
// samples after them, come out in the frame averaged over the window, keep their order and
// who they are, and the averaging lowers the root tracker's orientation noise at the foot.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "root_window.h"
#include "test_support.h"

namespace fa {
namespace {

using testing_support::kRadians;
using testing_support::Rng;

Quat turn(double degrees, const Vec3& axis) { return glm::angleAxis(degrees * kRadians, glm::normalize(axis)); }

TEST(RootWindow, APointWaitsForTheRootSamplesAfterIt) {
    RootWindow window(0.05);
    const Pose root{Vec3(1, 0.9, -2), turn(30, Vec3(0, 1, 0))};
    window.addRoot(0.0, root);
    window.addPoint(0.0, 1, Vec3(1.2, 0.1, -2));
    EXPECT_TRUE(window.takeReady().empty()) << "no root sample after it yet";
    window.addRoot(0.04, root);
    EXPECT_TRUE(window.takeReady().empty());
    window.addRoot(0.06, root);
    const std::vector<RootWindow::Point> ready = window.takeReady();
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0].which, 1);
    EXPECT_DOUBLE_EQ(ready[0].time, 0.0);
    const Vec3 expected = inverseTransformPoint(root, Vec3(1.2, 0.1, -2));
    EXPECT_LT(glm::distance(ready[0].inRoot, expected), 1e-12);
    EXPECT_TRUE(window.takeReady().empty()) << "taken once";
}

// A root turning steadily (20 degrees a second, faster than a pelvis during leg swings): the
// average of a symmetric window is the pose at the middle, so a point rigid on the pelvis comes
// out where it is, to well under a millimetre at a leg's length. The first half window has
// root samples only after its points, and is off by more (1.6 mm at the first).
TEST(RootWindow, ASteadyTurnAveragesToThePoseAtThePoint) {
    RootWindow window(0.05);
    const Vec3 footInRoot(0.1, -0.85, 0.12);
    auto rootAt = [](double t) { return Pose{Vec3(0.3 + 0.02 * t, 0.95, 0.1 * t), turn(10 + 20 * t, Vec3(0.2, 1, 0.1))}; };
    std::vector<RootWindow::Point> out;
    for (int i = 0; i < 90; ++i) {
        const double t = i / 90.0;
        window.addRoot(t, rootAt(t));
        window.addPoint(t, 0, transformPoint(rootAt(t), footInRoot));
        for (const RootWindow::Point& p : window.takeReady()) out.push_back(p);
    }
    ASSERT_GE(out.size(), 80u);
    for (size_t i = 1; i < out.size(); ++i) EXPECT_GT(out[i].time, out[i - 1].time) << "oldest first";
    for (const RootWindow::Point& p : out)
        EXPECT_LT(glm::distance(p.inRoot, footInRoot), p.time < 0.05 ? 2e-3 : 2e-4) << "t " << p.time;
}

// Orientation noise of 0.1 degree on the root tracker, a still foot 0.9 m below it: averaged
// over 0.1 s at 90 Hz (9 samples) the foot's scatter in the root frame falls by about three.
TEST(RootWindow, AveragingLowersTheRootsOrientationNoiseAtTheFoot) {
    Rng rng(11);
    const Pose root{Vec3(0, 0.95, 0), Quat(1, 0, 0, 0)};
    const Vec3 foot(0.1, 0.05, 0.0);
    auto scatter = [&](double half) {
        RootWindow window(half);
        double sum = 0;
        int n = 0;
        const Vec3 truth = inverseTransformPoint(root, foot);
        for (int i = 0; i < 2000; ++i) {
            const double t = i / 90.0;
            const Vec3 noise = rng.gaussian3(0.1 * kRadians);
            Pose noisy = root;
            noisy.rotation = glm::normalize(Quat(1, 0.5 * noise.x, 0.5 * noise.y, 0.5 * noise.z)) * root.rotation;
            window.addRoot(t, noisy);
            window.addPoint(t, 0, foot);
            for (const RootWindow::Point& p : window.takeReady()) {
                sum += glm::dot(p.inRoot - truth, p.inRoot - truth);
                ++n;
            }
        }
        return std::sqrt(sum / n);
    };
    const double raw = scatter(0.0), averaged = scatter(0.05);
    EXPECT_GT(raw, 0.0015) << "0.1 degree at 0.9 m, two axes";
    EXPECT_LT(averaged, raw / 2.5);
}

TEST(RootWindow, APointWithNoRootNearItIsDroppedAndClearForgetsEverything) {
    RootWindow window(0.05);
    window.addRoot(0.0, Pose{});
    window.addPoint(0.5, 0, Vec3(1, 0, 0));  // the root tracker lost around it
    window.addRoot(1.0, Pose{});
    EXPECT_TRUE(window.takeReady().empty());
    window.addPoint(1.0, 0, Vec3(1, 0, 0));
    window.clear();
    window.addRoot(2.0, Pose{});
    EXPECT_TRUE(window.takeReady().empty()) << "the point before clear() is gone";
}

}  // namespace
}  // namespace fa
