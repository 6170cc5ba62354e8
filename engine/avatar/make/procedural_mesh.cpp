// The body's distance field as a mesh: sample, extract (surface nets), simplify, skin.
#include "procedural_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "mesh_simplify.h"

namespace fa::procedural {
namespace {

// Values of the field at the points of a regular grid.
struct Grid {
    static constexpr int B = 4;  // points per block side
    Vec3 origin{0.0};
    double h = 0;
    int nx = 0, ny = 0, nz = 0;
    std::vector<float> value;
    std::vector<char> farBlock;  // per block of B^3 points: no surface within it
    int bx = 0, by = 0;

    bool far(int i, int j, int k) const { return farBlock[(static_cast<size_t>(k / B) * by + j / B) * bx + i / B]; }

    size_t at(int i, int j, int k) const { return (static_cast<size_t>(k) * ny + j) * nx + i; }
    Vec3 point(int i, int j, int k) const { return origin + h * Vec3(i, j, k); }
};

Grid sampleField(const BodyShape& shape, double h) {
    Grid g;
    g.h = h;
    // A margin of three cells keeps every border point outside the body.
    g.origin = shape.boundsMin() - Vec3(3 * h);
    const Vec3 size = shape.boundsMax() + Vec3(3 * h) - g.origin;
    g.nx = static_cast<int>(std::ceil(size.x / h)) + 1;
    g.ny = static_cast<int>(std::ceil(size.y / h)) + 1;
    g.nz = static_cast<int>(std::ceil(size.z / h)) + 1;
    g.value.assign(static_cast<size_t>(g.nx) * g.ny * g.nz, 0.0f);
    // In blocks of 4^3 points: a block whose centre is further from the surface than the block
    // is wide holds no surface, and only the sign of its points matters. The field grows at most
    // about as fast as the distance (the ellipsoids' approximation a little faster), hence 1.5.
    constexpr int B = Grid::B;
    g.bx = (g.nx + B - 1) / B, g.by = (g.ny + B - 1) / B;
    g.farBlock.assign(static_cast<size_t>(g.bx) * g.by * ((g.nz + B - 1) / B), 0);
    const double reach = 1.5 * 0.5 * (B - 1) * h * std::sqrt(3.0) + h;
    for (int bk = 0; bk < g.nz; bk += B)
        for (int bj = 0; bj < g.ny; bj += B)
            for (int bi = 0; bi < g.nx; bi += B) {
                const int ei = std::min(bi + B, g.nx), ej = std::min(bj + B, g.ny), ek = std::min(bk + B, g.nz);
                const Vec3 centre = 0.5 * (g.point(bi, bj, bk) + g.point(ei - 1, ej - 1, ek - 1));
                const double d = shape.distance(centre);
                const bool far = std::abs(d) > reach;
                g.farBlock[(static_cast<size_t>(bk / B) * g.by + bj / B) * g.bx + bi / B] = far;
                for (int k = bk; k < ek; ++k)
                    for (int j = bj; j < ej; ++j)
                        for (int i = bi; i < ei; ++i)
                            g.value[g.at(i, j, k)] = static_cast<float>(far ? d : shape.distance(g.point(i, j, k)));
            }
    return g;
}

// Newton steps along the field's gradient onto its zero surface.
Vec3 projectOntoSurface(const BodyShape& shape, Vec3 p, double maxStep, int steps) {
    for (int n = 0; n < steps; ++n) {
        const double d = shape.distance(p);
        if (std::abs(d) < 1e-5) break;
        const double e = 1e-4;
        const Vec3 g(shape.distance(p + Vec3(e, 0, 0)) - d, shape.distance(p + Vec3(0, e, 0)) - d,
                     shape.distance(p + Vec3(0, 0, e)) - d);
        const double g2 = glm::dot(g, g) / (e * e);
        if (g2 < 1e-6) break;
        const Vec3 step = -d * (g / e) / g2;
        const double len = glm::length(step);
        p += len > maxStep ? step * (maxStep / len) : step;
    }
    return p;
}

// Surface nets: a vertex in every cell whose corners differ in sign, at the mean of the points
// where the cell's edges cross the surface; a quad across every grid edge that crosses it,
// joining the four cells around that edge, turned so that it faces out (toward the positive
// end). Each quad becomes two triangles across its shorter diagonal.
SimplifyMesh extractSurface(const BodyShape& shape, const Grid& g) {
    SimplifyMesh m;
    std::unordered_map<size_t, int> cellVertex;
    cellVertex.reserve(1 << 18);
    auto inside = [&](int i, int j, int k) { return g.value[g.at(i, j, k)] < 0; };
    static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    static constexpr int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (int k = 0; k + 1 < g.nz; ++k)
        for (int j = 0; j + 1 < g.ny; ++j)
            for (int i = 0; i + 1 < g.nx; ++i) {
                // A cell within one far block has corners of one sign.
                if (i % Grid::B != Grid::B - 1 && j % Grid::B != Grid::B - 1 && k % Grid::B != Grid::B - 1 &&
                    g.far(i, j, k)) {
                    i += Grid::B - 2 - i % Grid::B;
                    continue;
                }
                float v[8];
                int negatives = 0;
                for (int c = 0; c < 8; ++c) {
                    v[c] = g.value[g.at(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2])];
                    negatives += v[c] < 0;
                }
                if (negatives == 0 || negatives == 8) continue;
                Vec3 sum(0.0);
                int crossings = 0;
                for (const auto& e : kEdge) {
                    if ((v[e[0]] < 0) == (v[e[1]] < 0)) continue;
                    const double t = v[e[0]] / (v[e[0]] - v[e[1]]);
                    const Vec3 a(kCorner[e[0]][0], kCorner[e[0]][1], kCorner[e[0]][2]);
                    const Vec3 b(kCorner[e[1]][0], kCorner[e[1]][1], kCorner[e[1]][2]);
                    sum += a + t * (b - a);
                    ++crossings;
                }
                const Vec3 p = g.point(i, j, k) + g.h * sum / double(crossings);
                cellVertex[g.at(i, j, k)] = static_cast<int>(m.positions.size());
                m.positions.push_back(projectOntoSurface(shape, p, 0.5 * g.h, 3));
            }

