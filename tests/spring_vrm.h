#pragma once
// VRM files with spring bones, written here (no VRM from the wild with spring bones is at
// hand): the project's GLB writer's file, its JSON given VRM's extension. Node i of
// formatGlb's file is joint i of the avatar written.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "avatar.h"
#include "glb_writer.h"

namespace fa::testing_support {

struct Glb {
    nlohmann::json json;
    std::string bin;
};

inline Glb splitGlb(const std::string& glb) {
    std::uint32_t jsonLength = 0, binLength = 0;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    std::memcpy(&binLength, glb.data() + 20 + jsonLength, 4);
    return {nlohmann::json::parse(glb.substr(20, jsonLength)), glb.substr(28 + jsonLength, binLength)};
}

// The file again; `replaceFrom`, where given, replaced once in the JSON text by `replaceTo`
// (for what nlohmann will not write, such as a number that overflows).
inline std::string joinGlb(const Glb& g, const std::string& replaceFrom = "", const std::string& replaceTo = "") {
    std::string json = g.json.dump();
    if (!replaceFrom.empty()) json.replace(json.find(replaceFrom), replaceFrom.size(), replaceTo);
    while (json.size() % 4) json += ' ';
    std::string out = "glTF";
    auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + g.bin.size()));
    u32(static_cast<std::uint32_t>(json.size()));
    out += "JSON" + json;
    u32(static_cast<std::uint32_t>(g.bin.size()));
    out += std::string("BIN\0", 4) + g.bin;
    return out;
}

// VRM 0.x: the avatar's humanoid bones, one bone group with `roots` (stiffness 0.75, gravity
// 0.25 down, drag 0.3, hit radius 0.015) and a collider group of one sphere on the head.
inline Glb vrm0WithSprings(const Avatar& avatar, const std::vector<int>& roots) {
    using nlohmann::json;
    Glb g = splitGlb(formatGlb(avatar));
    json bones = json::array();
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (avatar.skeleton.bone[b] >= 0)
            bones.push_back({{"bone", humanBoneName(static_cast<HumanBone>(b))}, {"node", avatar.skeleton.bone[b]}});
    g.json["extensionsUsed"] = {"VRM"};
    g.json["extensions"]["VRM"] = {
        {"humanoid", {{"humanBones", bones}}},
        {"secondaryAnimation",
         {{"boneGroups",
           {{{"stiffiness", 0.75}, {"gravityPower", 0.25}, {"gravityDir", {{"x", 0}, {"y", -1}, {"z", 0}}},
             {"dragForce", 0.3}, {"hitRadius", 0.015}, {"center", -1}, {"bones", roots}, {"colliderGroups", {0}}}}},
          {"colliderGroups",
           {{{"node", avatar.skeleton.bone[index(HumanBone::Head)]},
             {"colliders", {{{"offset", {{"x", 0.01}, {"y", 0.02}, {"z", 0.03}}}, {"radius", 0.09}}}}}}}}}};
    return g;
}

}  // namespace fa::testing_support
