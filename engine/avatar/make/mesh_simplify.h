#pragma once
// Mesh simplification by quadric error metrics (Garland & Heckbert, "Surface Simplification
// Using Quadric Error Metrics", 1997): each vertex carries the sum of the squared distances to
// the planes of the triangles it began in; the edge whose collapse adds the least error goes
// first. Internal to make-avatar (procedural_mesh.h).
#include <array>
#include <vector>

#include "pose.h"

namespace fa::procedural {

struct SimplifyMesh {
    std::vector<Vec3> positions;
    std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
    std::vector<int> material;                  // one per triangle
};

// Collapses edges, cheapest first, until at most targetTriangles remain or no collapse is left
// that keeps the mesh sound: no triangle turns over or folds to a sliver, no edge comes to join
// more than two triangles, and a vertex where materials meet, or on an edge that already joins
// more than two triangles, stays where it is. Removes what was collapsed.
void simplifyMesh(SimplifyMesh& mesh, int targetTriangles);

}  // namespace fa::procedural