    auto cell = [&](int i, int j, int k) { return cellVertex.at(g.at(i, j, k)); };
    auto quad = [&](int a, int b, int c, int d, bool flip) {
        if (flip) std::swap(b, d);
        const double ac = glm::distance(m.positions[a], m.positions[c]);
        const double bd = glm::distance(m.positions[b], m.positions[d]);
        if (ac <= bd) m.triangles.insert(m.triangles.end(), {{a, b, c}, {a, c, d}});
        else m.triangles.insert(m.triangles.end(), {{a, b, d}, {b, c, d}});
    };
    for (int k = 1; k + 1 < g.nz; ++k)
        for (int j = 1; j + 1 < g.ny; ++j)
            for (int i = 1; i + 1 < g.nx; ++i) {
                const bool here = inside(i, j, k);
                // Edge toward +x: the cells around it lie at j-1..j, k-1..k; seen from +x the
                // order (j-1,k-1) (j,k-1) (j,k) (j-1,k) turns counter-clockwise.
                if (here != inside(i + 1, j, k))
                    quad(cell(i, j - 1, k - 1), cell(i, j, k - 1), cell(i, j, k), cell(i, j - 1, k), !here);
                if (here != inside(i, j + 1, k))
                    quad(cell(i - 1, j, k - 1), cell(i - 1, j, k), cell(i, j, k), cell(i, j, k - 1), !here);
                if (here != inside(i, j, k + 1))
                    quad(cell(i - 1, j - 1, k), cell(i, j - 1, k), cell(i, j, k), cell(i - 1, j, k), !here);
            }
    return m;
}

// A triangle whose three edge neighbours all have another material takes theirs: single
// triangles stranded across a seam by the grid's staircase.
void smoothMaterials(const SimplifyMesh& m, std::vector<int>& material) {
    std::unordered_map<std::uint64_t, std::array<int, 2>> edgeFaces;
    edgeFaces.reserve(m.triangles.size() * 2);
    auto key = [](int a, int b) {
        return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    };
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int e = 0; e < 3; ++e) {
            auto [it, fresh] = edgeFaces.try_emplace(key(m.triangles[t][e], m.triangles[t][(e + 1) % 3]),
                                                     std::array<int, 2>{static_cast<int>(t), -1});
            if (!fresh) it->second[1] = static_cast<int>(t);
        }
    for (int pass = 0; pass < 2; ++pass)
        for (size_t t = 0; t < m.triangles.size(); ++t) {
            int other[3], n = 0;
            for (int e = 0; e < 3; ++e) {
                const auto& f = edgeFaces.at(key(m.triangles[t][e], m.triangles[t][(e + 1) % 3]));
                const int neighbour = f[0] == static_cast<int>(t) ? f[1] : f[0];
                if (neighbour >= 0) other[n++] = material[neighbour];
            }
            if (n == 3 && other[0] == other[1] && other[1] == other[2] && other[0] != material[t])
                material[t] = other[0];
        }
}

}  // namespace

BodyMesh meshBody(const BodyShape& shape, const MeshSettings& settings) {
    const double scale = shape.layout().scale;
    const Grid grid = sampleField(shape, settings.cell * scale);
    SimplifyMesh m = extractSurface(shape, grid);

    m.material.resize(m.triangles.size());
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& tri = m.triangles[t];
        const Vec3 centre = (m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0;
        m.material[t] = static_cast<int>(shape.materialAt(centre));
    }
    smoothMaterials(m, m.material);
    simplifyMesh(m, settings.targetTriangles);

    BodyMesh out;
    out.positions = m.positions;
    for (const Vec3& p : out.positions) {
        out.normals.push_back(shape.gradient(p));
        out.weights.push_back(shape.weightsAt(p));
    }
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        for (int c = 0; c < 3; ++c) out.triangles.push_back(static_cast<std::uint32_t>(m.triangles[t][c]));
        out.triangleMaterial.push_back(m.material[t]);
    }
    return out;
}

}  // namespace fa::procedural
