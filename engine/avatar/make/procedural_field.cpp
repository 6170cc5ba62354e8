// make-avatar's body as a signed distance field: each part of the body a group of primitives
// blended with smooth minima, each group bound to a chain of joints that moves it.
#include "procedural_body.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fa::procedural {
namespace {

constexpr double kFar = 1e9;
// A group this far from a surface point has no share in its weights (exp(-0.1 / sigma) with
// sigma at most 0.015 is nothing) and cannot be the surface there.
constexpr double kFarGroup = 0.1;

// Polynomial smooth minimum: equal to min(a, b) where they differ by more than k, rounding the
// crease between two surfaces over a band of width about k.
double smoothMin(double a, double b, double k) {
    if (k <= 0) return std::min(a, b);
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}
double smoothMax(double a, double b, double k) { return -smoothMin(-a, -b, k); }

double smoothstep(double e0, double e1, double x) {
    if (e1 <= e0) return x < e0 ? 0.0 : 1.0;
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

double boxDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
    const Vec3 d = glm::max(glm::max(lo - p, p - hi), Vec3(0.0));
    return glm::length(d);
}

// The convex hull of two spheres. In the plane of the axis and the point, with y along the axis
// and x away from it, the side is the line tangent to both circles; its outward normal is
// (cos t, sin t) with sin t = (ra - rb) / length. A point whose foot on that line falls between
// the two tangent points is nearest the side, otherwise nearest one of the spheres.
double coneDistance(const Primitive& c, const Vec3& p) {
    const Vec3 axis = c.b - c.a;
    const double length = glm::length(axis);
    const Vec3 q = p - c.a;
    if (length < 1e-9) return glm::length(q) - std::max(c.ra, c.rb);
    const Vec3 u = axis / length;
    const double y = glm::dot(q, u);
    const double x = glm::length(q - y * u);
    const double s = std::clamp((c.ra - c.rb) / length, -0.999, 0.999), cs = std::sqrt(1 - s * s);
    const double along = -(x - c.ra * cs) * s + (y - c.ra * s) * cs;  // from the tangent point at a
    if (along < 0) return std::sqrt(x * x + y * y) - c.ra;
    if (along > cs * length) return std::sqrt(x * x + (y - length) * (y - length)) - c.rb;
    return x * cs + y * s - c.ra;
}

}  // namespace

double Primitive::distance(const Vec3& p) const {
    double d = kFar;
    switch (kind) {
        case Cone: d = coneDistance(*this, p); break;
        case Ellipsoid: {
            // Near the surface this is the distance to within a few per cent: exact enough for
            // a surface of 5 mm cells.
            const Vec3 q = p - a;
            const double k0 = glm::length(q / radii);
            const double k1 = glm::length(q / (radii * radii));
            d = k1 < 1e-12 ? -std::min({radii.x, radii.y, radii.z}) : k0 * (k0 - 1) / k1;
            break;
        }
        case RoundBox: {
            const Vec3 q = glm::abs(p - a) - (radii - Vec3(ra));
            d = glm::length(glm::max(q, Vec3(0.0))) + std::min(std::max({q.x, q.y, q.z}), 0.0) - ra;
            break;
        }
    }
    if (clipNormal != Vec3(0.0)) d = smoothMax(d, clipOffset - glm::dot(clipNormal, p), clipBlend);
    return d;
}

Vec3 Primitive::lo() const {
    if (kind == Cone) return glm::min(a - Vec3(ra), b - Vec3(rb));
    return a - radii;
}

Vec3 Primitive::hi() const {
    if (kind == Cone) return glm::max(a + Vec3(ra), b + Vec3(rb));
    return a + radii;
}

void Chain::add(int joint, const Vec3& start, double band) {
    if (points.size() + 2 > kMaxPoints) throw std::logic_error("Chain: too many bones");
    joints.push_back(joint);
    points.push_back(start);
    bands.push_back(band);
}

void Chain::weights(const Vec3& p, double share, std::vector<double>& out) const {
    // Arc length along the polyline of the point nearest to p.
    double starts[kMaxPoints] = {0};
    const size_t n = points.size();
    for (size_t i = 1; i < n; ++i) starts[i] = starts[i - 1] + glm::distance(points[i - 1], points[i]);
    double best = kFar, t = 0;
    for (size_t i = 0; i + 1 < n; ++i) {
        const Vec3 seg = points[i + 1] - points[i];
        const double len2 = glm::dot(seg, seg);
        const double f = len2 > 0 ? std::clamp(glm::dot(p - points[i], seg) / len2, 0.0, 1.0) : 0.0;
        const double d = glm::distance(p, points[i] + f * seg);
        if (d < best) best = d, t = starts[i] + f * std::sqrt(len2);
    }
    // s_k: how far past bone k's start (smoothly); w_k = s_k - s_(k+1) telescopes to 1.
    double past = 1;
    for (size_t k = 0; k < joints.size(); ++k) {
        const double next =
            k + 1 < joints.size() ? smoothstep(starts[k + 1] - bands[k + 1], starts[k + 1] + bands[k + 1], t) : 0.0;
        out[joints[k]] += share * (past - next);
        past = next;
    }
}

double BodyShape::groupDistance(const Group& g, const Vec3& p) const {
    double d = kFar;
    for (const Primitive& prim : g.primitives) {
        const double e = prim.distance(p);
        if (prim.carve) d = smoothMax(d, -e, prim.blend);
        else d = d >= kFar ? e : smoothMin(d, e, prim.blend);
    }
    if (g.floorCut) d = smoothMax(d, -p.y, 0.004 * layout_.scale);
    return d;
}

