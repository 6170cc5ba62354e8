#pragma once
// The exercises' props (scene.h: ColouredSphere, Ring) as triangles in stage space, opaque,
// for the renderer's room pass. Kept apart from scene_geometry.cpp: they are the app's
// exercises, not the room's furniture.
#include <vector>

#include "scene_geometry.h"

namespace fa::render {

// Latitude-longitude triangles facing out, smooth normals: 12 rings of 24 segments, at most
// 1 728 vertices (a chord of 15 degrees strays 0.9 % of the radius from the sphere: well under
// a pixel for a 9 cm ball seen from 2 m in a 720-pixel picture). Throws std::invalid_argument
// for a radius not over 0 or a centre not finite.
constexpr int kPropSphereRings = 12, kPropSphereSegments = 24;
void appendColouredSphere(std::vector<SceneVertex>& out, const ColouredSphere& sphere);
// A torus about the vertical through the centre: 32 segments around, 8 around the tube, 1 536
// vertices. Throws std::invalid_argument for a tube not inside the radius, or non-finite values.
constexpr int kRingSegments = 32, kRingTubeSegments = 8;
void appendRing(std::vector<SceneVertex>& out, const Ring& ring);
// The most vertices one prop takes (the sphere's).
constexpr size_t kPropVertices = 6 * kPropSphereRings * kPropSphereSegments;

}  // namespace fa::render
