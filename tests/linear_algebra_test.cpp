// linear_algebra: the symmetric 3x3 eigen decomposition (plane fits, point spreads) and the 4x4
// solves (sphere fits), against matrices whose answer is known by construction.
#include "linear_algebra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

glm::dmat3 diagonal(double a, double b, double c) {
    glm::dmat3 m(0.0);
    m[0][0] = a;
    m[1][1] = b;
    m[2][2] = c;
    return m;
}

// R D R^T: eigenvalues D, eigenvectors the columns of R.
glm::dmat3 rotated(const Quat& q, const glm::dmat3& d) {
    const glm::dmat3 r = glm::mat3_cast(q);
    return r * d * glm::transpose(r);
}

// A v = lambda v, |v| = 1, the vectors mutually orthogonal, values ascending. `scale` is the
// largest |eigenvalue|, so the tolerances are relative to the matrix's size.
void expectValidDecomposition(const glm::dmat3& a, const SymmetricEigen3& e, double scale = 1.0) {
    EXPECT_LE(e.values[0], e.values[1]);
    EXPECT_LE(e.values[1], e.values[2]);
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE("eigenpair " + std::to_string(i));
        EXPECT_NEAR(glm::length(e.vectors[i]), 1.0, 1e-12);
        const Vec3 residual = a * e.vectors[i] - e.values[i] * e.vectors[i];
        EXPECT_LT(glm::length(residual), 1e-9 * scale);
        for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(e.vectors[i], e.vectors[j]), 0.0, 1e-9);
    }
}

// Same axis up to sign: |v . w| = 1.
void expectSameAxis(const Vec3& v, const Vec3& w) {
    EXPECT_NEAR(std::abs(glm::dot(v, w)), 1.0, 1e-9) << "(" << v.x << ", " << v.y << ", " << v.z << ") vs ("
                                                     << w.x << ", " << w.y << ", " << w.z << ")";
}

TEST(EigenSymmetric, DiagonalMatrixGivesItsEntriesSortedAndTheAxes) {
    const glm::dmat3 a = diagonal(3.0, 1.0, 2.0);
    const SymmetricEigen3 e = eigenSymmetric(a);
    EXPECT_NEAR(e.values[0], 1.0, 1e-12);
    EXPECT_NEAR(e.values[1], 2.0, 1e-12);
    EXPECT_NEAR(e.values[2], 3.0, 1e-12);
    expectSameAxis(e.vectors[0], Vec3(0, 1, 0));
    expectSameAxis(e.vectors[1], Vec3(0, 0, 1));
    expectSameAxis(e.vectors[2], Vec3(1, 0, 0));
    expectValidDecomposition(a, e, 3.0);
}

TEST(EigenSymmetric, NegativeAndZeroEigenvaluesSortAscending) {
    const glm::dmat3 a = diagonal(0.0, 7.0, -4.0);
    const SymmetricEigen3 e = eigenSymmetric(a);
    EXPECT_NEAR(e.values[0], -4.0, 1e-12);
    EXPECT_NEAR(e.values[1], 0.0, 1e-12);
    EXPECT_NEAR(e.values[2], 7.0, 1e-12);
    expectSameAxis(e.vectors[0], Vec3(0, 0, 1));
    expectSameAxis(e.vectors[1], Vec3(1, 0, 0));
    expectSameAxis(e.vectors[2], Vec3(0, 1, 0));
}

TEST(EigenSymmetric, RotatedDiagonalRecoversValuesAndRotationColumns) {
    Rng rng(20240611);
    for (int trial = 0; trial < 200; ++trial) {
        SCOPED_TRACE("random rotation " + std::to_string(trial));
        const Quat q = rng.rotation();
        const double d0 = rng.uniform(-5, 5), d1 = d0 + rng.uniform(0.01, 3), d2 = d1 + rng.uniform(0.01, 3);
        // Give the values to the axes in a scrambled order, so sorting is exercised too.
        const glm::dmat3 a = rotated(q, diagonal(d2, d0, d1));
        const glm::dmat3 r = glm::mat3_cast(q);
        const SymmetricEigen3 e = eigenSymmetric(a);
        EXPECT_NEAR(e.values[0], d0, 1e-9);
        EXPECT_NEAR(e.values[1], d1, 1e-9);
        EXPECT_NEAR(e.values[2], d2, 1e-9);
        expectSameAxis(e.vectors[0], r[1]);
        expectSameAxis(e.vectors[1], r[2]);
        expectSameAxis(e.vectors[2], r[0]);
        expectValidDecomposition(a, e, std::max(std::abs(d0), std::abs(d2)));
    }
}

