// glTF avatars into humanoid.h's model space: the skeleton, the humanoid bones, the
// normalisation and the eye height (avatar_gltf.h describes every convention; reading the
// file and checking its node graph are in avatar_gltf_file.cpp, the meshes in
// avatar_gltf_mesh.cpp, the bone names in humanoid_mapping.cpp).
#include "avatar_gltf.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "atomic_file.h"
#include "avatar_gltf_detail.h"

namespace fa {
namespace fs = std::filesystem;
using namespace gltf_detail;

namespace {

std::string metres(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g m", v);
    return text;
}

// --- The skeleton. -----------------------------------------------------------------------

// How far from the file's origin (the mesh) and from the hips (a joint) an avatar may reach.
constexpr double kFarthestMetres = 1000;

struct Frame {
    Vec3 position{0.0};
    Quat rotation{1, 0, 0, 0};
};

// A joint's rest frame in file space: its global transform less scale and shear (the x axis,
// then y made orthogonal to it; z their cross product).
Frame rigidFrame(const glm::dmat4& m, const std::string& what, const std::string& source) {
    glm::dvec3 x(m[0]), y(m[1]);
    const double lx = glm::length(x);
    if (!(lx > 1e-12)) fail(source, what + ": a singular transform (zero scale)");
    x /= lx;
    y -= glm::dot(x, y) * x;
    const double ly = glm::length(y);
    if (!(ly > 1e-12 * std::max(1.0, glm::length(glm::dvec3(m[1]))))) fail(source, what + ": a singular transform");
    y /= ly;
    return {Vec3(m[3]), glm::normalize(glm::quat_cast(glm::dmat3(x, y, glm::cross(x, y))))};
}

// The nearest required bone above each required bone: where a zero-length bone shows.
HumanBone requiredParent(HumanBone b) {
    switch (b) {
        case HumanBone::Spine: return HumanBone::Hips;
        case HumanBone::Chest: return HumanBone::Spine;
        case HumanBone::Neck: return HumanBone::Chest;
        case HumanBone::Head: return HumanBone::Neck;
        case HumanBone::LeftUpperArm: return HumanBone::Chest;
        case HumanBone::LeftLowerArm: return HumanBone::LeftUpperArm;
        case HumanBone::LeftHand: return HumanBone::LeftLowerArm;
        case HumanBone::RightUpperArm: return HumanBone::Chest;
        case HumanBone::RightLowerArm: return HumanBone::RightUpperArm;
        case HumanBone::RightHand: return HumanBone::RightLowerArm;
        case HumanBone::LeftLowerLeg: return HumanBone::LeftUpperLeg;
        case HumanBone::LeftFoot: return HumanBone::LeftLowerLeg;
        case HumanBone::RightLowerLeg: return HumanBone::RightUpperLeg;
        case HumanBone::RightFoot: return HumanBone::RightLowerLeg;
        default: return HumanBone::Hips;  // hips itself, and the legs' upper bones
    }
}

struct Built {
    std::vector<int> nodeOfJoint;
    SkeletonNodes nodes;
};

// Every joint of the skins in `skins`, plus their ancestors, parents first.
Built skeletonNodes(const tinygltf::Model& model, const NodeGraph& graph, const std::vector<int>& skins,
                    const std::string& source) {
    const int count = static_cast<int>(model.nodes.size());
    std::vector<bool> in(count, false);
    for (int s : skins)
        for (int j : model.skins[s].joints) {
            if (j < 0 || j >= count)
                fail(source, "skin " + std::to_string(s) + ": joint node " + std::to_string(j) + " does not exist");
            for (int n = j; n >= 0 && !in[n]; n = graph.parent[n]) in[n] = true;
        }
    Built b;
    b.nodes.jointOfNode.assign(count, -1);
    std::vector<int> stack;
    for (int i = count - 1; i >= 0; --i)
        if (in[i] && graph.parent[i] < 0) stack.push_back(i);
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        b.nodes.jointOfNode[n] = static_cast<int>(b.nodeOfJoint.size());
        b.nodeOfJoint.push_back(n);
        const std::vector<int>& children = model.nodes[n].children;
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            if (in[*it]) stack.push_back(*it);
    }
    if (b.nodeOfJoint.size() > std::numeric_limits<std::uint16_t>::max())
        fail(source, std::to_string(b.nodeOfJoint.size()) + " joints; AvatarVertex indexes at most 65535");
    return b;
}

// --- Eye height. -------------------------------------------------------------------------

// h(J_eye) in the normalised model space; `toModel` is the normalising transform.
void setEyeHeight(const tinygltf::Model& model, const NodeGraph& graph,
                  const std::array<int, kHumanBoneCount>& boneNode, const glm::dmat4& toModel, const Avatar& avatar,
                  const std::vector<glm::dmat4>& joints, double height, const std::string& source, Skeleton& out) {
    const Skeleton& s = avatar.skeleton;
    if (s.has(HumanBone::LeftEye) || s.has(HumanBone::RightEye)) {
        double sum = 0;
        int n = 0;
        for (HumanBone eye : {HumanBone::LeftEye, HumanBone::RightEye})
            if (s.has(eye)) sum += joints[s.bone[index(eye)]][3].y, ++n;
        out.eyeHeight = sum / n;
        out.eyeHeightSource = "eye bones";
    } else if (std::optional<FirstPersonOffset> fp = firstPersonOffset(model, source)) {
        const int node = fp->node >= 0 ? fp->node : boneNode[index(HumanBone::Head)];
        out.eyeHeight = (toModel * graph.global[node] * glm::dvec4(fp->offset, 1.0)).y;
        out.eyeHeightSource = "VRM first-person offset";
    } else {
        const int head = s.bone[index(HumanBone::Head)];
        std::vector<bool> inHead(s.joints.size(), false);
        for (size_t j = 0; j < s.joints.size(); ++j)
            inHead[j] = static_cast<int>(j) == head || (s.joints[j].parent >= 0 && inHead[s.joints[j].parent]);
        double top = -std::numeric_limits<double>::infinity();
        for (const AvatarPrimitive& p : avatar.primitives)
            for (const AvatarVertex& v : p.vertices) {
                double w = 0;
                for (int k = 0; k < 4; ++k)
                    if (inHead[v.joints[k]]) w += v.weights[k];
                if (w > 0.5) top = std::max(top, double(v.position.y));
            }
        const double headY = joints[head][3].y;
        if (!(top > headY))
            fail(source, "cannot estimate the eye height: no vertex above the head joint is skinned to the head");
        out.eyeHeight = headY + kEyeFractionOfHead * (top - headY);
        out.eyeHeightSource = "head estimate";
    }
    const double hipsY = joints[s.bone[index(HumanBone::Hips)]][3].y;
    if (!(out.eyeHeight > hipsY && out.eyeHeight <= height))
        fail(source, "the eye height " + metres(out.eyeHeight) + " from the " + out.eyeHeightSource +
                         " lies outside the avatar (hips at " + metres(hipsY) + ", top at " + metres(height) + ")");
}

// Which joint is each humanoid bone; every required one present, none outside the skeleton.
std::array<int, kHumanBoneCount> mapBones(const tinygltf::Model& model, const Built& built, const std::string& source,
                                          Skeleton& out) {
    const std::array<int, kHumanBoneCount> boneNode = mapHumanoidNodes(model, built.nodeOfJoint, source);
    std::string missing;
    for (int b = 0; b < kHumanBoneCount; ++b) {
        const HumanBone bone = static_cast<HumanBone>(b);
        if (boneNode[b] >= 0) {
            out.bone[b] = built.nodes.jointOfNode[boneNode[b]];
            if (out.bone[b] < 0)
                fail(source, std::string("humanoid bone ") + humanBoneName(bone) + " is " +
                                 describeNode(model, boneNode[b]) + ", which is not a joint of the skeleton");
        } else if (isRequiredBone(bone)) {
            missing += (missing.empty() ? "" : ", ") + std::string(humanBoneName(bone));
        }
    }
    if (!missing.empty()) fail(source, "not a humanoid the paper can fit: missing " + missing);
    return boneNode;
}

// The checks on the rest pose in file space: standing, of human size, no bone of zero length.
// Returns the height.
double checkBody(const Avatar& avatar, const std::vector<Frame>& frames, const std::string& source) {
    glm::dvec3 lowest(std::numeric_limits<double>::infinity()), highest(-lowest);
    for (const AvatarPrimitive& p : avatar.primitives)
        for (const AvatarVertex& v : p.vertices)
            lowest = glm::min(lowest, glm::dvec3(v.position)), highest = glm::max(highest, glm::dvec3(v.position));
    if (!(highest.y >= lowest.y)) fail(source, "no skinned mesh: nothing to draw or fit");
    // The mesh's 32-bit coordinates keep a tenth of a millimetre out to a kilometre; farther
    // from the file's origin the body would come apart in steps of metres.
    double reach = 0;
    for (int c = 0; c < 3; ++c) reach = std::max({reach, std::abs(lowest[c]), std::abs(highest[c])});
    if (reach > kFarthestMetres)
        fail(source, "the mesh reaches " + metres(reach) + " from the file's origin, where its 32-bit coordinates "
                     "cannot hold a body's millimetres (1 km at most)");
    const Skeleton& s = avatar.skeleton;
    auto at = [&](HumanBone b) { return frames[s.bone[index(b)]].position; };
    // glTF is +Y up; a Z-up export or a lying pose would be fitted as nonsense.
    const glm::dvec3 size = highest - lowest;
    if (!(at(HumanBone::Head).y - at(HumanBone::Hips).y > 0.1 * std::max({size.x, size.y, size.z})))
        fail(source, "the head is not above the hips: is the file Z-up, or the avatar not standing?");
    const double height = size.y;
    if (height < 0.3 || height > 4.0)
        fail(source, "absurd scale: the avatar is " + metres(height) +
                         " tall (0.3 to 4 m expected); is the file in centimetres without a root scale?");
    std::string zeroLength;
    for (int b = 0; b < kHumanBoneCount; ++b) {
        const HumanBone bone = static_cast<HumanBone>(b);
        if (!isRequiredBone(bone) || bone == HumanBone::Hips) continue;
        if (glm::length(at(bone) - at(requiredParent(bone))) < 1e-3)
            zeroLength += (zeroLength.empty() ? "" : ", ") + std::string(humanBoneName(bone)) + " is at " +
                          humanBoneName(requiredParent(bone));
    }
    if (!zeroLength.empty()) fail(source, "zero-length bones: " + zeroLength);
    return height;
}

// The turn about +Y that points the avatar's right along +X, and so its face along -Z.
Quat facingTurn(const Skeleton& s, const std::vector<Frame>& frames, double height, const std::string& source) {
    auto at = [&](HumanBone b) { return frames[s.bone[index(b)]].position; };
    glm::dvec3 right = at(HumanBone::RightUpperArm) - at(HumanBone::LeftUpperArm);
    if (std::hypot(right.x, right.z) < 0.01 * height)
        right = at(HumanBone::RightUpperLeg) - at(HumanBone::LeftUpperLeg);
    if (std::hypot(right.x, right.z) < 0.01 * height)
        fail(source, "cannot tell which way the avatar faces: its left and right arms and legs are level");
    // Left and right alone cannot tell a mirrored rig from a turned one; the toes can.
    const glm::dvec3 forward = glm::cross(Vec3(0, 1, 0), right);
    if (s.has(HumanBone::LeftToes) && s.has(HumanBone::RightToes) &&
        glm::dot(
            at(HumanBone::LeftToes) - at(HumanBone::LeftFoot) + at(HumanBone::RightToes) - at(HumanBone::RightFoot),
            forward) < 0)
        fail(source, "the toes point backwards: is the rig mirrored (a negative scale)?");
    return glm::angleAxis(std::atan2(right.z, right.x), Vec3(0, 1, 0));
}

// The skeleton's joints in model space, moved by the turn and shift: rigid frames, parents
// first, and the inverse of each joint's model transform.
void placeJoints(const tinygltf::Model& model, const NodeGraph& graph, const Built& built, std::vector<Frame> frames,
                 const Quat& turn, const Vec3& shift, Avatar& avatar) {
    Skeleton& s = avatar.skeleton;
    for (Frame& f : frames) f = {turn * f.position + shift, turn * f.rotation};
    for (size_t j = 0; j < frames.size(); ++j) {
        const int parentNode = graph.parent[built.nodeOfJoint[j]];
        SkeletonJoint joint;
        joint.name = model.nodes[built.nodeOfJoint[j]].name;
        joint.parent = parentNode < 0 ? -1 : built.nodes.jointOfNode[parentNode];
        joint.translation = frames[j].position;
        joint.rotation = frames[j].rotation;
        if (joint.parent >= 0) {
            const Quat back = glm::conjugate(frames[joint.parent].rotation);
            joint.translation = back * (frames[j].position - frames[joint.parent].position);
            joint.rotation = glm::normalize(back * frames[j].rotation);
        }
        s.joints.push_back(joint);
    }
    for (const glm::dmat4& m : modelTransforms(s)) avatar.inverseBind.push_back(glm::inverse(m));
}

}  // namespace

