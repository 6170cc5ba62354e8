// jump_filter: a tracking jump of a few centimetres for a few samples is caught on any
// movement of the calibration exercises, at any tracking rate, and ordinary movement is never
// taken for one.
#include "jump_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// A hand on a circle of radius r at f Hz (arm circles at their fastest: 1 Hz, 0.5 m), with
// jitter; the position at sample i of a track at `rate` Hz.
struct Circle {
    Vec3 centre{0.3, 1.4, -0.2};
    double radius = 0.5, hertz = 1.0;
    Vec3 at(double t) const {
        const double a = 2 * kPi * hertz * t;
        return centre + radius * Vec3(0, std::cos(a), std::sin(a));
    }
};

TEST(JumpFilter, FastestArmCirclesWithJitterAreNeverAJump) {
    for (double rate : {72.0, 90.0, 120.0}) {
        Rng rng(7);
        JumpFilter filter;
        const Circle circle;
        for (int i = 0; i < 20 * static_cast<int>(rate); ++i) {
            const double t = i / rate + rng.uniform(-0.001, 0.001);
            EXPECT_FALSE(filter.isJump(circle.at(t) + rng.gaussian3(0.001), t)) << rate << " Hz, sample " << i;
        }
        EXPECT_EQ(filter.jumps(), 0) << rate << " Hz";
    }
}

TEST(JumpFilter, JumpsOfFiveToFortyCentimetresForOneToFiveSamplesAreCaughtWhole) {
    for (double size : {0.05, 0.1, 0.27, 0.4}) {
        for (int length = 1; length <= 5; ++length) {
            Rng rng(static_cast<std::uint64_t>(size * 1000) + length);
            JumpFilter filter;
            const Circle circle;
            const Vec3 away = size * rng.direction();
            int flagged = 0;
            for (int i = 0; i < 900; ++i) {
                const double t = i / 90.0;
                const bool jumped = i >= 400 && i < 400 + length;
                const Vec3 p = circle.at(t) + rng.gaussian3(0.0005) + (jumped ? away : Vec3(0.0));
                const bool flag = filter.isJump(p, t);
                EXPECT_EQ(flag, jumped) << size << " m for " << length << " samples, sample " << i;
                flagged += flag;
            }
            EXPECT_EQ(flagged, length);
            EXPECT_EQ(filter.jumps(), 1) << size << " m for " << length << " samples";
            EXPECT_NEAR(filter.largestJump(), size, 0.05);  // from the prediction, which errs by centimetres over 5 samples of the fastest circles
        }
    }
}

TEST(JumpFilter, ADeviceThatStaysAwayHasMovedAndIsTakenThere) {
    JumpFilter filter;
    int flagged = 0;
    for (int i = 0; i < 200; ++i) {
        const double t = i / 90.0;
        // Standing still, then re-localised 30 cm away for good.
        const Vec3 p = i < 100 ? Vec3(0, 1, 0) : Vec3(0.3, 1, 0);
        flagged += filter.isJump(p, t);
    }
    EXPECT_EQ(filter.jumps(), 1);
    // Taken once it has been away longer than a glitch lasts.
    EXPECT_NEAR(flagged, JumpFilterParams{}.longestJump * 90, 2);
    EXPECT_FALSE(filter.isJump(Vec3(0.3, 1, 0), 200 / 90.0));
}

TEST(JumpFilter, AfterADropoutTheNextSampleStartsAfresh) {
    JumpFilter filter;
    for (int i = 0; i < 50; ++i) EXPECT_FALSE(filter.isJump(Vec3(0, 1, 0.01 * i), i / 90.0));
    // Half a second without rows: the hand has moved on; that is no jump.
    EXPECT_FALSE(filter.isJump(Vec3(0.4, 1.2, 0.0), 50 / 90.0 + 0.5));
    EXPECT_EQ(filter.jumps(), 0);
}

TEST(JumpFilter, ANonFinitePositionIsAJumpAndDoesNotPoisonTheHistory) {
    JumpFilter filter;
    EXPECT_FALSE(filter.isJump(Vec3(0, 1, 0), 0.0));
    EXPECT_TRUE(filter.isJump(Vec3(NAN, 1, 0), 1 / 90.0));
    EXPECT_FALSE(filter.isJump(Vec3(0, 1, 0), 2 / 90.0));
}

}  // namespace
}  // namespace fa
