#include "exercise_props.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fa::render {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// One quad (a, b, c, d around it) as two triangles wound counter-clockwise seen from the side
// its normals point to (the culled pipelines draw front faces only).
void appendQuad(std::vector<SceneVertex>& out, const Vec3 (&p)[4], const Vec3 (&n)[4], const glm::vec4& colour) {
    for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        const Vec3 face = glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]);
        if (glm::length(face) < 1e-12) continue;  // a pole's degenerate half
        const bool flip = glm::dot(face, n[tri[0]] + n[tri[1]] + n[tri[2]]) < 0;
        for (int k : {tri[0], flip ? tri[2] : tri[1], flip ? tri[1] : tri[2]})
            out.push_back({glm::vec3(p[k]), glm::vec3(n[k]), colour});
    }
}

}  // namespace

void appendColouredSphere(std::vector<SceneVertex>& out, const ColouredSphere& s) {
    if (!(s.radius > 0) || !std::isfinite(s.radius) || !finite(s.centre))
        throw std::invalid_argument("a sphere of radius " + std::to_string(s.radius) +
                                    " (a sphere needs a finite centre and a radius over 0)");
    auto direction = [](int ring, int segment) {
        const double theta = std::numbers::pi * ring / kPropSphereRings, phi = 2 * std::numbers::pi * segment / kPropSphereSegments;
        return Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    };
    const glm::vec4 colour(s.colour, 1.0f);
    for (int i = 0; i < kPropSphereRings; ++i)
        for (int j = 0; j < kPropSphereSegments; ++j) {
            const Vec3 n[4] = {direction(i, j), direction(i + 1, j), direction(i + 1, j + 1), direction(i, j + 1)};
            const Vec3 p[4] = {s.centre + s.radius * n[0], s.centre + s.radius * n[1], s.centre + s.radius * n[2],
                               s.centre + s.radius * n[3]};
            appendQuad(out, p, n, colour);
        }
}

void appendRing(std::vector<SceneVertex>& out, const Ring& r) {
    if (!(r.radius > 0) || !(r.tube > 0) || !(r.tube < r.radius) || !std::isfinite(r.radius) || !finite(r.centre))
        throw std::invalid_argument("a ring of radius " + std::to_string(r.radius) + " and tube " + std::to_string(r.tube) +
                                    " (a ring needs a finite centre and 0 < tube < radius)");
    // The point at (around, tube angle) and its normal: out from the tube's own centre line.
    auto normal = [](int i, int k) {
        const double a = 2 * std::numbers::pi * i / kRingSegments, b = 2 * std::numbers::pi * k / kRingTubeSegments;
        const Vec3 out(std::cos(a), 0, std::sin(a));
        return std::cos(b) * out + std::sin(b) * Vec3(0, 1, 0);
    };
    auto point = [&](int i, int k) {
        const double a = 2 * std::numbers::pi * i / kRingSegments;
        return r.centre + r.radius * Vec3(std::cos(a), 0, std::sin(a)) + r.tube * normal(i, k);
    };
    const glm::vec4 colour(r.colour, 1.0f);
    for (int i = 0; i < kRingSegments; ++i)
        for (int k = 0; k < kRingTubeSegments; ++k) {
            const Vec3 n[4] = {normal(i, k), normal(i + 1, k), normal(i + 1, k + 1), normal(i, k + 1)};
            const Vec3 p[4] = {point(i, k), point(i + 1, k), point(i + 1, k + 1), point(i, k + 1)};
            appendQuad(out, p, n, colour);
        }
}

}  // namespace fa::render
