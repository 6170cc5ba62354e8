#pragma once
// The one small matrix toolbox of the calibration code: a symmetric 3x3 eigen decomposition
// (plane fits, point spreads) and 4x4 solves (sphere fits). GLM gives the storage; these give
// the numerics GLM lacks.
#include <algorithm>
#include <array>
#include <cmath>

#include "pose.h"

namespace fa {

// Eigen decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations. Eigenvalues are
// sorted ascending; vectors[i] is the unit eigenvector of values[i].
struct SymmetricEigen3 {
    std::array<double, 3> values{};
    std::array<Vec3, 3> vectors{};
};
SymmetricEigen3 eigenSymmetric(const glm::dmat3& m);

// Scatter matrix sum (p - mean)(p - mean)^T of points, and their mean.
struct Scatter {
    Vec3 mean{0.0};
    glm::dmat3 matrix{0.0};
};
template <class Range>
Scatter scatterOf(const Range& points) {
    Scatter s;
    double n = 0;
    for (const Vec3& p : points) { s.mean += p; n += 1; }
    if (n == 0) return s;
    s.mean /= n;
    for (const Vec3& p : points) {
        const Vec3 d = p - s.mean;
        s.matrix += glm::outerProduct(d, d);
    }
    return s;
}

template <int N>
using MatN = std::array<std::array<double, N>, N>;
template <int N>
using VecN = std::array<double, N>;
using Mat4 = MatN<4>;
using Vec4 = VecN<4>;

// Solves a * x = b by Gaussian elimination with partial pivoting. Returns false when a is
// singular to working precision (a pivot below 1e-14 of the largest entry).
template <int N>
bool solveLinear(MatN<N> a, VecN<N> b, VecN<N>& out_x) {
    double largest = 0;
    for (const auto& row : a)
        for (double x : row) largest = std::max(largest, std::abs(x));
    if (!(largest > 0) || !std::isfinite(largest)) return false;
    for (int col = 0; col < N; ++col) {
        int pivot = col;
        for (int r = col + 1; r < N; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) <= 1e-14 * largest) return false;
        std::swap(a[col], a[pivot]);
        std::swap(b[col], b[pivot]);
        for (int r = col + 1; r < N; ++r) {
            const double f = a[r][col] / a[col][col];
            for (int c = col; c < N; ++c) a[r][c] -= f * a[col][c];
            b[r] -= f * b[col];
        }
    }
    for (int r = N - 1; r >= 0; --r) {
        double s = b[r];
        for (int c = r + 1; c < N; ++c) s -= a[r][c] * out_x[c];
        out_x[r] = s / a[r][r];
    }
    return true;
}

// Inverse by N solves; false when a is singular.
template <int N>
bool invertLinear(const MatN<N>& a, MatN<N>& out_inverse) {
    for (int c = 0; c < N; ++c) {
        VecN<N> e{};
        e[c] = 1;
        VecN<N> x{};
        if (!solveLinear<N>(a, e, x)) return false;
        for (int r = 0; r < N; ++r) out_inverse[r][c] = x[r];
    }
    return true;
}

inline bool solve4(const Mat4& a, const Vec4& b, Vec4& out_x) { return solveLinear<4>(a, b, out_x); }
inline bool invert4(const Mat4& a, Mat4& out_inverse) { return invertLinear<4>(a, out_inverse); }

}  // namespace fa