TEST(EigenSymmetric, RepeatedEigenvalueGivesAnOrthonormalBasisOfItsPlane) {
    Rng rng(7);
    for (int trial = 0; trial < 50; ++trial) {
        SCOPED_TRACE("random rotation " + std::to_string(trial));
        const Quat q = rng.rotation();
        const glm::dmat3 a = rotated(q, diagonal(2.0, 5.0, 2.0));
        const SymmetricEigen3 e = eigenSymmetric(a);
        EXPECT_NEAR(e.values[0], 2.0, 1e-9);
        EXPECT_NEAR(e.values[1], 2.0, 1e-9);
        EXPECT_NEAR(e.values[2], 5.0, 1e-9);
        // The distinct one is the rotation's y column; the repeated pair spans its normal plane.
        const Vec3 axis = glm::mat3_cast(q)[1];
        expectSameAxis(e.vectors[2], axis);
        EXPECT_NEAR(glm::dot(e.vectors[0], axis), 0.0, 1e-9);
        EXPECT_NEAR(glm::dot(e.vectors[1], axis), 0.0, 1e-9);
        expectValidDecomposition(a, e, 5.0);
    }
}

TEST(EigenSymmetric, TripleEigenvalueIsotropicMatrix) {
    const glm::dmat3 a = diagonal(3.0, 3.0, 3.0);
    const SymmetricEigen3 e = eigenSymmetric(a);
    for (double v : e.values) EXPECT_NEAR(v, 3.0, 1e-12);
    expectValidDecomposition(a, e, 3.0);
}

TEST(EigenSymmetric, ZeroMatrix) {
    const glm::dmat3 a(0.0);
    const SymmetricEigen3 e = eigenSymmetric(a);
    for (double v : e.values) EXPECT_EQ(v, 0.0);
    expectValidDecomposition(a, e);
}

// Scatter matrices of millimetre spreads: the smallest eigenvalue (a plane's thickness) must be
// resolved relative to the largest, not lost to an absolute threshold.
TEST(EigenSymmetric, MillimetreScaleSpreadKeepsItsSmallestValue) {
    Rng rng(99);
    for (int trial = 0; trial < 50; ++trial) {
        SCOPED_TRACE("random rotation " + std::to_string(trial));
        const Quat q = rng.rotation();
        const glm::dmat3 a = rotated(q, diagonal(1e-6, 2.5e-10, 4e-6));
        const SymmetricEigen3 e = eigenSymmetric(a);
        EXPECT_NEAR(e.values[0], 2.5e-10, 1e-9 * 4e-6);
        EXPECT_NEAR(e.values[1], 1e-6, 1e-9 * 4e-6);
        EXPECT_NEAR(e.values[2], 4e-6, 1e-9 * 4e-6);
        expectSameAxis(e.vectors[0], glm::mat3_cast(q)[1]);
        expectValidDecomposition(a, e, 4e-6);
    }
}

TEST(EigenSymmetric, NearlyRepeatedEigenvaluesStillSatisfyAvEqualsLambdaV) {
    Rng rng(3);
    for (int trial = 0; trial < 50; ++trial) {
        SCOPED_TRACE("random rotation " + std::to_string(trial));
        const glm::dmat3 a = rotated(rng.rotation(), diagonal(1.0, 1.0 + 1e-8, 2.0));
        const SymmetricEigen3 e = eigenSymmetric(a);
        EXPECT_NEAR(e.values[0], 1.0, 1e-9);
        EXPECT_NEAR(e.values[1], 1.0 + 1e-8, 1e-9);
        EXPECT_NEAR(e.values[2], 2.0, 1e-9);
        expectValidDecomposition(a, e, 2.0);
    }
}

Vec4 multiply(const Mat4& a, const Vec4& x) {
    Vec4 b{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) b[r] += a[r][c] * x[c];
    return b;
}

TEST(Solve4, KnownSystemGivesItsSolution) {
    const Mat4 a{{{4, 1, 0, 2}, {1, 5, 1, 0}, {0, 1, 6, 1}, {2, 0, 1, 7}}};
    const Vec4 b{3, -6, 16.5, 8.5};  // a * (1, -2, 3, 0.5), by hand
    Vec4 x{};
    ASSERT_TRUE(solve4(a, b, x));
    EXPECT_NEAR(x[0], 1.0, 1e-12);
    EXPECT_NEAR(x[1], -2.0, 1e-12);
    EXPECT_NEAR(x[2], 3.0, 1e-12);
    EXPECT_NEAR(x[3], 0.5, 1e-12);
}

TEST(Solve4, ZeroDiagonalNeedsPivoting) {
    const Mat4 a{{{0, 2, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 3}, {0, 0, 4, 0}}};
    const Vec4 b{4, 1, 12, 12};  // a * (1, 2, 3, 4)
    Vec4 x{};
    ASSERT_TRUE(solve4(a, b, x));
    EXPECT_NEAR(x[0], 1.0, 1e-12);
    EXPECT_NEAR(x[1], 2.0, 1e-12);
    EXPECT_NEAR(x[2], 3.0, 1e-12);
    EXPECT_NEAR(x[3], 4.0, 1e-12);
}

