#include "linear_algebra.h"

#include <algorithm>
#include <cmath>

namespace fa {

SymmetricEigen3 eigenSymmetric(const glm::dmat3& m) {
    // a[r][c] row-major copy; glm is column-major, and m is symmetric anyway.
    double a[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a[r][c] = 0.5 * (m[c][r] + m[r][c]);
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= 1e-30 * diag || off == 0.0) break;
        for (int p = 0; p < 2; ++p) {
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0.0) continue;
                // Rotation that zeroes a[p][q] (Golub & Van Loan, symmetric Schur).
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0 ? 1.0 : -1.0) /
                                 (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0);
                const double s = t * c;
                for (int k = 0; k < 3; ++k) {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }

    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int i, int j) { return a[i][i] < a[j][j]; });
    SymmetricEigen3 out;
    for (int i = 0; i < 3; ++i) {
        const int k = order[i];
        out.values[i] = a[k][k];
        out.vectors[i] = glm::normalize(Vec3(v[0][k], v[1][k], v[2][k]));
    }
    return out;
}

bool solve4(Mat4 a, Vec4 b, Vec4& out_x) {
    double largest = 0;
    for (const auto& row : a)
        for (double x : row) largest = std::max(largest, std::abs(x));
    if (!(largest > 0) || !std::isfinite(largest)) return false;

    for (int col = 0; col < 4; ++col) {
        int pivot = col;
        for (int r = col + 1; r < 4; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) <= 1e-14 * largest) return false;
        std::swap(a[col], a[pivot]);
        std::swap(b[col], b[pivot]);
        for (int r = col + 1; r < 4; ++r) {
            const double f = a[r][col] / a[col][col];
            for (int c = col; c < 4; ++c) a[r][c] -= f * a[col][c];
            b[r] -= f * b[col];
        }
    }
    for (int r = 3; r >= 0; --r) {
        double s = b[r];
        for (int c = r + 1; c < 4; ++c) s -= a[r][c] * out_x[c];
        out_x[r] = s / a[r][r];
    }
    return true;
}

bool invert4(const Mat4& a, Mat4& out_inverse) {
    for (int c = 0; c < 4; ++c) {
        Vec4 e{0, 0, 0, 0};
        e[c] = 1;
        Vec4 x{};
        if (!solve4(a, e, x)) return false;
        for (int r = 0; r < 4; ++r) out_inverse[r][c] = x[r];
    }
    return true;
}

}  // namespace fa
