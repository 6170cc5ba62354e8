#pragma once
// The accuracy commands' two summaries of a list of errors: its median and its worst (NaN for
// an empty list, printed as such, so that a missing figure is never a zero).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace fa::bench {

inline double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return 0.5 * (v[v.size() / 2] + v[(v.size() - 1) / 2]);
}

inline double worst(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

// The users an accuracy command runs on: `--users N` of them, with seeds from `--first-seed S`.
struct Population {
    int users;
    std::uint64_t first = 1;
    // Takes argv[i] and the value after it where it is one of the two: whether it was.
    bool read(int argc, char** argv, int& i) {
        if (!std::strcmp(argv[i], "--users") && i + 1 < argc) users = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--first-seed") && i + 1 < argc) first = std::strtoull(argv[++i], nullptr, 10);
        else return false;
        return true;
    }
};

}  // namespace fa::bench
