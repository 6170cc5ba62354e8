#pragma once
// The avatar's triangles by the views that show them, as VRM's first person defines it
// (avatar.h's FirstPersonUse): the eye views leave out what is for the third person only, the
// reflection, the top view and the spectator what is for the first person only. Done once, when
// the renderer is given the avatar, not per frame.
//
// Auto (VRM's, and every glTF or Mixamo avatar without an annotation): a triangle is the
// head's, for the third person only, where any of its vertices has at least kHeadWeight of its
// skinning weight on the first-person joint (VRM 0.x's firstPersonBone, else the head) or the
// joints below it (hair, ears, a hat). The head's inside then never fills the eyes' picture,
// whatever its material's sides, while the neck below stays.
#include <cstdint>
#include <vector>

#include "avatar.h"

namespace fa::render {

constexpr float kHeadWeight = 0.5f;

// Per skeleton joint: whether it is the first-person joint or below it.
std::vector<bool> firstPersonHeadJoints(const Avatar& avatar);

// A primitive's triangles (index triples into `vertices`) split three ways, each in its order.
struct FirstPersonSplit {
    std::vector<std::uint32_t> both, thirdPersonOnly, firstPersonOnly;
};
FirstPersonSplit splitForFirstPerson(FirstPersonUse use, const std::vector<AvatarVertex>& vertices,
                                     const std::vector<std::uint32_t>& indices, const std::vector<bool>& headJoints);

}  // namespace fa::render
