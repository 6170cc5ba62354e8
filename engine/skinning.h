#pragma once
// Linear blend skinning of an avatar whose skeleton step 3 resized: each joint's matrix is its
// current model transform, times the stretch of its resized bone along the bone's own axis,
// times the joint's inverse bind matrix. The stretch makes a lengthened forearm's mesh
// lengthen with it rather than slide, so the mesh follows the fitted joints without tearing.
#include <vector>

#include "avatar.h"
#include "skeleton_fit.h"

namespace fa {

// jointModel: each joint's model transform in the pose to draw (the fitted rest pose for a
// T-pose). inverseBind: the avatar's, from its file (the unfitted rest pose).
std::vector<glm::dmat4> skinningPalette(const std::vector<glm::dmat4>& jointModel, const FittedSkeleton& fitted,
                                        const std::vector<glm::dmat4>& inverseBind);

// One vertex through the palette.
Vec3 skinPoint(const std::vector<glm::dmat4>& palette, const AvatarVertex& vertex);

}  // namespace fa
