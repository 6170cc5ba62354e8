// head_centre (§3.2.2): the HMD turning about a known pivot, the head centre found on the
// grid within one cell, for a user standing anywhere and facing any way.
#include "head_centre.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// The HMD turned by yaw (about the vertical) and pitch (about its own right) about a pivot
// fixed in its frame at `pivotInHmd`, which stays at `pivotInStage`. `baseYawDeg` is the
// user's facing.
Pose hmdAbout(const Vec3& pivotInStage, const Vec3& pivotInHmd, double baseYawDeg, double yawDeg, double pitchDeg) {
    const Quat rotation = glm::angleAxis((baseYawDeg + yawDeg) * kRadians, Vec3(0, 1, 0)) *
                          glm::angleAxis(pitchDeg * kRadians, Vec3(1, 0, 0));
    return Pose{pivotInStage - rotation * pivotInHmd, rotation};
}

// Head rotations: neutral first, then yaw -60..60 and pitch -40..40 in 10 degree steps, in a
// fixed shuffled order.
std::vector<Pose> headRotations(const Vec3& pivotInStage, const Vec3& pivotInHmd, double baseYawDeg) {
    std::vector<std::pair<int, int>> angles;
    for (int yaw = -60; yaw <= 60; yaw += 10)
        for (int pitch = -40; pitch <= 40; pitch += 10)
            if (yaw != 0 || pitch != 0) angles.push_back({yaw, pitch});
    Rng(17).shuffle(angles);
    std::vector<Pose> poses{hmdAbout(pivotInStage, pivotInHmd, baseYawDeg, 0, 0)};
    for (auto [yaw, pitch] : angles) poses.push_back(hmdAbout(pivotInStage, pivotInHmd, baseYawDeg, yaw, pitch));
    return poses;
}

struct Placement {
    const char* name;
    Vec3 neckInStage;
    double facingDeg;
};

const Placement kPlacements[] = {
    {"facing -Z at the stage origin", Vec3(0, 1.51, 0), 0},
    {"facing +X, moved to (2.5, -, -1.5)", Vec3(2.5, 1.51, -1.5), -90},
    {"facing 135 degrees, moved to (-3, -, 4)", Vec3(-3, 1.31, 4), 135},
    {"facing +Z, far from the origin", Vec3(40, 1.71, -35), 180},
};

void expectHeadCentre(const Vec3& pivotInHmd, const Vec3& expected) {
    for (const Placement& placement : kPlacements) {
        SCOPED_TRACE(placement.name);
        HeadCentreGrid grid;
        for (const Pose& pose : headRotations(placement.neckInStage, pivotInHmd, placement.facingDeg))
            grid.addHmdPose(pose);
        ASSERT_FALSE(grid.empty());
        const Vec3 centre = grid.headCentre();
        EXPECT_LE(std::abs(centre.x - expected.x), HeadCentreGrid::kCell) << "metres, right";
        EXPECT_EQ(centre.y, 0.0) << "the grid's plane";
        EXPECT_LE(std::abs(centre.z - expected.z), HeadCentreGrid::kCell) << "metres, behind";
        // Its largest displacement is that of the pivot's projection: the pivot is 11 cm
        // below it, and a 40 degree nod moves a point 11 cm away by 2 * 0.11 * sin(20 deg).
        EXPECT_LT(grid.leastDisplacement(), 2 * 0.11 * std::sin(20 * kRadians) + 0.01) << "metres";
    }
}

// The neck pivot 11 cm below and 9 cm behind the HMD (+Z is behind in the HMD's frame).
TEST(HeadCentreGrid, PivotBelowAndBehindTheHmd) {
    expectHeadCentre(Vec3(0, -0.11, 0.09), Vec3(0, 0, 0.09));
}

// The HMD worn 3 cm off to the side of the neck.
TEST(HeadCentreGrid, PivotOffsetToTheSide) {
    expectHeadCentre(Vec3(0.03, -0.11, 0.09), Vec3(0.03, 0, 0.09));
    expectHeadCentre(Vec3(-0.03, -0.11, 0.09), Vec3(-0.03, 0, 0.09));
}

// A child's head: the pivot closer behind the eyes.
TEST(HeadCentreGrid, PivotCloserBehindTheHmd) {
    expectHeadCentre(Vec3(0, -0.08, 0.06), Vec3(0, 0, 0.06));
}

