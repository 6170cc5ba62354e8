#include "outlier_rule.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fa {
namespace {

double medianOf(std::vector<double> v) {
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
    const double upper = v[mid];
    if (v.size() % 2) return upper;
    return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<long>(mid)));
}

}  // namespace

int flagOutliers(std::span<const double> residuals, const OutlierRule& rule, std::vector<char>& out_outlier) {
    const size_t n = residuals.size();
    out_outlier.assign(n, 0);
    if (n < 5) return 0;
    const double centre = medianOf(std::vector<double>(residuals.begin(), residuals.end()));
    std::vector<double> deviation(n);
    for (size_t i = 0; i < n; ++i) deviation[i] = std::abs(residuals[i] - centre);
    const double sigma = 1.4826 * medianOf(deviation);
    const double limit = std::max(rule.k * sigma, rule.floor);

    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return deviation[a] > deviation[b]; });
    const auto most = static_cast<size_t>(std::floor(rule.maxFraction * static_cast<double>(n)));
    int count = 0;
    for (size_t i = 0; i < most && deviation[order[i]] > limit; ++i) {
        out_outlier[order[i]] = 1;
        ++count;
    }
    return count;
}

}  // namespace fa
