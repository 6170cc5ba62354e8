// The exporter's edit of a glTF document (engine/avatar/export/avatar_export.h): the bake against skinning
// worked out here from the files' own bytes (not through the loader), the inverse bind matrices,
// what is carried untouched, the VRM parts and the licence refusals. The files are the project's
// GLB writer's presets, edited here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "avatar_export.h"
#include "avatar_gltf.h"
#include "glb_writer.h"
#include "avatar_source.h"
#include "procedural_avatar.h"
#include "spring_avatar.h"
#include "spring_vrm.h"
#include "test_support.h"
#include "vrm1_avatar.h"

namespace fa {
namespace {

using Json = nlohmann::json;
using namespace testing_support;

constexpr double kArmStretch = 1.1;

// Made once (the build's preset .glb, or the preset made anew where there is none).
const Avatar& maleAvatar() {
    static const Avatar a = resolveAvatar("SA_male");
    return a;
}
Glb saMale() {
    static const Glb g = splitGlb(formatGlb(maleAvatar()));
    return g;
}
Glb vrm1(const std::string& modification = "allowModification") {
    static const Glb base = testing_support::vrm1Avatar();
    Glb g = base;
    Json& meta = g.json["extensions"]["VRMC_vrm"]["meta"];
    if (modification.empty()) meta.erase("modification");
    else meta["modification"] = modification;
    return g;
}
// VRM 0.x: SA_male with one strand of hair on a bone group, a sphere collider on the head.
Glb vrm0() {
    static const Glb g = [] {
        Avatar a = maleAvatar();
        testing_support::addHair(a, {.strands = 1, .jointsPerStrand = 2, .colliders = 1});
        return testing_support::vrm0WithSprings(a, {static_cast<int>(a.skeleton.joints.size()) - 2});
    }();
    return g;
}

double chain(const Skeleton& s, HumanBone a, HumanBone b, HumanBone c) {
    return glm::distance(restPosition(s, a), restPosition(s, b)) + glm::distance(restPosition(s, b), restPosition(s, c));
}

// A user of the avatar's own size (uniform scale 1) whose arms are 10 % longer: only the arms
// stretch, every other bone keeps its length.
Profile longArms(const Skeleton& s) {
    Profile p;
    Measurements& m = p.measurements;
    m.eyeHeight = s.eyeHeight;
    m.armLengthLeft = kArmStretch * chain(s, HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand);
    m.armLengthRight = kArmStretch * chain(s, HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand);
    m.legLength = chain(s, HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot);
    m.shoulderWidth = glm::distance(restPosition(s, HumanBone::LeftUpperArm), restPosition(s, HumanBone::RightUpperArm));
    p.joints.leftShoulder = restPosition(s, HumanBone::LeftUpperArm);
    p.joints.rightShoulder = restPosition(s, HumanBone::RightUpperArm);
    return p;
}

struct Exported {
    Glb in, out;
    Avatar avatar;  // the source as the loader reads it
    FittedSkeleton fitted;
    ExportedAvatar result;
};

Exported exportOf(const Glb& in, const Profile* profile = nullptr) {
    Exported e;
    e.in = in;
    const AvatarSourceBytes source{joinGlb(in), "test.vrm", {}, true};
    e.avatar = parseAvatar(source.bytes, source.name, {}, true);
    e.fitted = fitSkeleton(e.avatar.skeleton, profile ? *profile : longArms(e.avatar.skeleton), ScalingMethod::Fitted);
    e.result = exportFittedAvatar(source, e.fitted, R"({"test": 1})");
    e.out = splitGlb(e.result.glb);
    return e;
}

// An accessor's floats (tightly packed, as the GLB writer and the exporter write them).
std::vector<float> floats(const Glb& g, int accessor) {
    const Json& a = g.json["accessors"][accessor];
    const Json& view = g.json["bufferViews"][a["bufferView"].get<int>()];
    const size_t n = a["count"].get<size_t>() * std::map<std::string, size_t>{{"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}}.at(a["type"]);
    std::vector<float> out(n);
    std::memcpy(out.data(), g.bin.data() + view.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0)), 4 * n);
    return out;
}
std::vector<std::uint16_t> ushorts(const Glb& g, int accessor) {
    const Json& a = g.json["accessors"][accessor];
    const Json& view = g.json["bufferViews"][a["bufferView"].get<int>()];
    std::vector<std::uint16_t> out(4 * a["count"].get<size_t>());
    std::memcpy(out.data(), g.bin.data() + view.value("byteOffset", size_t(0)), 2 * out.size());
    return out;
}
glm::dvec3 at(const std::vector<float>& v, size_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

// Every node's world matrix from the JSON's TRS, composed here.
std::vector<glm::dmat4> worlds(const Json& gltf) {
    const Json& nodes = gltf["nodes"];
    std::vector<glm::dmat4> local(nodes.size()), world(nodes.size());
    std::vector<int> parent(nodes.size(), -1);
    for (size_t n = 0; n < nodes.size(); ++n) {
        const Json& node = nodes[n];
        const Json t = node.value("translation", Json{0, 0, 0}), r = node.value("rotation", Json{0, 0, 0, 1}),
                   s = node.value("scale", Json{1, 1, 1});
        local[n] = glm::translate(glm::dmat4(1.0), glm::dvec3(t[0], t[1], t[2])) *
                   glm::mat4_cast(glm::dquat(r[3], r[0], r[1], r[2])) * glm::scale(glm::dmat4(1.0), glm::dvec3(s[0], s[1], s[2]));
        for (int c : node.value("children", Json::array())) parent[c] = static_cast<int>(n);
    }
    // formatGlb writes parents before children.
    for (size_t n = 0; n < nodes.size(); ++n) world[n] = parent[n] >= 0 ? world[parent[n]] * local[n] : local[n];
    return world;
}

struct Vertex {
    glm::dvec3 position, normal;
    int joint = -1;  // the one joint of weight 1, else -1
};
std::vector<Vertex> vertices(const Glb& g, int primitive) {
    const Json& attributes = g.json["meshes"][0]["primitives"][primitive]["attributes"];
    const std::vector<float> p = floats(g, attributes["POSITION"]), n = floats(g, attributes["NORMAL"]),
                             w = floats(g, attributes["WEIGHTS_0"]);
    const std::vector<std::uint16_t> j = ushorts(g, attributes["JOINTS_0"]);
    std::vector<Vertex> out(p.size() / 3);
    for (size_t i = 0; i < out.size(); ++i) {
        out[i].position = at(p, i);
        out[i].normal = at(n, i);
        for (int k = 0; k < 4; ++k)
            if (w[4 * i + k] > 0.9999f) out[i].joint = j[4 * i + k];
    }
    return out;
}

// The stretch of a bone of length `from` -> `to`, along itself, as skinning.h applies it.
glm::dmat3 stretch(const glm::dvec3& axis, double f) { return glm::dmat3(1.0) + (f - 1) * glm::outerProduct(axis, axis); }

TEST(AvatarExport, AVertexBoundToOneJointMovesWithItRigidlyOrStretchedAlongItsBone) {
    const Exported e = exportOf(saMale());
    const std::vector<glm::dmat4> was = worlds(e.in.json), now = worlds(e.out.json);
    const Skeleton& s = e.avatar.skeleton;  // formatGlb: node i is joint i
    const int head = s.bone[index(HumanBone::Head)], hand = s.bone[index(HumanBone::LeftHand)],
              forearm = s.bone[index(HumanBone::LeftLowerArm)];
    const glm::dvec3 bone = glm::dvec3(was[hand][3] - was[forearm][3]);
    const double f = glm::length(glm::dvec3(now[hand][3] - now[forearm][3])) / glm::length(bone);
    EXPECT_NEAR(f, kArmStretch, 1e-4);
    int rigid = 0, stretched = 0;
    for (size_t p = 0; p < e.in.json["meshes"][0]["primitives"].size(); ++p) {
        const std::vector<Vertex> a = vertices(e.in, static_cast<int>(p)), b = vertices(e.out, static_cast<int>(p));
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) {
            const int j = a[i].joint;
            const glm::dvec3 from = a[i].position - glm::dvec3(was[j < 0 ? 0 : j][3]), to = b[i].position - glm::dvec3(now[j < 0 ? 0 : j][3]);
            if (j == head || j == hand) {
                EXPECT_LT(glm::length(to - from), 1e-5) << "joint " << j << " vertex " << i;
                EXPECT_LT(glm::length(b[i].normal - glm::normalize(a[i].normal)), 1e-5);
                ++rigid;
            } else if (j == forearm) {
                EXPECT_LT(glm::length(to - stretch(glm::normalize(bone), f) * from), 1e-5) << "vertex " << i;
                // Normals of a stretched bone: the inverse transpose, renormalised.
                const glm::dvec3 n = glm::normalize(glm::inverse(stretch(glm::normalize(bone), f)) * a[i].normal);
                EXPECT_LT(glm::length(b[i].normal - n), 1e-5);
                ++stretched;
            }
        }
    }
    EXPECT_GT(rigid, 20);
    EXPECT_GT(stretched, 20);
}

TEST(AvatarExport, NormalsStayUnitAndTurnWhereTheFileRestsOffItsBindPose) {
    // vrm1Avatar's nodes are turned 180 degrees about +Y from its bind pose.
    const Exported e = exportOf(vrm1());
    const glm::dmat3 turn = glm::mat3_cast(glm::dquat(0, 0, 1, 0));
    int checked = 0;
    const std::vector<Vertex> a = vertices(e.in, 0), b = vertices(e.out, 0);
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(glm::length(b[i].normal), 1.0, 1e-6) << i;
        if (a[i].joint != e.avatar.skeleton.bone[index(HumanBone::Head)]) continue;
        EXPECT_LT(glm::length(b[i].normal - turn * glm::normalize(a[i].normal)), 1e-5) << i;
        ++checked;
    }
    EXPECT_GT(checked, 20);
    // Its morph target (1 cm along the bind pose's +x) turned and scaled with its vertices.
    const Json& target = e.out.json["meshes"][0]["primitives"][0]["targets"][0];
    const std::vector<float> d = floats(e.out, target["POSITION"]);
    for (size_t i = 0; i < a.size(); ++i) {
        if (a[i].joint == e.avatar.skeleton.bone[index(HumanBone::Head)]) {
            EXPECT_LT(glm::length(at(d, i) - e.fitted.uniformScale * turn * glm::dvec3(0.01, 0, 0)), 1e-7) << i;
        }
    }
    EXPECT_EQ(e.result.bakedMorphTargets, e.in.json["meshes"][0]["primitives"].size());
}

TEST(AvatarExport, InverseBindMatricesTimesTheNewJointWorldsAreIdentityAtRest) {
    for (const Glb& source : {saMale(), vrm1()}) {
        const Exported e = exportOf(source);
        const std::vector<glm::dmat4> world = worlds(e.out.json);
        const Json& skin = e.out.json["skins"][0];
        const std::vector<float> ibm = floats(e.out, skin["inverseBindMatrices"]);
        ASSERT_EQ(ibm.size(), 16 * skin["joints"].size());
        for (size_t k = 0; k < skin["joints"].size(); ++k) {
            glm::mat4 m;
            std::memcpy(&m[0][0], &ibm[16 * k], 64);
            const glm::dmat4 product = world[skin["joints"][k].get<int>()] * glm::dmat4(m);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-5) << "joint " << k;
        }
    }
}