double BodyShape::distance(const Vec3& p) const {
    double d = kFar;
    for (const Group& g : groups_) {
        // Primitives lie inside the box, so the box's distance bounds the group's from below:
        // a group that far cannot change the blend.
        if (d < kFar && boxDistance(p, g.lo, g.hi) > d + g.join) continue;
        const double e = groupDistance(g, p);
        d = d >= kFar ? e : smoothMin(d, e, g.join);
    }
    return d;
}

Vec3 BodyShape::gradient(const Vec3& p) const {
    const double h = 2e-4;
    const Vec3 g((distance(p + Vec3(h, 0, 0)) - distance(p - Vec3(h, 0, 0))),
                 (distance(p + Vec3(0, h, 0)) - distance(p - Vec3(0, h, 0))),
                 (distance(p + Vec3(0, 0, h)) - distance(p - Vec3(0, 0, h))));
    const double n = glm::length(g);
    return n > 0 ? g / n : Vec3(0, 1, 0);
}

SkinWeights BodyShape::weightsAt(const Vec3& p) const {
    // Each group's share falls off with how much further the point is from it than from the
    // nearest group, so that across a junction (shoulder, hip, wrist) the weights slide from one
    // part's joints to the other's over about a blend width.
    std::vector<double> d(groups_.size());
    double nearest = kFar;
    for (size_t g = 0; g < groups_.size(); ++g) {
        d[g] = boxDistance(p, groups_[g].lo, groups_[g].hi) > kFarGroup ? kFar : groupDistance(groups_[g], p);
        nearest = std::min(nearest, d[g]);
    }
    std::vector<double> w(joints_.count, 0.0);
    double total = 0;
    std::vector<double> share(groups_.size(), 0.0);
    for (size_t g = 0; g < groups_.size(); ++g) {
        const double excess = (d[g] - nearest) / groups_[g].sigma;
        if (excess < 8) total += share[g] = std::exp(-excess);
    }
    for (size_t g = 0; g < groups_.size(); ++g) {
        if (share[g] == 0) continue;
        const Group& group = groups_[g];
        const double m = share[g] / total;
        if (!group.torso) {
            group.chain.weights(p, m, w);
            continue;
        }
        // The upper chest and the top of the shoulders ride on the clavicles (LeftShoulder,
        // RightShoulder) more the further out they are, so a shrug lifts them.
        const BodyLayout& L = layout_;
        const int s = p.x < 0 ? 0 : 1;
        const double out = std::abs(p.x), halfWidth = 0.5 * L.p.shoulderWidth;
        const double c = 0.85 * smoothstep(0.06 * L.scale, 0.9 * halfWidth, out) *
                         smoothstep(L.shoulderY - 0.13 * L.scale, L.shoulderY - 0.01 * L.scale, p.y);
        group.chain.weights(p, m * (1 - c), w);
        w[joints_.side[s].shoulder] += m * c;
    }

    // The four largest, at least 1% each, summing to 1.
    std::vector<int> order(w.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::partial_sort(order.begin(), order.begin() + 4, order.end(), [&](int a, int b) { return w[a] > w[b]; });
    SkinWeights out;
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
        const double v = w[order[k]];
        if (v >= 0.01 * w[order[0]] && v > 0) {
            out.joint[k] = order[k];
            out.weight[k] = v;
            sum += v;
        } else {
            out.joint[k] = 0;
            out.weight[k] = 0;
        }
    }
    for (double& v : out.weight) v /= sum;
    return out;
}

Material BodyShape::materialAt(const Vec3& p) const {
    const Group* nearestGroup = nullptr;
    double nearest = kFar;
    for (const Group& g : groups_) {
        if (boxDistance(p, g.lo, g.hi) > kFarGroup) continue;
        const double e = groupDistance(g, p);
        if (e < nearest) nearest = e, nearestGroup = &g;
    }
    if (!nearestGroup) return Material::Skin;
    // The primitive whose own surface passes closest: inside one primitive (the cranium around
    // an eye socket) the surface is another's.
    const Primitive* prim = nullptr;
    nearest = kFar;
    for (const Primitive& q : nearestGroup->primitives) {
        if (q.carve) continue;
        const double e = std::abs(q.distance(p));
        if (e < nearest) nearest = e, prim = &q;
    }
    const BodyLayout& L = layout_;
    const double s = L.scale;
    if (!prim) return Material::Skin;
    switch (prim->rule) {
        case MaterialRule::Skin: return Material::Skin;
        case MaterialRule::Dark: return Material::Dark;
        case MaterialRule::TorsoCloth: return p.y > L.navelY - 0.03 * s ? Material::Shirt : Material::Trousers;
        case MaterialRule::Sleeve: {
            const double sleeveEnd = 0.5 * L.p.shoulderWidth + 0.45 * L.p.upperArmLength;
            return std::abs(p.x) < sleeveEnd ? Material::Shirt : Material::Skin;
        }
        case MaterialRule::Eye: {
            const Vec3 toward = glm::normalize(p - prim->a);
            return glm::dot(toward, Vec3(0, 0, -1)) > 0.8 ? Material::Dark : Material::Skin;
        }
        case MaterialRule::LegCloth:
            return p.y > L.side[0].ankle.y + 0.035 * s ? Material::Trousers : Material::Dark;
    }
    return Material::Skin;
}

}  // namespace fa::procedural
