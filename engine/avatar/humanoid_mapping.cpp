// Which glTF node is which humanoid bone, and where VRM puts the first-person eye point
// (avatar_gltf.h describes the conventions).
#include <cmath>
#include <string_view>
#include <utility>

#include "avatar_gltf_detail.h"

namespace fa::gltf_detail {
namespace {

using tinygltf::Value;

// Records `node` as `boneName`'s; bones humanoid.h does not know (fingers, jaw) are ignored.
void assign(std::array<int, kHumanBoneCount>& nodes, const std::string& boneName, const Value* node,
            const tinygltf::Model& model, const std::string& source, const char* where) {
    std::optional<HumanBone> bone = humanBoneFromName(boneName);
    if (!bone) return;
    if (node == nullptr || !node->IsInt())
        fail(source, std::string(where) + ": humanoid bone " + boneName + " has no integer node");
    const int n = node->GetNumberAsInt();
    if (n < 0 || n >= static_cast<int>(model.nodes.size()))
        fail(source, std::string(where) + ": humanoid bone " + boneName + " is node " + std::to_string(n) +
                         ", which does not exist");
    if (nodes[index(*bone)] >= 0) fail(source, std::string(where) + ": humanoid bone " + boneName + " is given twice");
    nodes[index(*bone)] = n;
}

// VRM 1.0: "humanBones": {"hips": {"node": 3}, ...}.
void mapVrm1(const Value& vrm, const tinygltf::Model& model, const std::string& source,
             std::array<int, kHumanBoneCount>& nodes) {
    const char* where = "extensions.VRMC_vrm.humanoid.humanBones";
    const Value* humanoid = member(vrm, "humanoid");
    const Value* bones = humanoid ? member(*humanoid, "humanBones") : nullptr;
    if (bones == nullptr || !bones->IsObject()) fail(source, std::string(where) + " is missing or not an object");
    for (const std::string& name : bones->Keys())
        assign(nodes, name, member(bones->Get(name), "node"), model, source, where);
}

// VRM 0.x: "humanBones": [{"bone": "hips", "node": 3}, ...].
void mapVrm0(const Value& vrm, const tinygltf::Model& model, const std::string& source,
             std::array<int, kHumanBoneCount>& nodes) {
    const char* where = "extensions.VRM.humanoid.humanBones";
    const Value* humanoid = member(vrm, "humanoid");
    const Value* bones = humanoid ? member(*humanoid, "humanBones") : nullptr;
    if (bones == nullptr || !bones->IsArray()) fail(source, std::string(where) + " is missing or not an array");
    for (size_t i = 0; i < bones->ArrayLen(); ++i) {
        const Value& entry = bones->Get(static_cast<int>(i));
        const Value* bone = member(entry, "bone");
        if (bone == nullptr || !bone->IsString())
            fail(source, std::string(where) + "[" + std::to_string(i) + "] has no bone name");
        assign(nodes, bone->Get<std::string>(), member(entry, "node"), model, source, where);
    }
}

// Mixamo's names, after the optional "mixamorig:" prefix. Spine1 is the chest and Spine2 the
// upper chest whether or not the rig has a Spine2.
constexpr std::pair<std::string_view, HumanBone> kMixamoNames[] = {
    {"Hips", HumanBone::Hips},
    {"Spine", HumanBone::Spine},
    {"Spine1", HumanBone::Chest},
    {"Spine2", HumanBone::UpperChest},
    {"Neck", HumanBone::Neck},
    {"Head", HumanBone::Head},
    {"LeftEye", HumanBone::LeftEye},
    {"RightEye", HumanBone::RightEye},
    {"LeftShoulder", HumanBone::LeftShoulder},
    {"LeftArm", HumanBone::LeftUpperArm},
    {"LeftForeArm", HumanBone::LeftLowerArm},
    {"LeftHand", HumanBone::LeftHand},
    {"RightShoulder", HumanBone::RightShoulder},
    {"RightArm", HumanBone::RightUpperArm},
    {"RightForeArm", HumanBone::RightLowerArm},
    {"RightHand", HumanBone::RightHand},
    {"LeftUpLeg", HumanBone::LeftUpperLeg},
    {"LeftLeg", HumanBone::LeftLowerLeg},
    {"LeftFoot", HumanBone::LeftFoot},
    {"LeftToeBase", HumanBone::LeftToes},
    {"RightUpLeg", HumanBone::RightUpperLeg},
    {"RightLeg", HumanBone::RightLowerLeg},
    {"RightFoot", HumanBone::RightFoot},
    {"RightToeBase", HumanBone::RightToes},
};

void mapMixamoNames(const tinygltf::Model& model, const std::vector<int>& candidates, const std::string& source,
                    std::array<int, kHumanBoneCount>& nodes) {
    for (int n : candidates) {
        std::string_view name = model.nodes[n].name;
        if (size_t colon = name.rfind(':'); colon != std::string_view::npos) name.remove_prefix(colon + 1);
        for (const auto& [mixamo, bone] : kMixamoNames) {
            if (name != mixamo) continue;
            int& slot = nodes[index(bone)];
            if (slot >= 0)
                fail(source, std::string("two joints could be ") + humanBoneName(bone) + ": " +
                                 describeNode(model, slot) + " and " + describeNode(model, n));
            slot = n;
        }
    }
}

}  // namespace

const Value* member(const Value& object, const char* key) {
    if (!object.IsObject() || !object.Has(key)) return nullptr;
    return &object.Get(key);
}

const Value* extension(const tinygltf::Model& model, const char* name) {
    auto it = model.extensions.find(name);
    return it == model.extensions.end() ? nullptr : &it->second;
}

bool readVector(const Value& v, glm::dvec3& out) {
    if (v.IsArray() && v.ArrayLen() == 3) {  // VRM 1.0: [x, y, z]
        for (int i = 0; i < 3; ++i) {
            if (!v.Get(i).IsNumber()) return false;
            out[i] = v.Get(i).GetNumberAsDouble();
        }
        return true;
    }
    if (v.IsObject()) {  // VRM 0.x: {"x": .., "y": .., "z": ..}; zero members are absent
        const char* keys[3] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            const Value* c = member(v, keys[i]);
            if (c != nullptr && !c->IsNumber()) return false;
            out[i] = c ? c->GetNumberAsDouble() : 0.0;
        }
        return true;
    }
    return false;
}