TEST(AvatarExport, UnskinnedNodesMeshesImagesTexturesAndSamplersAreCarriedUnchanged) {
    Glb g = saMale();
    // A prop on its own node (no skin) sharing the body's first POSITION accessor, and an image
    // that no base colour uses (so nothing decodes it), on an emissive texture with a sampler.
    const int position = g.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    g.json["meshes"].push_back({{"name", "prop"}, {"primitives", {{{"attributes", {{"POSITION", position}}}}}}});
    g.json["nodes"].push_back({{"name", "prop"}, {"mesh", 1}, {"translation", {1.0, 0.0, 0.5}}});
    g.json["scenes"][0]["nodes"].push_back(g.json["nodes"].size() - 1);
    const std::string image = "\x89PNG not really an image, carried as bytes";
    while (g.bin.size() % 4) g.bin.push_back('\0');
    g.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", g.bin.size()}, {"byteLength", image.size()}});
    g.bin += image;
    while (g.bin.size() % 4) g.bin.push_back('\0');
    g.json["buffers"][0]["byteLength"] = g.bin.size();
    g.json["images"] = {{{"bufferView", g.json["bufferViews"].size() - 1}, {"mimeType", "image/png"}}};
    g.json["samplers"] = {{{"magFilter", 9728}, {"wrapS", 33071}}};
    g.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
    g.json["materials"][0]["emissiveTexture"] = {{"index", 0}};
    const Exported e = exportOf(g);
    for (const char* key : {"images", "textures", "samplers", "materials"}) EXPECT_EQ(e.out.json[key], g.json[key]) << key;
    EXPECT_EQ(e.out.json["nodes"].back(), g.json["nodes"].back());
    EXPECT_EQ(e.out.json["meshes"][1], g.json["meshes"][1]);
    EXPECT_EQ(floats(e.out, position), floats(g, position));
    const Json& view = e.out.json["bufferViews"][e.out.json["images"][0]["bufferView"].get<int>()];
    EXPECT_EQ(e.out.bin.substr(view["byteOffset"], view["byteLength"]), image);
}