// The fitted rule's head centre: the neck's centre of rotation as the HMD saw it, on the grid's
// plane. Exact for a head turning about a fixed pivot, wherever the user stands and faces.
TEST(HeadCentreGrid, APivotFixedInTheStageSeenFromTheHmdIsItsFootOnThePlane) {
    const Vec3 pivotInHmd(0.02, -0.11, 0.09);
    for (const Placement& placement : kPlacements) {
        HeadCentreGrid grid;
        for (const Pose& pose : headRotations(placement.neckInStage, pivotInHmd, placement.facingDeg))
            grid.addHmdPose(pose);
        const Vec3 seen = grid.onPlane(placement.neckInStage);
        EXPECT_LT(glm::distance(seen, Vec3(0.02, 0, 0.09)), 1e-9) << placement.name;
    }
    EXPECT_EQ(HeadCentreGrid().onPlane(Vec3(1, 2, 3)), Vec3(0.0)) << "no poses: nothing seen";
    // Without its cells (the fitted rule's flow) the grid sees the pivot the same.
    HeadCentreGrid noCells(false);
    for (const Pose& pose : headRotations(kPlacements[1].neckInStage, pivotInHmd, kPlacements[1].facingDeg))
        noCells.addHmdPose(pose);
    EXPECT_LT(glm::distance(noCells.onPlane(kPlacements[1].neckInStage), Vec3(0.02, 0, 0.09)), 1e-9);
    EXPECT_EQ(noCells.headCentre(), Vec3(0.0));
}

// The published grid measures each cell's displacement from where it was at the first pose.
// Where 2b begins before the head rotations do (a recording's person still circling the arms
// when the shoulders converged, the body 5 cm to one side of where it settles), that offset is
// every cell's largest displacement, nearly alike across the head, and the pick runs sideways
// to the grid's edge; the pivot as the HMD saw it, on average over the poses, stays within
// millimetres.
TEST(HeadCentreGrid, AnOffsetFirstPoseSendsThePublishedPickSidewaysButNotThePivotSeen) {
    const Vec3 pivotInHmd(0, -0.11, 0.09), neck(0.3, 1.5, -0.2);
    HeadCentreGrid grid;
    for (int i = 0; i < 1200; ++i) {
        const double t = i / 90.0;
        const double pitch = 40 * std::sin(2 * kPi * 0.5 * t), yaw = 20 * std::sin(2 * kPi * 0.21 * t);
        const Vec3 at = i < 45 ? neck + Vec3(0.05, 0, 0) : neck;  // half a second off to the side
        grid.addHmdPose(i < 45 ? hmdAbout(at, pivotInHmd, 0, 0, 0) : hmdAbout(at, pivotInHmd, 0, yaw, pitch));
    }
    EXPECT_GT(std::abs(grid.headCentre().x), 0.03) << "metres to the side: the published rule";
    EXPECT_LT(glm::distance(grid.onPlane(neck), Vec3(0, 0, 0.09)), 0.002) << "metres: the pivot as the HMD saw it";
}

TEST(HeadCentreGrid, EmptyUntilTheFirstFinitePose) {
    HeadCentreGrid grid;
    EXPECT_TRUE(grid.empty());
    EXPECT_EQ(grid.headCentre(), Vec3(0.0));
    EXPECT_EQ(grid.leastDisplacement(), 0.0);
    grid.addHmdPose(Pose{Vec3(NAN, 1.6, 0), Quat(1, 0, 0, 0)});
    EXPECT_TRUE(grid.empty()) << "a non-finite pose is not a sample";
    grid.addHmdPose(Pose{Vec3(0, 1.6, 0), Quat(1, 0, 0, 0)});
    EXPECT_FALSE(grid.empty());
}

TEST(HeadCentreGrid, CellCentresSpanTheDocumentedArea) {
    // session-flow.md: 5 mm cells over 0 to 20 cm behind the HMD and 10 cm to either side.
    const Vec3 first = HeadCentreGrid::cellCentre(0, 0);
    const Vec3 last = HeadCentreGrid::cellCentre(HeadCentreGrid::kBehindCells - 1, HeadCentreGrid::kSideCells - 1);
    EXPECT_NEAR(first.x, -0.0975, 1e-12);
    EXPECT_NEAR(first.z, 0.0025, 1e-12);
    EXPECT_NEAR(last.x, 0.0975, 1e-12);
    EXPECT_NEAR(last.z, 0.1975, 1e-12);
    EXPECT_EQ(first.y, 0.0);
}

}  // namespace
}  // namespace fa
