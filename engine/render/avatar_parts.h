#pragma once
// The avatar's meshes split by body part (head, torso, each arm, each leg), so that a view
// leaves out the parts its camera cannot see: from the eyes, looking at the mirror, most of the
// user's own body is below or beside the picture, and lavapipe would otherwise skin, clip and
// bin all of its triangles for nothing (about a sixth of the desktop session's frame).
//
// A part's bound is conservative under skinning: a skinned vertex is a blend of its rest
// position moved by each of its joints, so it lies in the convex hull of those moved points.
// For every joint that moves a vertex of the part, a sphere holds the rest positions of those
// vertices; moved by the joint's palette matrix (its largest stretch scaling the radius), the
// spheres' hull holds the skinned part. A part is left out only when every one of its spheres
// lies wholly outside one plane of the view's clip volume.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "avatar.h"

namespace fa::render {

struct PartSphere {
    uint32_t joint = 0;
    glm::vec3 centre{0.0f};  // rest pose, the avatar's model space
    float radius = 0.0f;
};

// A run of a primitive's triangles, all of one body part.
struct AvatarPart {
    uint32_t firstIndex = 0, indexCount = 0;  // into the primitive's indices, reordered
    std::vector<PartSphere> spheres;
};

// Each joint's body part: 0 head and neck, 1 torso (hips to upper chest and the shoulders), 2
// the left arm, 3 the right, 4 the left leg, 5 the right; a joint that is no humanoid bone (a
// twist bone, hair) takes its nearest humanoid ancestor's, and the torso's where it has none.
std::vector<int> jointParts(const Skeleton& skeleton);

// Reorders `indices` (triangles into `vertices`) part by part, each triangle in the part of its
// first vertex's leading joint, and returns the parts that have triangles. A joint index beyond
// `parts` counts as the torso's.
std::vector<AvatarPart> splitIntoParts(std::vector<std::uint32_t>& indices, const std::vector<AvatarVertex>& vertices,
                                       const std::vector<int>& parts);

// Whether some of the part may lie inside the clip volume of `viewProjection` (Vulkan's: -w to
// w in x and y, 0 to w in z) once skinned by `palette`; true for a joint the palette lacks.
bool partMayBeSeen(const AvatarPart& part, const std::vector<glm::mat4>& palette, const glm::mat4& viewProjection);

}  // namespace fa::render