TEST(AvatarExport, TheExtrasHoldTheFittedJointsWhichTheFileReloadsTo) {
    const Exported e = exportOf(saMale());
    const Json& extras = e.out.json["scenes"][0]["extras"]["fittedAvatars"];
    EXPECT_EQ(extras["test"], 1);
    const Avatar again = parseAvatar(e.result.glb, "again.glb", {}, true);
    const Vec3 hipsFitted = restPosition(e.fitted.skeleton, HumanBone::Hips), hipsAgain = restPosition(again.skeleton, HumanBone::Hips);
    const Json& hipsExtras = extras["joints"]["hips"];
    for (int b = 0; b < kHumanBoneCount; ++b) {
        const HumanBone bone = static_cast<HumanBone>(b);
        if (!e.fitted.skeleton.has(bone)) continue;
        const Vec3 want = restPosition(e.fitted.skeleton, bone) - hipsFitted;
        EXPECT_LT(glm::length(restPosition(again.skeleton, bone) - hipsAgain - want), 1e-5) << humanBoneName(bone);
        const Json& j = extras["joints"][humanBoneName(bone)];
        EXPECT_LT(glm::length(Vec3(j[0], j[1], j[2]) - Vec3(hipsExtras[0], hipsExtras[1], hipsExtras[2]) - want), 1e-6);
        EXPECT_EQ(extras["humanoid_nodes"][humanBoneName(bone)], e.avatar.skeleton.bone[b]);
    }
}

