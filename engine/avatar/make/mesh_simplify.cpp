// Quadric error simplification (Garland & Heckbert 1997) with a lazily updated heap.
#include "mesh_simplify.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <cstdint>

namespace fa::procedural {
namespace {

// The symmetric 4x4 matrix sum of w (n.x + d)^2 over planes, as its ten distinct entries.
struct Quadric {
    double a2 = 0, ab = 0, ac = 0, ad = 0, b2 = 0, bc = 0, bd = 0, c2 = 0, cd = 0, d2 = 0;

    void addPlane(const Vec3& n, double d, double w) {
        a2 += w * n.x * n.x, ab += w * n.x * n.y, ac += w * n.x * n.z, ad += w * n.x * d;
        b2 += w * n.y * n.y, bc += w * n.y * n.z, bd += w * n.y * d;
        c2 += w * n.z * n.z, cd += w * n.z * d, d2 += w * d * d;
    }
    Quadric& operator+=(const Quadric& o) {
        a2 += o.a2, ab += o.ab, ac += o.ac, ad += o.ad, b2 += o.b2;
        bc += o.bc, bd += o.bd, c2 += o.c2, cd += o.cd, d2 += o.d2;
        return *this;
    }
    double error(const Vec3& v) const {
        return a2 * v.x * v.x + 2 * ab * v.x * v.y + 2 * ac * v.x * v.z + 2 * ad * v.x + b2 * v.y * v.y +
               2 * bc * v.y * v.z + 2 * bd * v.y + c2 * v.z * v.z + 2 * cd * v.z + d2;
    }
    // The point of least error, when the planes pin one down.
    bool minimum(Vec3& out) const {
        const glm::dmat3 A(a2, ab, ac, ab, b2, bc, ac, bc, c2);
        const double det = glm::determinant(A);
        const double size = a2 + b2 + c2;
        if (std::abs(det) < 1e-9 * size * size * size) return false;
        out = glm::inverse(A) * Vec3(-ad, -bd, -cd);
        return true;
    }
};

// 1 for an equilateral triangle, 0 for a degenerate one.
double quality(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double area2 = glm::length(glm::cross(b - a, c - a));
    const double edges = glm::dot(b - a, b - a) + glm::dot(c - b, c - b) + glm::dot(a - c, a - c);
    return edges > 0 ? 2 * std::sqrt(3.0) * area2 / edges : 0;
}

struct Candidate {
    double cost;
    int keep, drop;
    int keepStamp, dropStamp;
    Vec3 target;
    bool operator>(const Candidate& o) const { return cost > o.cost; }
};

class Simplifier {
public:
    explicit Simplifier(SimplifyMesh& m) : m_(m) {
        const size_t nv = m.positions.size();
        quadric_.resize(nv);
        faces_.resize(nv);
        locked_.assign(nv, 0);
        dead_.assign(nv, 0);
        stamp_.assign(nv, 0);
        faceDead_.assign(m.triangles.size(), 0);
        alive_ = static_cast<int>(m.triangles.size());
        // Every edge once per triangle side, sorted, so that equal edges are neighbours: an edge
        // met other than twice, or between two materials, pins its ends.
        struct Side {
            std::uint64_t key;
            int material;
        };
        std::vector<Side> sides;
        sides.reserve(3 * m.triangles.size());
        for (size_t t = 0; t < m.triangles.size(); ++t) {
            const auto& f = m.triangles[t];
            const Vec3 n = glm::cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]);
            const double area = 0.5 * glm::length(n);
            for (int c = 0; c < 3; ++c) {
                faces_[f[c]].push_back(static_cast<int>(t));
                if (area > 0) quadric_[f[c]].addPlane(n / (2 * area), -glm::dot(n, m.positions[f[0]]) / (2 * area), area);
                sides.push_back({key(f[c], f[(c + 1) % 3]), m.material[t]});
            }
        }
        std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) { return a.key < b.key; });
        for (size_t i = 0; i < sides.size();) {
            size_t j = i;
            bool seam = false;
            while (j < sides.size() && sides[j].key == sides[i].key) seam |= sides[j++].material != sides[i].material;
            const int u = static_cast<int>(sides[i].key >> 32), v = static_cast<int>(sides[i].key & 0xffffffffu);
            if (seam || j - i != 2) locked_[u] = locked_[v] = 1;
            i = j;
        }
        for (size_t i = 0; i < sides.size(); ++i)
            if (i == 0 || sides[i].key != sides[i - 1].key)
                push(static_cast<int>(sides[i].key >> 32), static_cast<int>(sides[i].key & 0xffffffffu));
    }

    void run(int target) {
        while (alive_ > target && !heap_.empty()) {
            const Candidate c = heap_.top();
            heap_.pop();
            if (dead_[c.keep] || dead_[c.drop] || stamp_[c.keep] != c.keepStamp || stamp_[c.drop] != c.dropStamp)
                continue;
            if (!collapsible(c.keep, c.drop, c.target)) continue;
            collapse(c.keep, c.drop, c.target);
        }
        compact();
    }

