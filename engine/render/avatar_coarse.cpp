#include "avatar_coarse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace fa::render {
namespace {

struct Cluster {
    glm::dvec3 sum{0.0};
    int count = 0;
    uint32_t chosen = 0;  // the original vertex kept for the cluster
    double chosenDistance = 0;
};

}  // namespace

uint16_t leadingJoint(const AvatarVertex& v) {
    int best = 0;
    for (int k = 1; k < 4; ++k)
        if (v.weights[k] > v.weights[best]) best = k;
    return v.joints[best];
}

AvatarPrimitive coarsePrimitive(const AvatarPrimitive& primitive, float cellMetres) {
    if (!(cellMetres > 0) || !std::isfinite(cellMetres))
        throw std::invalid_argument("coarse mesh: cell " + std::to_string(cellMetres) +
                                    " m is not a finite length over 0");
    const std::vector<AvatarVertex>& in = primitive.vertices;
    // Key, exact: the joint (16 bits) and the cube's three coordinates (16 bits each, +-32768
    // cells: hundreds of metres). A mesh beyond that, or of more than 2^21 clusters (the
    // triangles' keys below), is not made coarser: it is returned as it is.
    bool fits = true;
    auto keyOf = [&](const AvatarVertex& v) {
        uint64_t key = leadingJoint(v);
        for (int a = 0; a < 3; ++a) {
            const double c = std::floor(double(v.position[a]) / cellMetres);
            if (!(std::abs(c) < 32768.0)) fits = false;
            key = key << 16 | (uint64_t(int64_t(fits ? c : 0.0)) & 0xFFFFu);
        }
        return key;
    };
    std::unordered_map<uint64_t, uint32_t> clusterOf;
    std::vector<Cluster> clusters;
    std::vector<uint32_t> vertexCluster(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
        auto [at, added] = clusterOf.try_emplace(keyOf(in[i]), uint32_t(clusters.size()));
        if (added) clusters.emplace_back();
        Cluster& c = clusters[at->second];
        c.sum += glm::dvec3(in[i].position);
        ++c.count;
        vertexCluster[i] = at->second;
    }
    if (!fits || clusters.size() >= (1u << 21)) return primitive;
    std::vector<bool> seen(clusters.size(), false);
    for (size_t i = 0; i < in.size(); ++i) {
        Cluster& c = clusters[vertexCluster[i]];
        const double d = glm::distance(glm::dvec3(in[i].position), c.sum / double(c.count));
        if (!seen[vertexCluster[i]] || d < c.chosenDistance) c.chosen = uint32_t(i), c.chosenDistance = d;
        seen[vertexCluster[i]] = true;
    }

    AvatarPrimitive out;
    out.material = primitive.material;
    std::vector<int64_t> outIndex(clusters.size(), -1);
    std::unordered_set<uint64_t> kept;  // triangles already kept, by their sorted corners
    for (size_t t = 0; t + 2 < primitive.indices.size(); t += 3) {
        std::array<uint32_t, 3> f{};
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = primitive.indices[t + k];
            if (i >= in.size())
                throw std::invalid_argument("coarse mesh: index " + std::to_string(i) + " of " +
                                            std::to_string(in.size()) + " vertices");
            f[k] = vertexCluster[i];
        }
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;  // folded to a line or a point
        std::array<uint32_t, 3> sorted = f;
        std::sort(sorted.begin(), sorted.end());
        const uint64_t id = uint64_t(sorted[0]) << 42 | uint64_t(sorted[1]) << 21 | sorted[2];
        if (!kept.insert(id).second) continue;  // the same three clusters: a second layer
        for (uint32_t c : f) {
            if (outIndex[c] < 0) {
                outIndex[c] = int64_t(out.vertices.size());
                out.vertices.push_back(in[clusters[c].chosen]);
            }
            out.indices.push_back(uint32_t(outIndex[c]));
        }
    }
    return out;
}

}  // namespace fa::render
