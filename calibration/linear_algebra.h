#pragma once
// The one small matrix toolbox of the calibration code: a symmetric 3x3 eigen decomposition
// (plane fits, point spreads) and 4x4 solves (sphere fits). GLM gives the storage; these give
// the numerics GLM lacks.
#include <array>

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

using Mat4 = std::array<std::array<double, 4>, 4>;
using Vec4 = std::array<double, 4>;

// Solves a * x = b by Gaussian elimination with partial pivoting. Returns false when a is
// singular to working precision (a pivot below 1e-14 of the largest entry).
bool solve4(Mat4 a, Vec4 b, Vec4& out_x);

// Inverse of a symmetric positive definite 4x4 matrix; false when it is singular.
bool invert4(const Mat4& a, Mat4& out_inverse);

}  // namespace fa