TEST(Solve4, RandomWellConditionedSystemsSolveToRoundoff) {
    Rng rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        SCOPED_TRACE("random system " + std::to_string(trial));
        Mat4 a{};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) a[r][c] = rng.uniform(-1, 1) + (r == c ? 4.0 : 0.0);
        const Vec4 truth{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
        Vec4 x{};
        ASSERT_TRUE(solve4(a, multiply(a, truth), x));
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(x[i], truth[i], 1e-11);
    }
}

// The threshold is relative to the largest entry: a tiny but regular matrix is solved.
TEST(Solve4, TinyScaleRegularMatrixIsNotSingular) {
    Mat4 a{};
    for (int i = 0; i < 4; ++i) a[i][i] = 1e-200 * (i + 1);
    const Vec4 b{1e-200, 2e-200, 3e-200, 4e-200};
    Vec4 x{};
    ASSERT_TRUE(solve4(a, b, x));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(x[i], 1.0, 1e-12);
}

TEST(Solve4, SingularMatricesReturnFalse) {
    Vec4 x{};
    const Vec4 b{1, 2, 3, 4};
    EXPECT_FALSE(solve4(Mat4{}, b, x)) << "zero matrix";
    EXPECT_FALSE(solve4(Mat4{{{1, 2, 3, 4}, {5, 6, 7, 8}, {1, 2, 3, 4}, {0, 1, 0, 1}}}, b, x)) << "repeated row";
    EXPECT_FALSE(solve4(Mat4{{{1, 2, 3, 4}, {5, 6, 7, 9}, {6, 8, 10, 13}, {0, 1, 0, 1}}}, b, x))
        << "row 3 = row 1 + row 2";
    EXPECT_FALSE(solve4(Mat4{{{1, 0, 3, 4}, {5, 0, 7, 8}, {2, 0, 1, 4}, {0, 0, 0, 1}}}, b, x)) << "zero column";
    // Rank 3 with inexact decimals: the last pivot is roundoff, far below 1e-14 of the largest.
    EXPECT_FALSE(solve4(Mat4{{{0.1, 0.2, 0.3, 0.7}, {0.3, 0.1, 0.7, 0.9}, {0.4, 0.3, 1.0, 1.6}, {0.2, 0.5, 0.1, 0.3}}},
                        b, x))
        << "row 3 = row 1 + row 2, decimals";
    const double nan = std::nan("");
    EXPECT_FALSE(solve4(Mat4{{{nan, nan, nan, nan}, {nan, nan, nan, nan}, {nan, nan, nan, nan}, {nan, nan, nan, nan}}},
                        b, x))
        << "all NaN";
}

TEST(Invert4, DiagonalInverse) {
    const Mat4 a{{{2, 0, 0, 0}, {0, 4, 0, 0}, {0, 0, 5, 0}, {0, 0, 0, 10}}};
    Mat4 inv{};
    ASSERT_TRUE(invert4(a, inv));
    const double expected[4] = {0.5, 0.25, 0.2, 0.1};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(inv[r][c], r == c ? expected[r] : 0.0, 1e-15);
}

TEST(Invert4, SymmetricPositiveDefiniteTimesInverseIsIdentity) {
    Rng rng(5);
    for (int trial = 0; trial < 100; ++trial) {
        SCOPED_TRACE("random M^T M + I " + std::to_string(trial));
        Mat4 m{};
        for (auto& row : m)
            for (double& v : row) v = rng.uniform(-2, 2);
        Mat4 a{};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                for (int k = 0; k < 4; ++k) a[r][c] += m[k][r] * m[k][c];
                if (r == c) a[r][c] += 1.0;
            }
        Mat4 inv{};
        ASSERT_TRUE(invert4(a, inv));
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                double product = 0;
                for (int k = 0; k < 4; ++k) product += a[r][k] * inv[k][c];
                EXPECT_NEAR(product, r == c ? 1.0 : 0.0, 1e-12);
                EXPECT_NEAR(inv[r][c], inv[c][r], 1e-12) << "inverse of a symmetric matrix is symmetric";
            }
    }
}

TEST(Invert4, SingularMatrixReturnsFalse) {
    Mat4 inv{};
    EXPECT_FALSE(invert4(Mat4{}, inv)) << "zero matrix";
    // J^T J of a sphere fit whose points all sit at one spot: rank 1.
    Mat4 rankOne{};
    const double row[4] = {-0.6, -0.8, 0.0, -1.0};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) rankOne[r][c] = 10 * row[r] * row[c];
    EXPECT_FALSE(invert4(rankOne, inv)) << "rank one";
}

}  // namespace
}  // namespace fa
