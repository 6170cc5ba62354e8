#include "plane_fit.h"

#include <cmath>
#include <string>

#include "error.h"
#include "linear_algebra.h"

namespace fa {

Plane fitPlane(std::span<const Vec3> points) {
    if (points.size() < 3)
        throw InputError("plane fit needs at least 3 points, got " + std::to_string(points.size()));
    for (size_t i = 0; i < points.size(); ++i)
        if (!isFinite(points[i]))
            throw InputError("plane fit: point " + std::to_string(i) + " is not finite");

    const Scatter s = scatterOf(points);
    const SymmetricEigen3 e = eigenSymmetric(s.matrix);
    // Collinear or identical points leave two eigenvalues at (near) zero: the plane could
    // turn freely about the line. 1e-10 m^2 of spread is far below any real body.
    if (e.values[1] <= 1e-10 * std::max(1.0, e.values[2]) || e.values[1] < 1e-10)
        throw InputError("plane fit: the points are identical or collinear, no plane is defined");

    Plane plane;
    plane.normal = e.vectors[0];
    plane.centroid = s.mean;
    plane.d = glm::dot(plane.normal, s.mean);
    plane.rms = std::sqrt(std::max(0.0, e.values[0]) / static_cast<double>(points.size()));
    return plane;
}

Vec3 projectOntoPlane(const Plane& plane, const Vec3& x) {
    return x - (glm::dot(plane.normal, x) - plane.d) * plane.normal;
}

}  // namespace fa