TEST(AvatarExport, VrmVersionsStayAndTheirLengthsScaleWithTheAvatar) {
    const Exported one = exportOf(vrm1(), nullptr);
    EXPECT_EQ(one.result.format, AvatarFormat::Vrm1);
    const Json& vrm = one.out.json["extensions"]["VRMC_vrm"];
    EXPECT_EQ(vrm["specVersion"], "1.0");
    EXPECT_FALSE(one.out.json["extensions"].contains("VRM"));
    EXPECT_EQ(vrm["meta"], one.in.json["extensions"]["VRMC_vrm"]["meta"]);
    EXPECT_EQ(vrm["humanoid"], one.in.json["extensions"]["VRMC_vrm"]["humanoid"]);
    // A user 10 % taller than the avatar's eyes: every length in a bone's frame 10 % longer.
    const Skeleton s = parseAvatar(joinGlb(vrm1()), "v.vrm", {}, true).skeleton;
    Profile taller = longArms(s);
    taller.measurements.eyeHeight *= 1.1;
    taller.joints.leftShoulder.y *= 1.1;
    taller.joints.rightShoulder.y *= 1.1;
    const Exported big = exportOf(vrm1(), &taller);
    const double u = big.fitted.uniformScale;
    EXPECT_NEAR(u, 1.1, 1e-9);
    const Json& springs = big.out.json["extensions"]["VRMC_springBone"];
    EXPECT_NEAR(springs["colliders"][0]["shape"]["sphere"]["radius"].get<double>(), 0.1 * u, 1e-12);
    EXPECT_NEAR(springs["colliders"][1]["shape"]["capsule"]["tail"][0].get<double>(), 0.1 * u, 1e-12);
    EXPECT_NEAR(springs["springs"][0]["joints"][0]["hitRadius"].get<double>(), 0.02 * u, 1e-12);
    EXPECT_NEAR(big.out.json["extensions"]["VRMC_vrm"]["lookAt"]["offsetFromHeadBone"][1].get<double>(),
                testing_support::kVrm1LookAtY * u, 1e-12);

    const Exported zero = exportOf(vrm0());
    EXPECT_EQ(zero.result.format, AvatarFormat::Vrm0);
    EXPECT_FALSE(zero.out.json["extensions"].contains("VRMC_vrm"));
    EXPECT_EQ(zero.out.json["extensions"]["VRM"]["humanoid"], zero.in.json["extensions"]["VRM"]["humanoid"]);
    EXPECT_NEAR(zero.out.json["extensions"]["VRM"]["secondaryAnimation"]["colliderGroups"][0]["colliders"][0]["radius"].get<double>(),
                0.09 * zero.fitted.uniformScale, 1e-12);
}