private:
    static std::uint64_t key(int a, int b) {
        return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    }

    void push(int u, int v) {
        if (locked_[u] && locked_[v]) return;
        if (locked_[u] == 0 && locked_[v] != 0) std::swap(u, v);  // keep the locked one
        const Vec3 pu = m_.positions[u], pv = m_.positions[v];
        Quadric q = quadric_[u];
        q += quadric_[v];
        Vec3 best = pu;
        if (!locked_[u]) {
            // The quadric's minimum when it lies near the edge, else the best of its ends and middle.
            Vec3 opt;
            const double len = glm::distance(pu, pv);
            const Vec3 mid = 0.5 * (pu + pv);
            if (q.minimum(opt) && glm::distance(opt, mid) < len) {
                best = opt;
            } else {
                for (const Vec3& p : {pv, mid})
                    if (q.error(p) < q.error(best)) best = p;
            }
        }
        // A little of the edge's length in the cost, so that flat regions, where every collapse
        // is free, still lose their short edges first and keep even triangles.
        const double len2 = glm::dot(pu - pv, pu - pv);
        const double cost = std::max(q.error(best), 0.0) + 0.005 * len2 * len2;
        heap_.push({cost, u, v, stamp_[u], stamp_[v], best});
    }

    template <class F>
    void forFaces(int v, F&& f) const {
        for (int t : faces_[v])
            if (!faceDead_[t]) f(t);
    }

    bool collapsible(int keep, int drop, const Vec3& target) {
        // The link condition: the edge's two triangles are the only ones the ends share, so the
        // collapse pinches nothing.
        std::vector<int>& ringKeep = ringKeep_;
        std::vector<int>& ringDrop = ringDrop_;
        ringKeep.clear(), ringDrop.clear();
        int shared = 0;
        forFaces(keep, [&](int t) {
            for (int c : m_.triangles[t]) ringKeep.push_back(c);
        });
        forFaces(drop, [&](int t) {
            const auto& f = m_.triangles[t];
            shared += f[0] == keep || f[1] == keep || f[2] == keep;
            for (int c : f) ringDrop.push_back(c);
        });
        if (shared != 2) return false;
        std::sort(ringKeep.begin(), ringKeep.end());
        ringKeep.erase(std::unique(ringKeep.begin(), ringKeep.end()), ringKeep.end());
        std::sort(ringDrop.begin(), ringDrop.end());
        ringDrop.erase(std::unique(ringDrop.begin(), ringDrop.end()), ringDrop.end());
        int common = 0;
        for (int v : ringDrop)
            if (v != keep && v != drop && std::binary_search(ringKeep.begin(), ringKeep.end(), v)) ++common;
        if (common != 2) return false;
        // No triangle that stays may turn over or become a sliver.
        bool ok = true;
        auto check = [&](int moved, int other) {
            forFaces(moved, [&](int t) {
                const auto& f = m_.triangles[t];
                if (!ok || f[0] == other || f[1] == other || f[2] == other) return;
                Vec3 p[3], q[3];
                for (int c = 0; c < 3; ++c) {
                    p[c] = m_.positions[f[c]];
                    q[c] = f[c] == moved ? target : p[c];
                }
                const Vec3 before = glm::cross(p[1] - p[0], p[2] - p[0]);
                const Vec3 after = glm::cross(q[1] - q[0], q[2] - q[0]);
                const double la = glm::length(after), lb = glm::length(before);
                if (la < 1e-14 || glm::dot(before, after) < 0.25 * la * lb) ok = false;
                else if (quality(q[0], q[1], q[2]) < std::min(0.15, quality(p[0], p[1], p[2]))) ok = false;
            });
        };
        check(keep, drop);
        check(drop, keep);
        return ok;
    }

    void collapse(int keep, int drop, const Vec3& target) {
        for (int t : faces_[drop]) {
            if (faceDead_[t]) continue;
            auto& f = m_.triangles[t];
            if (f[0] == keep || f[1] == keep || f[2] == keep) {
                faceDead_[t] = 1;
                --alive_;
            } else {
                for (int& c : f)
                    if (c == drop) c = keep;
                faces_[keep].push_back(t);
            }
        }
        faces_[drop].clear();
        auto& mine = faces_[keep];
        mine.erase(std::remove_if(mine.begin(), mine.end(), [&](int t) { return faceDead_[t] != 0; }), mine.end());
        m_.positions[keep] = target;
        quadric_[keep] += quadric_[drop];
        dead_[drop] = 1;
        ++stamp_[keep];
        std::vector<int>& ring = ringKeep_;
        ring.clear();
        forFaces(keep, [&](int t) {
            for (int c : m_.triangles[t])
                if (c != keep) ring.push_back(c);
        });
        std::sort(ring.begin(), ring.end());
        ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
        for (int v : ring) push(keep, v);
    }

    void compact() {
        std::vector<int> remap(m_.positions.size(), -1);
        std::vector<Vec3> positions;
        std::vector<std::array<int, 3>> triangles;
        std::vector<int> material;
        for (size_t t = 0; t < m_.triangles.size(); ++t) {
            if (faceDead_[t]) continue;
            std::array<int, 3> f = m_.triangles[t];
            for (int& c : f) {
                if (remap[c] < 0) {
                    remap[c] = static_cast<int>(positions.size());
                    positions.push_back(m_.positions[c]);
                }
                c = remap[c];
            }
            triangles.push_back(f);
            material.push_back(m_.material[t]);
        }
        m_.positions = std::move(positions);
        m_.triangles = std::move(triangles);
        m_.material = std::move(material);
    }

    SimplifyMesh& m_;
    std::vector<Quadric> quadric_;
    std::vector<std::vector<int>> faces_;  // triangles around each vertex, dead ones included
    std::vector<char> locked_, dead_, faceDead_;
    std::vector<int> ringKeep_, ringDrop_;  // scratch
    std::vector<int> stamp_;  // bumped when a vertex moves, to retire its queued candidates
    int alive_ = 0;
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> heap_;
};

}  // namespace

void simplifyMesh(SimplifyMesh& mesh, int targetTriangles) {
    Simplifier s(mesh);
    s.run(targetTriangles);
}

}  // namespace fa::procedural
