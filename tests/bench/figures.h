#pragma once
// The accuracy commands' two summaries of a list of errors: its median and its worst (NaN for
// an empty list, printed as such, so that a missing figure is never a zero).
#include <algorithm>
#include <cmath>
#include <vector>

namespace fa::bench {

inline double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return 0.5 * (v[v.size() / 2] + v[(v.size() - 1) / 2]);
}

inline double worst(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

}  // namespace fa::bench
