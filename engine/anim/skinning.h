#pragma once
// Linear blend skinning of an avatar whose skeleton step 3 resized: each joint's matrix is its
// current model transform, times the stretch of its resized bone along the bone's own axis,
// times the joint's inverse bind matrix. The stretch makes a lengthened forearm's mesh
// lengthen with it rather than slide, so the mesh follows the fitted joints without tearing.
#include <span>
#include <vector>

#include "avatar.h"
#include "skeleton_fit.h"

namespace fa {

// jointModel: each joint's model transform in the pose to draw (the fitted rest pose for a
// T-pose). inverseBind: the avatar's, from its file (the unfitted rest pose).
std::vector<glm::dmat4> skinningPalette(const std::vector<glm::dmat4>& jointModel, const FittedSkeleton& fitted,
                                        const std::vector<glm::dmat4>& inverseBind);

// The per-frame form of skinningPalette(): float, into caller-owned storage, no allocation.
// What does not change from frame to frame (stretch, uniform scale, inverse bind) is
// multiplied once, at construction, so a frame costs one matrix product per joint.
class SkinningPalette {
public:
    SkinningPalette(const FittedSkeleton& fitted, const std::vector<glm::dmat4>& inverseBind);

    // jointModel: jointCount() affine joint transforms (model or stage space, as
    // PoseSolver::solve writes them). out_palette: jointCount() entries, the palette in that
    // same space.
    void run(std::span<const glm::mat4> jointModel, std::span<glm::mat4> out_palette) const;

    size_t jointCount() const { return bindSide_.size(); }

private:
    std::vector<glm::mat4> bindSide_;  // per joint: stretch * uniform scale * inverse bind
    bool affine_ = true;               // every bindSide_ has the last row 0 0 0 1
};

// One vertex through the palette.
Vec3 skinPoint(const std::vector<glm::dmat4>& palette, const AvatarVertex& vertex);

}  // namespace fa
