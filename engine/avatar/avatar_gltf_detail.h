#pragma once
// Inside avatar_gltf: the pieces its four files share, and the document the exporter edits
// (avatar_export*.cpp). Not for use elsewhere; the public interface and every convention are in
// avatar_gltf.h.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

// The same configuration in every file that includes tinygltf: our own file access (inside
// the avatar's folder only) and image handling (stb, in avatar_gltf_mesh.cpp), never its
// defaults.
#define TINYGLTF_NO_FS
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include "avatar.h"
#include "error.h"

namespace fa::gltf_detail {

// Every message starts with the file: "avatar.glb: <what>".
[[noreturn]] inline void fail(const std::string& source, const std::string& what) {
    throw InputError(source + ": " + what);
}

// A member of a JSON object (nullptr where absent or `object` is no object), and a top-level
// extension of the file (nullptr where absent) (humanoid_mapping.cpp).
const tinygltf::Value* member(const tinygltf::Value& object, const char* key);
const tinygltf::Value* extension(const tinygltf::Model& model, const char* name);
// Three numbers: VRM 1.0's [x, y, z] or VRM 0.x's {"x": .., "y": .., "z": ..} (absent members
// zero). False where `v` is neither.
bool readVector(const tinygltf::Value& v, glm::dvec3& out);

// "node 12 'mixamorig:Head'": how messages name a node.
std::string describeNode(const tinygltf::Model& model, int node);

// The node graph after its checks: every child index exists, no node has two parents, no
// cycles, every transform finite and non-degenerate.
struct NodeGraph {
    std::vector<int> parent;         // -1 for a root
    std::vector<glm::dmat4> global;  // file space: the node's transform times its ancestors'
};

// The file parsed by tinygltf (avatar_gltf_file.cpp): external files read only from inside
// baseDir (none where it is empty), images kept encoded, Draco and meshopt refused.
tinygltf::Model readModel(const std::string& bytes, const std::string& source, const std::filesystem::path& baseDir,
                          bool binary);

// The node graph, checked (avatar_gltf_file.cpp).
NodeGraph buildGraph(const tinygltf::Model& model, const std::string& source);

// Every node of the scene (the default one, else the first, else every root), parents first.
std::vector<int> sceneNodes(const tinygltf::Model& model, const NodeGraph& graph, const std::string& source);

// Which element and component types an attribute allows (TINYGLTF_TYPE_*,
// TINYGLTF_COMPONENT_TYPE_*).
struct AccessorRule {
    std::vector<int> types;
    std::vector<int> componentTypes;
};
inline const AccessorRule kVec3Rule{
    {TINYGLTF_TYPE_VEC3},
    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
     TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}};
inline const AccessorRule kUvRule{{TINYGLTF_TYPE_VEC2}, kVec3Rule.componentTypes};
inline const AccessorRule kJointsRule{{TINYGLTF_TYPE_VEC4},
                               {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}};
inline const AccessorRule kWeightsRule{
    {TINYGLTF_TYPE_VEC4},
    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}};
inline const AccessorRule kIndexRule{{TINYGLTF_TYPE_SCALAR},
                              {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}};
inline const AccessorRule kMatrixRule{{TINYGLTF_TYPE_MAT4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}};

// The accessor as count x components doubles (integer components normalised where the
// accessor says so), sparse substitution applied; every bound checked, every float finite
// (avatar_gltf_mesh.cpp). InputError "source: what (accessor 3): ..." otherwise.
std::vector<double> readAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule,
                                 const std::string& what, const std::string& source, int* outComponents = nullptr);

// The file as avatar_export.h edits it, beside the Avatar parsed from it.
struct AvatarDocument {
    tinygltf::Model model;
    NodeGraph graph;
    std::vector<int> nodeOfJoint;   // per Skeleton joint: its node
    glm::dmat4 toModel{1.0};        // file (scene) space to the normalised model space: a turn and a shift
};
// parseAvatar(), keeping the document in `out` (nullptr: not kept).
Avatar parseAvatarDocument(const std::string& bytes, const std::string& source, const std::filesystem::path& baseDir,
                           bool binary, AvatarDocument* out);

// What the mesh reader needs of the skeleton.
struct SkeletonNodes {
    std::vector<int> jointOfNode;  // per node: index into Skeleton::joints, -1 if not a joint
    int firstJoint = 0;            // the rigid binding of last resort
};

// The triangles of `meshNodes` posed into the rest pose, still in file space: positions and
// normals by each vertex's weighted skinning matrices, joints as Skeleton::joints indices.
// Images stay undecoded (Image::image holds the file's bytes) until readMaterials.
// Each primitive's first-person use (firstPersonUses below) is set from its node and mesh.
struct FirstPersonUses {
    std::map<int, FirstPersonUse> byMesh;  // VRM 0.x: meshAnnotations[].mesh
    std::map<int, FirstPersonUse> byNode;  // VRM 1.0: meshAnnotations[].node
};
std::vector<AvatarPrimitive> readPrimitives(const tinygltf::Model& model, const NodeGraph& graph,
                                            const SkeletonNodes& skeleton, const std::vector<int>& meshNodes,
                                            const FirstPersonUses& uses, const std::string& source);

// Materials and the base-colour textures they use, into avatar.materials and
// avatar.textures.
void readMaterials(const tinygltf::Model& model, const std::string& source, Avatar& avatar);

// Which node is each humanoid bone (-1 where absent), from VRM 1.0, VRM 0.x or Mixamo names;
// `candidates` are the nodes searched by name (the skeleton's). Throws InputError for a
// malformed VRM extension or an ambiguous name; missing bones are the caller's to report.
std::array<int, kHumanBoneCount> mapHumanoidNodes(const tinygltf::Model& model, const std::vector<int>& candidates,
                                                  const std::string& source);

// A VRM first-person point: `offset` in the frame of `node`.
struct FirstPersonOffset {
    int node = -1;           // -1: the head bone
    glm::dvec3 offset{0.0};  // in the node's frame (file units)
};
// VRM 0.x firstPerson.firstPersonBone + firstPersonBoneOffset, or VRM 1.0
// lookAt.offsetFromHeadBone; nullopt where absent or zero.
std::optional<FirstPersonOffset> firstPersonOffset(const tinygltf::Model& model, const std::string& source);

// VRM's first-person mesh annotations: VRM 0.x firstPerson.meshAnnotations (mesh,
// firstPersonFlag: Auto, Both, ThirdPersonOnly, FirstPersonOnly) or VRM 1.0
// VRMC_vrm.firstPerson.meshAnnotations (node, type: auto, both, thirdPersonOnly,
// firstPersonOnly). Empty for other files. Throws InputError for an annotation that names no
// mesh or node, or a flag VRM does not define.
FirstPersonUses firstPersonUses(const tinygltf::Model& model, const std::string& source);

// VRM 0.x extensions.VRM.secondaryAnimation or VRM 1.0 extensions.VRMC_springBone into the
// model space (spring_bones_gltf.cpp; avatar_gltf.h says what is refused). jointOfNode: per
// node, its Skeleton::joints index or -1. toModel: file space to model space. skeleton: the
// avatar's, in model space, its humanoid bones mapped; jointModel: every joint's rest model
// transform (rigid). Empty for a file without spring bones.
SpringBones readSpringBones(const tinygltf::Model& model, const NodeGraph& graph, const std::vector<int>& jointOfNode,
                            const glm::dmat4& toModel, const Skeleton& skeleton,
                            const std::vector<glm::dmat4>& jointModel, const std::string& source);

}  // namespace fa::gltf_detail
