#pragma once
// Avatars from glTF 2.0 files (.gltf, .glb and .vrm, which is glTF binary with the VRM
// extension), brought into humanoid.h's model space so that every avatar, whatever made it,
// arrives the same way: metres, +Y up, facing -Z with its right toward +X, the floor under the
// soles at y = 0, the hips joint at x = z = 0, rest pose as the file's nodes rest.
//
// What is read
//   - Skinned meshes: POSITION, NORMAL (smooth normals computed per indexed vertex, area
//     weighted, where the file has none), TEXCOORD_0, JOINTS_0 and WEIGHTS_0 (normalised to
//     sum 1; JOINTS_1/WEIGHTS_1 are ignored), indices (generated for non-indexed primitives).
//     Triangle lists, strips and fans become triangle lists; points and lines are skipped;
//     morph targets are ignored. A vertex with no weight is bound rigidly to its mesh node's
//     nearest joint (the node itself or its nearest ancestor in the skeleton, else the first
//     skeleton joint) and placed by that node's transform.
//   - Unskinned meshes on a node at or below a skeleton joint (glasses, a hat, a head mesh on
//     the head joint) are bound rigidly to that joint; unskinned meshes elsewhere (props, a
//     floor) are skipped.
//   - Materials: the name, baseColorFactor and baseColorTexture, decoded from PNG or JPEG to
//     RGBA8. Images in other formats (WebP, KTX2 through extensions) stay undecoded and the
//     material falls back to its factor; a PNG or JPEG that does not decode is an error.
//   - The skeleton: every joint of every skin a mesh of the scene uses (the first skin where
//     none is used) plus all their ancestors, so the scene's root nodes above the rig
//     (Mixamo's "Armature" with its 0.01 scale) are joints too; parents come first.
//
// The humanoid mapping (which joint is which HumanBone), first found wins:
//   1. VRM 1.0: extensions.VRMC_vrm.humanoid.humanBones, {"hips": {"node": 3}, ...}.
//   2. VRM 0.x: extensions.VRM.humanoid.humanBones, [{"bone": "hips", "node": 3}, ...].
//   3. Node names, Mixamo style, with an optional prefix up to ':' (mixamorig:, mixamorig1:):
//      Hips, Spine, Spine1 (chest), Spine2 (upperChest), Neck, Head, LeftEye, LeftShoulder,
//      LeftArm, LeftForeArm, LeftHand, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase and the
//      Right twins.
//   Bones VRM names that humanoid.h does not (fingers, jaw) are ignored. A bone on a node
//   outside the skeleton is an error, and so is a missing required bone (isRequiredBone):
//   "avatar.glb: not a humanoid the paper can fit: missing leftLowerArm, rightLowerArm".
//
// Normalisation into model space
//   - Scale: the file's units are taken as metres after every node transform above the mesh
//     and the rig (Mixamo's 0.01 root scale included); nothing is rescaled. An avatar whose
//     height (highest minus lowest vertex) is outside 0.3 m to 4 m is refused as an absurd
//     scale, which catches centimetre files that lost their root scale.
//   - Facing: from geometry, since files disagree (VRM 0.x faces -Z; VRM 1.0, Mixamo and most
//     glTF face +Z). The avatar's right is rightUpperArm minus leftUpperArm, or rightUpperLeg
//     minus leftUpperLeg where the arms are level in depth; the avatar is turned about +Y
//     until that points exactly along +X. +Y is taken as up, as glTF requires.
//   - Floor and centre: translated so the lowest vertex of the rest-pose mesh is at y = 0 and
//     the hips joint at x = z = 0.
//   - The mesh is posed into the file's rest pose (each vertex by its weighted joint global
//     transform times inverse bind matrix: the bind pose where, as in VRM and Mixamo, the
//     nodes rest in it), then moved by the normalising turn and shift.
//   - Joint frames are rigid: each joint keeps its rest-pose position and orientation in the
//     new space, and its scale (a 0.01 root, an exporter's 100) is applied to the positions
//     below it and dropped from the frames, so every SkeletonJoint::scale is 1 and every
//     translation is in metres. Avatar::inverseBind[j] is the inverse of joint j's model
//     transform, so joint * inverseBind is identity at rest: the skinning matrices the
//     renderer builds are the file's, less the scale that cancels in them.
//
// Eye height h(J_eye) (Skeleton::eyeHeight, eyeHeightSource), first found wins:
//   1. "eye bones": the mean height of the leftEye and rightEye joints present.
//   2. "VRM first-person offset": VRM 0.x firstPerson.firstPersonBone (the head where unset)
//      plus firstPersonBoneOffset, or VRM 1.0 lookAt.offsetFromHeadBone from the head, taken
//      in the bone's frame as UniVRM applies it. A zero offset counts as absent.
//   3. "head estimate": the head joint plus kEyeFractionOfHead of the way from it to the top
//      of the head: the highest vertex skinned mostly (weight over 0.5) to the head joint
//      or a joint below it (eyes, jaw, hair). Why 0.45: in adults the crown-to-chin height
//      is about 23 cm and the eyes sit at its middle, 11.5 cm under the crown; rigs put the
//      head joint at the top of the neck, level with the angle of the jaw, 20 to 21 cm under
//      the crown, so the eyes lie (20.5 - 11.5) / 20.5 = 0.44 of the way up from the joint,
//      rounded to 0.45. Hair above the crown (1 to 3 cm) raises the measured top, and with it
//      the estimate by 0.5 to 1.5 cm; eye bones or a VRM offset, where a file has them, are
//      always preferred. (cryptovoxels.vrm: head joint 1.250 m, top of its hair 1.490 m, eyes
//      estimated at 1.358 m, 0.91 of its height.)
//   An eye height outside hips joint to top of the mesh is refused.
//
// Bad input is an InputError naming the file and the fault, never a crash: not glTF,
// truncated or malformed JSON (tinygltf's text), JSON nested deeper than 64 levels, missing
// buffers, external files outside the file's folder (data: URIs are fine where they decode),
// no skin, Draco or meshopt compression, an absurd scale, a head not above the hips (a Z-up
// file), toes pointing backwards (a mirrored rig), a required bone of zero length (its joint
// within 1 mm of the joint of the required bone above it), NaN or infinity in any transform,
// accessor or matrix, joint indices beyond the skin, indices beyond the vertices, reads
// beyond a buffer, cyclic or multiply-parented node graphs. Memory is bounded: at most 2^23
// vertices, 2^20 elements in an accessor without a buffer view, 1 GiB of decoded textures.
#include <filesystem>
#include <string>

#include "avatar.h"

namespace fa {

// See the top of this file: 0.45 of the way from the head joint to the top of the head.
constexpr double kEyeFractionOfHead = 0.45;

// Reads a .gltf (JSON, external files resolved in its folder), .glb or .vrm (glTF binary).
// Avatar::name is the path. InputError "avatar.glb: ..." for any fault, including an
// unreadable file or another extension.
Avatar loadAvatar(const std::filesystem::path& file);

// The same from bytes in memory (tests, the fuzzer). `binary`: glTF binary (.glb, .vrm) or
// JSON (.gltf). External URIs are read only from inside `baseDir` (after resolving `..` and
// links); an empty baseDir refuses every external file. Messages start with sourceName.
Avatar parseAvatar(const std::string& bytes, const std::string& sourceName, const std::filesystem::path& baseDir,
                   bool binary);

}  // namespace fa
