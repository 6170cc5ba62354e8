#pragma once
// A VRM 1.0 avatar written by the tests (no VRM 1.0 file is at hand): SA_female (avatar_source.h:
// the build's preset .glb, or made anew) with hair,
// through the project's GLB writer, its JSON given VRMC_vrm 1.0 (meta, humanoid, lookAt, an
// expression) and VRMC_springBone (a sphere on the head, a capsule on the chest, one spring per
// strand), one morph target on each primitive, and turned to face +Z as VRM 1.0 asks: its
// root joint turned 180 degrees about +Y while the inverse bind matrices stay, so its nodes do
// not rest in the bind pose (the exporter's bake must start from where the file draws it).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glb_writer.h"
#include "avatar_source.h"
#include "procedural_avatar.h"
#include "spring_avatar.h"
#include "spring_vrm.h"

namespace fa::testing_support {

inline constexpr double kVrm1LookAtY = 0.06;  // lookAt.offsetFromHeadBone's y, metres

// `modification`: VRMC_vrm.meta.modification ("" leaves it out).
inline Glb vrm1Avatar(const std::string& modification = "allowModification") {
    using nlohmann::json;
    Avatar a = resolveAvatar("SA_female");
    addHair(a, {.strands = 2, .jointsPerStrand = 3, .colliders = 1});
    Glb g = splitGlb(formatGlb(a));
    const Skeleton& s = a.skeleton;
    json bones = json::object();
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (s.bone[b] >= 0) bones[humanBoneName(static_cast<HumanBone>(b))] = {{"node", s.bone[b]}};
    const int meshNode = static_cast<int>(s.joints.size());
    json meta = {{"name", "SA_female turned"}, {"authors", {"fitted-avatars tests"}},
                 {"licenseUrl", "https://vrm.dev/licenses/1.0/"}, {"avatarPermission", "everyone"}};
    if (!modification.empty()) meta["modification"] = modification;
    g.json["extensionsUsed"] = {"VRMC_vrm", "VRMC_springBone"};
    g.json["extensions"]["VRMC_vrm"] = {
        {"specVersion", "1.0"},
        {"meta", meta},
        {"humanoid", {{"humanBones", bones}}},
        {"lookAt", {{"offsetFromHeadBone", {0.0, kVrm1LookAtY, -0.08}}, {"type", "bone"}}},
        {"expressions", {{"preset", {{"happy", {{"morphTargetBinds", {{{"node", meshNode}, {"index", 0}, {"weight", 1.0}}}}}}}}}}};
    json springs = json::array();
    const int hairStart = static_cast<int>(s.joints.size()) - 6;
    for (int strand = 0; strand < 2; ++strand) {
        json joints = json::array();
        for (int k = 0; k < 3; ++k) joints.push_back({{"node", hairStart + 3 * strand + k}, {"hitRadius", 0.02}});
        springs.push_back({{"joints", joints}, {"colliderGroups", {0}}});
    }
    g.json["extensions"]["VRMC_springBone"] = {
        {"specVersion", "1.0"},
        {"colliders",
         {{{"node", s.bone[index(HumanBone::Head)]}, {"shape", {{"sphere", {{"offset", {0.0, 0.05, 0.0}}, {"radius", 0.1}}}}}},
          {{"node", s.bone[index(HumanBone::Chest)]},
           {"shape", {{"capsule", {{"offset", {-0.1, 0.0, 0.0}}, {"radius", 0.08}, {"tail", {0.1, 0.0, 0.0}}}}}}}}},
        {"colliderGroups", {{{"colliders", {0, 1}}}}},
        {"springs", springs}};
    // Face +Z: the root joint turned half a turn, the mesh following through its skin.
    for (int root : g.json["scenes"][0]["nodes"])
        if (root != meshNode) g.json["nodes"][root]["rotation"] = {0.0, 1.0, 0.0, 0.0};
    // One morph target on every primitive (glTF wants the same number on each): every vertex
    // 1 cm along the bind pose's +x.
    for (json& primitive : g.json["meshes"][0]["primitives"]) {
        const size_t count = g.json["accessors"][primitive["attributes"]["POSITION"].get<int>()]["count"];
        while (g.bin.size() % 4) g.bin.push_back('\0');
        const size_t start = g.bin.size();
        for (size_t i = 0; i < count; ++i)
            for (float v : {0.01f, 0.0f, 0.0f}) g.bin.append(reinterpret_cast<const char*>(&v), 4);
        g.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", 12 * count}});
        g.json["accessors"].push_back({{"bufferView", g.json["bufferViews"].size() - 1}, {"componentType", 5126},
                                       {"count", count}, {"type", "VEC3"}, {"min", {0.01, 0.0, 0.0}}, {"max", {0.01, 0.0, 0.0}}});
        primitive["targets"] = {{{"POSITION", g.json["accessors"].size() - 1}}};
    }
    g.json["buffers"][0]["byteLength"] = g.bin.size();
    return g;
}

}  // namespace fa::testing_support
