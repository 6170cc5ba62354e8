#pragma once
// A coarser copy of the avatar's mesh for views where it is small on screen: the top-view
// screen (259x259 pixels in the desktop window for 2.8 m of floor) shows the 26 000 triangles
// of SA_male at about a pixel each, and on lavapipe every triangle's vertex shading, setup and
// binning is paid on the processor, small or not.
//
// Vertex clustering (Rossignac & Borrel 1993): the rest pose is cut into cubes of `cellMetres`;
// the vertices in one cube that follow the same joint most (their largest skin weight) become
// one, the original vertex nearest their mean; triangles are kept with their corners moved to
// their clusters' vertices, those that fold to a line or a point dropped. Each vertex the
// coarse mesh keeps is one of the original's, unchanged: its skin weights and joints carry over
// exactly, so it bends as the full mesh does. Clusters never join vertices led by different
// joints, so nothing of a hand is welded to the hip it rests beside in the rest pose, which the
// pose would then stretch apart.
#include <cstdint>

#include "avatar.h"

namespace fa::render {

// The joint a vertex follows most: its largest weight's (the first of equals).
uint16_t leadingJoint(const AvatarVertex& v);

// Throws std::invalid_argument for a cell that is not a finite length over 0, or an index past
// the primitive's vertices.
AvatarPrimitive coarsePrimitive(const AvatarPrimitive& primitive, float cellMetres);

}  // namespace fa::render
