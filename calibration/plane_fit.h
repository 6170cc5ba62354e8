#pragma once
// Least-squares plane through points (Algorithm 1, line 2), by the eigenvector of the
// scatter matrix with the smallest eigenvalue: orthogonal distances, so the fit does not
// depend on which way the plane faces (the paper's authors solved z = a·x + b·y + d, which
// breaks for a user facing ±X).
#include <span>

#include "pose.h"

namespace fa {

struct Plane {
    Vec3 normal{0, 0, 1};  // unit; sign is arbitrary until the caller orients it
    double d = 0;          // normal · x = d for points on the plane
    Vec3 centroid{0.0};
    double rms = 0;        // RMS distance of the points to the plane, metres
};

// Throws InputError for fewer than 3 points, non-finite points, or points that do not span a
// plane (all identical or collinear).
Plane fitPlane(std::span<const Vec3> points);

Vec3 projectOntoPlane(const Plane& plane, const Vec3& x);

}  // namespace fa
