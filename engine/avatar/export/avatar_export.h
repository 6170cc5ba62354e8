#pragma once
// Step 3's fitted avatar written as a file other programs load (issue 19, `export`): the source
// file's own glTF document edited, not the loader's reduced Avatar, so that everything the
// loader drops (morph targets, emissive maps, VRM expressions, extensions) arrives as it was.
//
// What changes, in the file's own scene space (avatar_gltf.h's toModel, a turn about +Y and a
// shift, taken back):
//   - Joint nodes: each node a skin lists gets the translation that puts it where the fitted
//     skeleton has it (FittedSkeleton::skeleton, model space, taken back to file space). Rotation
//     and scale stay, as step 3 keeps them; other nodes keep their local transform: those below
//     a joint move with it, and the skeleton's roots above the skins' joints (an "Armature" node)
//     stay where they were, which importers that read the inverse bind matrices in the armature
//     root's space (Blender's) need. A node given by `matrix` keeps its matrix with the
//     translation column replaced.
//   - Skinned meshes (every mesh node of the scene with a skin the skeleton uses): POSITION,
//     NORMAL and TANGENT are baked by linear blend skinning from the file's rest pose to the
//     fitted one with the app's own palette (skinning.h: the fitted joint, the bone's stretch along
//     itself, the uniform scale, the old inverse bind, and the file's own skinning matrix, so a file
//     whose nodes do not rest in the bind pose is baked from where it is drawn). JOINTS_1/WEIGHTS_1
//     count as well. The baked vertices are stored in scene space and each used skin's inverse
//     bind matrices become the inverse of its joints' new world matrices: at rest every skinning
//     matrix is the identity. New accessors and buffer views are appended; the old ones stay in
//     the buffer unused (the validator's UNUSED_OBJECT, an info).
//   - Morph targets of baked primitives: each POSITION delta is taken through the same blended
//     linear map A as its vertex (so a smile grows with the uniform scale and stretches with a
//     stretched bone); NORMAL and TANGENT deltas are the change of the baked direction,
//     normalize(A^-T (n + dn)) - normalize(A^-T n) and likewise with A for tangents. At the
//     fitted rest pose A has no rotation of its own (step 3 keeps rest rotations), so this
//     is the "rotate with the skinning" rule where a file rests off its bind pose.
//   - VRM parts that are lengths in a bone's frame are scaled by the uniform scale, as the app's
//     spring bones are (spring_bone_job.cpp), not by the per-bone stretch: VRM 0.x
//     firstPerson.firstPersonBoneOffset, secondaryAnimation boneGroups[].hitRadius and
//     colliderGroups[].colliders[].offset/radius; VRM 1.0 lookAt.offsetFromHeadBone,
//     VRMC_springBone colliders[].shape.sphere/capsule offset, radius and tail, and
//     springs[].joints[].hitRadius. They hang on nodes, so they move with the fitted bones.
//   - `extras.fittedAvatars` on the default scene (the asset where the file has no scene): the
//     caller's JSON (app/README.md, "export", documents what the app puts there).
// Everything else is carried as the source JSON had it, byte for byte where JSON allows
// (numbers are re-printed by nlohmann's shortest round-trip form): materials, textures,
// samplers, images, animations, cameras, VRM meta, humanoid, expressions and unknown
// extensions. Buffers are merged into the one GLB buffer (a .gltf's external .bin files and
// images are embedded; image bytes are copied unchanged).
//
// Not moved: animations' keyframes (they keep the source's proportions), unskinned meshes below
// a joint (they move rigidly with it, without the stretch the app gives them), meshes outside
// the scene.
#include <filesystem>
#include <string>

#include "avatar_source_bytes.h"
#include "skeleton_fit.h"

namespace fa {

enum class AvatarFormat { Gltf, Vrm0, Vrm1 };
const char* avatarFormatName(AvatarFormat format);       // "glTF", "VRM 0.x", "VRM 1.0"
const char* avatarFormatExtension(AvatarFormat format);  // ".glb" or ".vrm"

struct ExportedAvatar {
    std::string glb;               // the whole .glb / .vrm file
    AvatarFormat format = AvatarFormat::Gltf;
    size_t movedJoints = 0;        // joint nodes given a new translation
    size_t bakedVertices = 0;      // vertices of skinned primitives, deformed
    size_t bakedMorphTargets = 0;  // morph targets of those primitives, deformed
};

// The source's format, and InputError "NAME: VRM 1.0 meta.modification is "prohibited"..." when
// its licence prohibits modification: VRM 1.0 meta.modification "prohibited" (the spec's default
// where it is absent); VRM 0.x meta.licenseName CC_BY_ND or CC_BY_NC_ND (no derivatives), or
// "Other" with an otherLicenseUrl / otherPermissionUrl saying modification=disallow (VRoid
// Hub's licence links). VRM 0.x "Redistribution_Prohibited" forbids sharing, not changing, and
// is allowed: the export is written for the user's own use.
AvatarFormat checkExportable(const AvatarSourceBytes& source);

// The source with `fitted` (fitSkeleton of this same source's skeleton) as its rest pose.
// extrasJson: a JSON object for extras.fittedAvatars. InputError for a source the loader
// refuses, a refused licence, a mesh skinned by two skins; std::invalid_argument for a fitted
// skeleton not made from this source.
ExportedAvatar exportFittedAvatar(const AvatarSourceBytes& source, const FittedSkeleton& fitted,
                                  const std::string& extrasJson);

}  // namespace fa

namespace fa {

// The JSON object the app puts in extras.fittedAvatars (app/README.md, "export", documents
// every key): the measurements, step 3's chains and uniform scale, C_head, and step 4's
// device-to-joint offsets where the profile has them (offsets: nullptr where it has none).
// exportFittedAvatar adds "humanoid_nodes", each humanoid bone's node index in the file.
std::string exportExtrasJson(const Profile& profile, const FittedSkeleton& fitted, const std::string& avatarName,
                             ScalingMethod method, const TrackerOffsets* offsets, const std::string& walkinMode);

}  // namespace fa
