// Spring bones from VRM files (engine/avatar/spring_bones_gltf.cpp, issue 21): VRM 0.x
// secondaryAnimation and VRM 1.0 VRMC_springBone parse into the same model, and each kind of
// bad spring is refused naming the field and the node. The files are written here: a preset
// with hair (spring_avatar.h) through the project's GLB writer, its JSON given the extension.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include <nlohmann/json.hpp>

#include "avatar_gltf.h"
#include "glb_writer.h"
#include "avatar_source.h"
#include "spring_avatar.h"
#include "spring_vrm.h"
#include "test_support.h"

namespace fa {
namespace {

using Json = nlohmann::json;
using testing_support::inputErrorOf;
using ::testing::HasSubstr;

const testing_support::HairOptions kHair{.strands = 3, .jointsPerStrand = 3, .colliders = 1};

// SA_male with three strands of three hair joints; node i of its .glb is joint i.
const Avatar& hairy() {
    static const Avatar a = [] {
        Avatar out = resolveAvatar("SA_male");  // the build's .glb: making it anew cost 3 s under ASan
        testing_support::addHair(out, kHair);
        return out;
    }();
    return a;
}

using testing_support::Glb;
Glb split(const std::string& glb) { return testing_support::splitGlb(glb); }
std::string join(const Glb& g, const std::string& from = "", const std::string& to = "") {
    return testing_support::joinGlb(g, from, to);
}

int hairJoint(int strand, int k) {
    return static_cast<int>(hairy().skeleton.joints.size()) - kHair.strands * kHair.jointsPerStrand +
           strand * kHair.jointsPerStrand + k;
}
int bone(HumanBone b) { return hairy().skeleton.bone[index(b)]; }

// VRM 0.x: one bone group naming each strand's root; a collider group on the head.
Glb vrm0() {
    std::vector<int> roots;
    for (int s = 0; s < kHair.strands; ++s) roots.push_back(hairJoint(s, 0));
    return testing_support::vrm0WithSprings(hairy(), roots);
}

// VRM 1.0: one spring per strand, a sphere on the head and a capsule on the chest.
Glb vrm1() {
    Glb g = split(formatGlb(hairy()));
    Json bones = Json::object();
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (hairy().skeleton.bone[b] >= 0) bones[humanBoneName(static_cast<HumanBone>(b))] = {{"node", hairy().skeleton.bone[b]}};
    Json springs = Json::array();
    for (int s = 0; s < kHair.strands; ++s) {
        Json joints = Json::array();
        for (int k = 0; k < kHair.jointsPerStrand; ++k)
            joints.push_back({{"node", hairJoint(s, k)}, {"hitRadius", 0.01}, {"stiffness", 1.5 + k},
                              {"gravityPower", 0.5}, {"gravityDir", {0, -1, 0}}, {"dragForce", 0.45}});
        springs.push_back({{"name", "strand"}, {"joints", joints}, {"colliderGroups", {0}},
                           {"center", bone(HumanBone::Hips)}});
    }
    g.json["extensionsUsed"] = {"VRMC_vrm", "VRMC_springBone"};
    g.json["extensions"]["VRMC_vrm"] = {{"specVersion", "1.0"}, {"humanoid", {{"humanBones", bones}}}};
    g.json["extensions"]["VRMC_springBone"] = {
        {"specVersion", "1.0"},
        {"colliders",
         {{{"node", bone(HumanBone::Head)}, {"shape", {{"sphere", {{"offset", {0.0, 0.05, 0.0}}, {"radius", 0.1}}}}}},
          {{"node", bone(HumanBone::Chest)},
           {"shape", {{"capsule", {{"offset", {-0.1, 0.0, 0.0}}, {"radius", 0.08}, {"tail", {0.1, 0.0, 0.0}}}}}}}}},
        {"colliderGroups", {{{"colliders", {0, 1}}}}},
        {"springs", springs}};
    return g;
}

Avatar parse(const std::string& glb) { return parseAvatar(glb, "hair.vrm", {}, true); }

// The loaded avatar's joint of that name (the loader orders joints by its own walk of the nodes).
int jointNamed(const Avatar& a, const std::string& name) {
    for (size_t j = 0; j < a.skeleton.joints.size(); ++j)
        if (a.skeleton.joints[j].name == name) return static_cast<int>(j);
    ADD_FAILURE() << "no joint " << name;
    return -1;
}
std::string hairName(int strand, int k) { return "hair_" + std::to_string(strand) + "_" + std::to_string(k); }

// The joint's tail as written: the next hair joint, in the joint's rest frame (model space).
glm::vec3 restTail(const Avatar& a, int joint, int next) {
    const std::vector<glm::dmat4> m = modelTransforms(a.skeleton);
    return glm::vec3(glm::inverse(m[joint]) * m[next][3]);
}

TEST(SpringBonesGltf, Vrm0BoneGroupsSwingEveryJointBelowTheirRoots) {
    const Avatar a = parse(join(vrm0()));
    const SpringBones& s = a.springBones;
    ASSERT_EQ(s.joints.size(), size_t(kHair.strands * kHair.jointsPerStrand));
    for (const SpringJoint& j : s.joints) {
        EXPECT_FLOAT_EQ(j.stiffness, 0.75f);
        EXPECT_FLOAT_EQ(j.gravityPower, 0.25f);
        EXPECT_FLOAT_EQ(j.dragForce, 0.3f);
        EXPECT_FLOAT_EQ(j.hitRadius, 0.015f);
        EXPECT_LT(glm::length(j.gravityDir - glm::vec3(0, -1, 0)), 1e-6f);
        EXPECT_EQ(j.center, -1);
        EXPECT_EQ(j.colliderCount, 1);
    }
    for (int strand = 0; strand < kHair.strands; ++strand)
        for (int k = 0; k < kHair.jointsPerStrand; ++k) {
            const int joint = jointNamed(a, hairName(strand, k));
            const auto it = std::find_if(s.joints.begin(), s.joints.end(), [&](const SpringJoint& j) { return j.joint == joint; });
            ASSERT_NE(it, s.joints.end()) << a.skeleton.joints[joint].name;
            if (k + 1 < kHair.jointsPerStrand) {
                EXPECT_LT(glm::length(it->tail - restTail(a, joint, jointNamed(a, hairName(strand, k + 1)))), 1e-5f)
                    << a.skeleton.joints[joint].name;
            } else {
                // The end joint: UniVRM's 7 cm on, along the bone from its parent.
                const glm::vec3 along = -restTail(a, joint, jointNamed(a, hairName(strand, k - 1)));
                EXPECT_LT(glm::length(it->tail - 0.07f * glm::normalize(along)), 1e-5f);
            }
        }
    ASSERT_EQ(s.colliders.size(), 1u);
    EXPECT_EQ(s.colliders[0].joint, a.skeleton.bone[index(HumanBone::Head)]);
    EXPECT_FALSE(s.colliders[0].capsule);
    EXPECT_FLOAT_EQ(s.colliders[0].radius, 0.09f);
    // VRM 0.x keeps Unity's left-handed z: turned back.
    EXPECT_LT(glm::length(s.colliders[0].offset - glm::vec3(0.01f, 0.02f, -0.03f)), 1e-5f);
}

TEST(SpringBonesGltf, Vrm1SpringsSwingEachJointButTheLastTowardTheNext) {
    const Avatar a = parse(join(vrm1()));
    const SpringBones& s = a.springBones;
    ASSERT_EQ(s.joints.size(), size_t(kHair.strands * (kHair.jointsPerStrand - 1)));
    for (int strand = 0; strand < kHair.strands; ++strand)
        for (int k = 0; k + 1 < kHair.jointsPerStrand; ++k) {
            const int joint = jointNamed(a, hairName(strand, k));
            const auto it = std::find_if(s.joints.begin(), s.joints.end(), [&](const SpringJoint& j) { return j.joint == joint; });
            ASSERT_NE(it, s.joints.end());
            EXPECT_FLOAT_EQ(it->stiffness, 1.5f + k);
            EXPECT_FLOAT_EQ(it->dragForce, 0.45f);
            EXPECT_FLOAT_EQ(it->hitRadius, 0.01f);
            EXPECT_EQ(it->center, a.skeleton.bone[index(HumanBone::Hips)]);
            EXPECT_EQ(it->colliderCount, 2);
            EXPECT_LT(glm::length(it->tail - restTail(a, joint, jointNamed(a, hairName(strand, k + 1)))), 1e-5f);
        }
    ASSERT_EQ(s.colliders.size(), 2u);
    EXPECT_FALSE(s.colliders[0].capsule);
    EXPECT_TRUE(s.colliders[1].capsule);
    EXPECT_EQ(s.colliders[1].joint, a.skeleton.bone[index(HumanBone::Chest)]);
    EXPECT_LT(glm::length(s.colliders[1].tail - s.colliders[1].offset - glm::vec3(0.2f, 0, 0)), 1e-5f);
    // The joints are sorted: parents first.
    for (size_t k = 1; k < s.joints.size(); ++k) EXPECT_LT(s.joints[k - 1].joint, s.joints[k].joint);
}

TEST(SpringBonesGltf, AFileWithoutSpringBonesHasNone) {
    Glb g = split(formatGlb(hairy()));
    EXPECT_TRUE(parse(join(g)).springBones.empty());
}

std::string refusal(const Glb& g, const std::string& from = "", const std::string& to = "") {
    return inputErrorOf([&] { parse(join(g, from, to)); });
}

Json& vrm1Joint(Glb& g, int spring, int joint) {
    return g.json["extensions"]["VRMC_springBone"]["springs"][spring]["joints"][joint];
}

TEST(SpringBonesGltfRefuses, AJointNamingANodeThatDoesNotExist) {
    Glb g = vrm1();
    vrm1Joint(g, 0, 1)["node"] = 999;
    EXPECT_THAT(refusal(g), HasSubstr("hair.vrm: extensions.VRMC_springBone.springs[0].joints[1].node: node 999 does not exist"));
    Glb v0 = vrm0();
    v0.json["extensions"]["VRM"]["secondaryAnimation"]["boneGroups"][0]["bones"][1] = 5000;
    EXPECT_THAT(refusal(v0), HasSubstr("extensions.VRM.secondaryAnimation.boneGroups[0].bones[1]: node 5000 does not exist"));
}

TEST(SpringBonesGltfRefuses, AJointGivenTwiceOrAChainThatLoops) {
    Glb twice = vrm1();
    Json& second = twice.json["extensions"]["VRMC_springBone"]["springs"][1]["joints"];
    second.erase(2);
    second[0]["node"] = hairJoint(0, 0);
    second[1]["node"] = hairJoint(0, 1);
    EXPECT_THAT(refusal(twice), HasSubstr("springs[1].joints[0]: node " + std::to_string(hairJoint(0, 0)) +
                                          " 'hair_0_0' is a spring joint already, at "
                                          "extensions.VRMC_springBone.springs[0].joints[0]"));
    // Back up the chain: the third joint is the first again.
    Glb loop = vrm1();
    vrm1Joint(loop, 0, 2)["node"] = hairJoint(0, 0);
    EXPECT_THAT(refusal(loop), HasSubstr("springs[0].joints[2]: node " + std::to_string(hairJoint(0, 0)) +
                                         " 'hair_0_0' is not below the joint before it, node " +
                                         std::to_string(hairJoint(0, 1)) + " 'hair_0_1'"));
    // VRM 0.x: a root given twice.
    Glb v0 = vrm0();
    v0.json["extensions"]["VRM"]["secondaryAnimation"]["boneGroups"][0]["bones"][2] = hairJoint(0, 1);
    EXPECT_THAT(refusal(v0), HasSubstr("'hair_0_1' is a spring joint already"));
}

TEST(SpringBonesGltfRefuses, ASpringWithoutJoints) {
    Glb g = vrm1();
    g.json["extensions"]["VRMC_springBone"]["springs"][2].erase("joints");
    EXPECT_THAT(refusal(g), HasSubstr("extensions.VRMC_springBone.springs[2].joints: missing or empty"));
    Glb v0 = vrm0();
    v0.json["extensions"]["VRM"]["secondaryAnimation"]["boneGroups"][0]["bones"] = Json::array();
    EXPECT_THAT(refusal(v0), HasSubstr("extensions.VRM.secondaryAnimation.boneGroups[0].bones: missing or empty"));
}

TEST(SpringBonesGltfRefuses, AColliderWithANegativeRadius) {
    Glb g = vrm1();
    g.json["extensions"]["VRMC_springBone"]["colliders"][1]["shape"]["capsule"]["radius"] = -0.1;
    EXPECT_THAT(refusal(g), HasSubstr("extensions.VRMC_springBone.colliders[1].shape.capsule.radius: -0.1 is below 0"));
    Glb v0 = vrm0();
    v0.json["extensions"]["VRM"]["secondaryAnimation"]["colliderGroups"][0]["colliders"][0]["radius"] = -1;
    EXPECT_THAT(refusal(v0), HasSubstr("colliderGroups[0].colliders[0].radius: -1 is below 0"));
    Glb hit = vrm1();
    vrm1Joint(hit, 1, 0)["hitRadius"] = -0.01;
    EXPECT_THAT(refusal(hit), HasSubstr("springs[1].joints[0].hitRadius: -0.01 is below 0"));
}

TEST(SpringBonesGltfRefuses, NaNOrOutOfRangeParameters) {
    // JSON has no NaN: a writer that meant one writes null (nlohmann does), which tinygltf
    // drops, so the field takes its default (stiffness 1); or a number that overflows.
    Glb g = vrm1();
    vrm1Joint(g, 0, 0)["stiffness"] = std::nan("");
    EXPECT_FLOAT_EQ(parse(join(g)).springBones.joints.at(0).stiffness, 1.0f);
    vrm1Joint(g, 0, 0)["stiffness"] = "fast";
    EXPECT_THAT(refusal(g), HasSubstr("extensions.VRMC_springBone.springs[0].joints[0].stiffness: not a number"));
    Glb overflow = vrm1();
    vrm1Joint(overflow, 0, 1)["gravityPower"] = 12345.5;
    const std::string e = refusal(overflow, "12345.5", "1e999");
    EXPECT_THAT(e, HasSubstr("hair.vrm: ")) << e;  // refused, by tinygltf's reader or ours
    Glb huge = vrm1();
    vrm1Joint(huge, 0, 0)["stiffness"] = 1e7;  // no avatar's; beyond it float would lose the step
    EXPECT_THAT(refusal(huge), HasSubstr("springs[0].joints[0].stiffness: 1e+07 is outside 0 to 1e+06"));
    Glb drag = vrm0();
    drag.json["extensions"]["VRM"]["secondaryAnimation"]["boneGroups"][0]["dragForce"] = 1.5;
    EXPECT_THAT(refusal(drag), HasSubstr("boneGroups[0].dragForce: 1.5 is outside 0 to 1"));
    Glb dir = vrm1();
    vrm1Joint(dir, 0, 0)["gravityDir"] = {0, "down", 0};
    EXPECT_THAT(refusal(dir), HasSubstr("springs[0].joints[0].gravityDir: not three numbers"));
}

TEST(SpringBonesGltfRefuses, ASpringOnTheBodyOrOffTheSkeleton) {
    // The head is the pose solver's: a spring there would swing the body.
    Glb head = vrm0();
    head.json["extensions"]["VRM"]["secondaryAnimation"]["boneGroups"][0]["bones"][0] = bone(HumanBone::Head);
    EXPECT_THAT(refusal(head), HasSubstr("is humanoid bone head, which the pose solver places"));
    Glb chest = vrm1();
    vrm1Joint(chest, 0, 0)["node"] = bone(HumanBone::Spine);
    vrm1Joint(chest, 0, 1)["node"] = bone(HumanBone::Chest);
    vrm1Joint(chest, 0, 2)["node"] = bone(HumanBone::Neck);
    EXPECT_THAT(refusal(chest), HasSubstr("springs[0].joints[0]: node " + std::to_string(bone(HumanBone::Spine))));
    // The mesh's node (the last, after the joints) is no joint of the skeleton.
    Glb mesh = vrm0();
    const int meshNode = static_cast<int>(hairy().skeleton.joints.size());
    mesh.json["extensions"]["VRM"]["secondaryAnimation"]["boneGroups"][0]["bones"][0] = meshNode;
    EXPECT_THAT(refusal(mesh), HasSubstr("is not a joint of the skeleton"));
    Glb group = vrm1();
    group.json["extensions"]["VRMC_springBone"]["springs"][0]["colliderGroups"] = {3};
    EXPECT_THAT(refusal(group), HasSubstr("springs[0].colliderGroups[0]: names no collider group of the file"));
}

}  // namespace
}  // namespace fa