std::array<int, kHumanBoneCount> mapHumanoidNodes(const tinygltf::Model& model, const std::vector<int>& candidates,
                                                  const std::string& source) {
    std::array<int, kHumanBoneCount> nodes;
    nodes.fill(-1);
    if (const Value* vrm1 = extension(model, "VRMC_vrm"))
        mapVrm1(*vrm1, model, source, nodes);
    else if (const Value* vrm0 = extension(model, "VRM"))
        mapVrm0(*vrm0, model, source, nodes);
    else
        mapMixamoNames(model, candidates, source, nodes);
    return nodes;
}

std::optional<FirstPersonOffset> firstPersonOffset(const tinygltf::Model& model, const std::string& source) {
    FirstPersonOffset out;
    const Value* offset = nullptr;
    const char* where = nullptr;
    if (const Value* vrm1 = extension(model, "VRMC_vrm")) {
        const Value* lookAt = member(*vrm1, "lookAt");
        offset = lookAt ? member(*lookAt, "offsetFromHeadBone") : nullptr;
        where = "extensions.VRMC_vrm.lookAt.offsetFromHeadBone";
    } else if (const Value* vrm0 = extension(model, "VRM")) {
        const Value* firstPerson = member(*vrm0, "firstPerson");
        if (firstPerson == nullptr) return std::nullopt;
        offset = member(*firstPerson, "firstPersonBoneOffset");
        where = "extensions.VRM.firstPerson.firstPersonBoneOffset";
        if (const Value* bone = member(*firstPerson, "firstPersonBone")) {
            if (!bone->IsInt()) fail(source, "extensions.VRM.firstPerson.firstPersonBone is not an integer");
            out.node = bone->GetNumberAsInt();  // -1: unset, the head
            if (out.node < -1 || out.node >= static_cast<int>(model.nodes.size()))
                fail(source, "extensions.VRM.firstPerson.firstPersonBone is node " + std::to_string(out.node) +
                                 ", which does not exist");
        }
    }
    if (offset == nullptr) return std::nullopt;
    if (!readVector(*offset, out.offset)) fail(source, std::string(where) + " is not three numbers");
    if (!std::isfinite(out.offset.x) || !std::isfinite(out.offset.y) || !std::isfinite(out.offset.z))
        fail(source, std::string(where) + " is not finite");
    if (out.offset == glm::dvec3(0.0)) return std::nullopt;  // exporters write zero for "not set"
    return out;
}

FirstPersonUses firstPersonUses(const tinygltf::Model& model, const std::string& source) {
    FirstPersonUses out;
    const Value* vrm1 = extension(model, "VRMC_vrm");
    const Value* vrm0 = vrm1 ? nullptr : extension(model, "VRM");
    const Value* firstPerson = vrm1 ? member(*vrm1, "firstPerson") : vrm0 ? member(*vrm0, "firstPerson") : nullptr;
    const Value* list = firstPerson ? member(*firstPerson, "meshAnnotations") : nullptr;
    if (list == nullptr) return out;
    const std::string where = vrm1 ? "extensions.VRMC_vrm.firstPerson.meshAnnotations" : "extensions.VRM.firstPerson.meshAnnotations";
    if (!list->IsArray()) fail(source, where + " is not an array");
    const char* key = vrm1 ? "node" : "mesh";
    const int count = static_cast<int>(vrm1 ? model.nodes.size() : model.meshes.size());
    for (size_t i = 0; i < list->ArrayLen(); ++i) {
        const Value& a = list->Get(static_cast<int>(i));
        const std::string at = where + "[" + std::to_string(i) + "]";
        const Value* target = a.IsObject() ? member(a, key) : nullptr;
        const Value* flag = a.IsObject() ? member(a, vrm1 ? "type" : "firstPersonFlag") : nullptr;
        if (!target || !target->IsInt() || target->GetNumberAsInt() < 0 || target->GetNumberAsInt() >= count)
            fail(source, at + " names no " + key + " of the file");
        const std::string f = flag && flag->IsString() ? flag->Get<std::string>() : "";
        FirstPersonUse use;
        if (f == "Auto" || f == "auto") use = FirstPersonUse::Auto;
        else if (f == "Both" || f == "both") use = FirstPersonUse::Both;
        else if (f == "ThirdPersonOnly" || f == "thirdPersonOnly") use = FirstPersonUse::ThirdPersonOnly;
        else if (f == "FirstPersonOnly" || f == "firstPersonOnly") use = FirstPersonUse::FirstPersonOnly;
        else
            fail(source, at + (vrm1 ? ".type '" : ".firstPersonFlag '") + f +
                             "' is not one of VRM's (auto, both, thirdPersonOnly, firstPersonOnly)");
        (vrm1 ? out.byNode : out.byMesh)[target->GetNumberAsInt()] = use;
    }
    return out;
}

}  // namespace fa::gltf_detail
