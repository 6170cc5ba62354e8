#pragma once
// Internal to make-avatar: the body's distance field (procedural_body.h) made into a closed,
// skinned triangle mesh. The field is sampled on a 5 mm grid, its zero surface extracted as
// quads (surface nets: one vertex per cell the surface crosses, moved onto the surface), and
// the result simplified by quadric error (Garland & Heckbert 1997) so that the triangles go
// where the shape curves: the face, the hands and the feet keep their detail, the back does not
// need it. Material seams are kept exactly; normals and skin weights come from the field at
// each final vertex.
#include <cstdint>
#include <vector>

#include "procedural_body.h"

namespace fa::procedural {

struct BodyMesh {
    std::vector<Vec3> positions;  // model space
    std::vector<Vec3> normals;    // unit, outward
    std::vector<SkinWeights> weights;
    std::vector<std::uint32_t> triangles;  // three per triangle, counter-clockwise seen from outside
    std::vector<int> triangleMaterial;     // Material, one per triangle
};

struct MeshSettings {
    double cell = 0.005;          // grid spacing for a 1.75 m body (scaled with the stature)
    int targetTriangles = 26000;  // after simplification
};

BodyMesh meshBody(const BodyShape& shape, const MeshSettings& settings = {});

}  // namespace fa::procedural