Avatar gltf_detail::parseAvatarDocument(const std::string& bytes, const std::string& source, const fs::path& baseDir, bool binary,
                           AvatarDocument* out) {
    tinygltf::Model model = readModel(bytes, source, baseDir, binary);
    NodeGraph graph = buildGraph(model, source);
    if (model.skins.empty()) fail(source, "no skin: the file has no rigged mesh to fit");

    // The meshes of the scene and the skins they use (the first skin where they use none).
    std::vector<int> meshNodes, skins;
    for (int n : sceneNodes(model, graph, source)) {
        const tinygltf::Node& node = model.nodes[n];
        if (node.mesh < 0) continue;
        if (node.skin >= static_cast<int>(model.skins.size()))
            fail(source, describeNode(model, n) + ": skin " + std::to_string(node.skin) + " does not exist");
        meshNodes.push_back(n);
        if (node.skin >= 0 && std::find(skins.begin(), skins.end(), node.skin) == skins.end())
            skins.push_back(node.skin);
    }
    if (skins.empty()) skins.push_back(0);
    const Built built = skeletonNodes(model, graph, skins, source);

    Avatar avatar;
    avatar.name = source;
    const std::array<int, kHumanBoneCount> boneNode = mapBones(model, built, source, avatar.skeleton);

    // Rest frames and the mesh posed into the rest pose, in file space; then the checks.
    std::vector<Frame> frames;
    for (int n : built.nodeOfJoint)
        frames.push_back(rigidFrame(graph.global[n], "joint " + describeNode(model, n), source));
    // A joint no vertex follows (an end bone) is checked by nothing below; one a kilometre off
    // is no body's, and its inverse bind matrix would lose the joint's rest pose.
    const Vec3 hipsAt = frames[avatar.skeleton.bone[index(HumanBone::Hips)]].position;
    for (size_t j = 0; j < frames.size(); ++j)
        if (const double d = glm::length(frames[j].position - hipsAt); !(d <= kFarthestMetres))
            fail(source, "joint " + describeNode(model, built.nodeOfJoint[j]) + " is " + metres(d) +
                             " from the hips (1 km at most)");
    avatar.primitives = readPrimitives(model, graph, built.nodes, meshNodes, firstPersonUses(model, source), source);
    if (const std::optional<FirstPersonOffset> fp = firstPersonOffset(model, source); fp && fp->node >= 0)
        for (size_t j = 0; j < built.nodeOfJoint.size(); ++j)
            if (built.nodeOfJoint[j] == fp->node) avatar.firstPersonJoint = static_cast<int>(j);
    readMaterials(model, source, avatar);
    const double height = checkBody(avatar, frames, source);

    // Into model space: turned to face -Z, the floor at y = 0, the hips at x = z = 0.
    const Quat turn = facingTurn(avatar.skeleton, frames, height, source);
    avatar.skeleton.facingTurn = glm::angle(turn) * (glm::axis(turn).y < 0 ? -1.0 : 1.0);
    double low = std::numeric_limits<double>::infinity();
    for (const AvatarPrimitive& p : avatar.primitives)
        for (const AvatarVertex& v : p.vertices) low = std::min(low, double(v.position.y));
    const Vec3 hips = turn * frames[avatar.skeleton.bone[index(HumanBone::Hips)]].position;
    const Vec3 shift(-hips.x, -low, -hips.z);
    for (AvatarPrimitive& p : avatar.primitives)
        for (AvatarVertex& v : p.vertices) {
            v.position = glm::vec3(turn * Vec3(v.position) + shift);
            v.normal = glm::vec3(turn * Vec3(v.normal));
        }
    placeJoints(model, graph, built, frames, turn, shift, avatar);

    const glm::dmat4 toModel = glm::translate(glm::dmat4(1.0), shift) * glm::mat4_cast(turn);
    const std::vector<glm::dmat4> jointModel = modelTransforms(avatar.skeleton);
    setEyeHeight(model, graph, boneNode, toModel, avatar, jointModel, height, source, avatar.skeleton);
    avatar.springBones = readSpringBones(model, graph, built.nodes.jointOfNode, toModel, avatar.skeleton, jointModel, source);
    if (out) *out = {std::move(model), std::move(graph), built.nodeOfJoint, toModel};
    return avatar;
}

Avatar parseAvatar(const std::string& bytes, const std::string& source, const fs::path& baseDir, bool binary) {
    return parseAvatarDocument(bytes, source, baseDir, binary, nullptr);
}

Avatar loadAvatar(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".gltf" && ext != ".glb" && ext != ".vrm")
        fail(file.string(), "not an avatar file (.gltf, .glb or .vrm expected)");
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    return parseAvatar(readWholeFile(file), file.string(), folder, ext != ".gltf");
}

}  // namespace fa
