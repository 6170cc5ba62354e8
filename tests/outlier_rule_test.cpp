// outlier_rule: the Hampel identifier on residuals leaves out wild points, keeps a fit's tails
// and never leaves out more than its share.
#include "outlier_rule.h"

#include <gtest/gtest.h>

#include <vector>

#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

TEST(OutlierRule, GaussianResidualsLoseNothingAndWildOnesAreFlagged) {
    Rng rng(3);
    std::vector<double> r;
    for (int i = 0; i < 200; ++i) r.push_back(0.001 * rng.gaussian());
    std::vector<char> flags;
    EXPECT_EQ(flagOutliers(r, OutlierRule{}, flags), 0);
    r[17] = 0.12;
    r[90] = -0.05;
    EXPECT_EQ(flagOutliers(r, OutlierRule{}, flags), 2);
    EXPECT_TRUE(flags[17]);
    EXPECT_TRUE(flags[90]);
}

TEST(OutlierRule, ResidualsUnderTheFloorAreNeverOutliers) {
    // A tight fit whose worst point is 4 robust sigmas out, but 3 mm: kept.
    std::vector<double> r(50, 0.0);
    for (size_t i = 0; i < r.size(); ++i) r[i] = (i % 2 ? 1 : -1) * 0.0005;
    r[3] = 0.003;
    std::vector<char> flags;
    EXPECT_EQ(flagOutliers(r, OutlierRule{}, flags), 0);
}

TEST(OutlierRule, NeverMoreThanItsShare) {
    // Half the points far off: the model is wrong, and the rule leaves out only 20 %.
    std::vector<double> r;
    for (int i = 0; i < 100; ++i) r.push_back(i < 50 ? 0.0 : 0.1 + 0.001 * i);
    std::vector<char> flags;
    EXPECT_LE(flagOutliers(r, OutlierRule{}, flags), 20);
}

TEST(OutlierRule, TooFewResidualsHaveNoScale) {
    const std::vector<double> r{0.0, 0.0, 1.0};
    std::vector<char> flags;
    EXPECT_EQ(flagOutliers(r, OutlierRule{}, flags), 0);
    EXPECT_EQ(flags.size(), 3u);
}

}  // namespace
}  // namespace fa