TEST(AvatarExport, ALicenceThatProhibitsModificationIsRefusedNamingItsField) {
    auto refusal = [](const Glb& g) { return inputErrorOf([&] { checkExportable({joinGlb(g), "a.vrm", {}, true}); }); };
    EXPECT_THAT(refusal(vrm1("prohibited")),
                HasSubstr("a.vrm: the avatar's licence prohibits modification (VRM 1.0 extensions.VRMC_vrm.meta.modification is \"prohibited\")"));
    EXPECT_THAT(refusal(vrm1("")), HasSubstr("meta.modification is absent, which VRM 1.0 takes as \"prohibited\""));
    EXPECT_EQ(checkExportable({joinGlb(vrm1("allowModificationRedistribution")), "a.vrm", {}, true}),
              AvatarFormat::Vrm1);
    Glb zero = vrm0();
    zero.json["extensions"]["VRM"]["meta"] = {{"licenseName", "CC_BY_NC_ND"}};
    EXPECT_THAT(refusal(zero), HasSubstr("VRM 0.x extensions.VRM.meta.licenseName is \"CC_BY_NC_ND\", no derivatives"));
    zero.json["extensions"]["VRM"]["meta"] = {{"licenseName", "Other"},
                                              {"otherLicenseUrl", "https://hub.vroid.com/license?modification=disallow&redistribution=allow"}};
    EXPECT_THAT(refusal(zero), HasSubstr("VRM 0.x extensions.VRM.meta.otherLicenseUrl says modification=disallow"));
    zero.json["extensions"]["VRM"]["meta"] = {{"licenseName", "Redistribution_Prohibited"}};
    EXPECT_EQ(checkExportable({joinGlb(zero), "a.vrm", {}, true}), AvatarFormat::Vrm0);
}

}  // namespace
}  // namespace fa
