#pragma once
// An avatar as a glTF 2.0 binary (.glb): what make-avatar writes, and what any glTF viewer,
// engine or the Khronos validator reads.
//
// The avatar's model space (humanoid.h: metres, +Y up, floor at y = 0) is written as glTF's
// scene space unchanged, so the file's avatar FACES -Z with its right hand toward +X, as VRM
// 0.x avatars do (glTF itself has no facing rule; VRM 1.0 and Mixamo's exports face +Z, and
// avatar_gltf.h finds the facing from the arms whichever it is).
//
// The file: one node per skeleton joint, in the skeleton's order (node i is joint i), with its
// rest translation, rotation and scale and its children; one more node, a root of the scene
// without a transform (so that the validator's rules for skinned meshes hold), holding the mesh
// and the skin. The skin lists every joint, its inverse bind matrices are Avatar::inverseBind,
// its skeleton is the root joint. One mesh primitive per avatar primitive: POSITION (with
// min/max), NORMAL, JOINTS_0 (unsigned short), WEIGHTS_0 (float, summing to 1), TEXCOORD_0 where
// the material has a texture, 16- or 32-bit indices. Materials are metal-free
// pbrMetallicRoughness with the base colour factor and texture (PNG). Everything in one buffer,
// each view 4-byte aligned.
#include <string>

#include "avatar.h"

namespace fa {

// The whole .glb file. Throws std::invalid_argument for an avatar that breaks its own
// invariants (a joint index beyond the skeleton, an inverse bind matrix missing).
std::string formatGlb(const Avatar& avatar);

}  // namespace fa
