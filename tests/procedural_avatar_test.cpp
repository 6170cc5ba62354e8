// make-avatar: the ten presets measure as §4.1 and their proportions say, the body mesh is a
// closed, skinned human shape, the proportions file refuses what it should, the .glb is glTF,
// and the verb behaves as cli.md says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command_support.h"
#include "atomic_file.h"
#include "avatar_gltf.h"
#include "avatar_source.h"
#include "error.h"
#include "glb_writer.h"
#include "procedural_avatar.h"
#include "test_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

Vec3 jointAt(const Skeleton& s, const std::string& name) {
    const std::vector<glm::dmat4> model = modelTransforms(s);
    for (size_t i = 0; i < s.joints.size(); ++i)
        if (s.joints[i].name == name) return Vec3(model[i][3]);
    ADD_FAILURE() << "no joint " << name;
    return Vec3(0.0);
}

int jointIndex(const Skeleton& s, const std::string& name) {
    for (size_t i = 0; i < s.joints.size(); ++i)
        if (s.joints[i].name == name) return static_cast<int>(i);
    return -1;
}

// Meshes take a second or two each: made once per test program.
const Avatar& meshed(const std::string& preset) {
    static std::map<std::string, Avatar> cache;
    auto it = cache.find(preset);
    if (it == cache.end()) it = cache.emplace(preset, makeProceduralAvatar(*presetProportions(preset), preset)).first;
    return it->second;
}

class EveryPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPreset, SkeletonMeasuresItsProportionsWithinAMillimetre) {
    const AvatarProportions p = *presetProportions(GetParam());
    const Skeleton s = makeProceduralSkeleton(p, GetParam());
    const Vec3 lArm = jointAt(s, "LeftArm"), rArm = jointAt(s, "RightArm");
    const Vec3 lUpLeg = jointAt(s, "LeftUpLeg"), rUpLeg = jointAt(s, "RightUpLeg");
    EXPECT_NEAR(glm::distance(lArm, rArm), p.shoulderWidth, kMm);
    EXPECT_NEAR(glm::distance(lUpLeg, rUpLeg), p.hipWidth, kMm);
    EXPECT_NEAR(lUpLeg.y, p.legLength, kMm);
    EXPECT_NEAR(rUpLeg.y, p.legLength, kMm);
    EXPECT_NEAR(s.eyeHeight, p.eyeHeight, kMm);
    EXPECT_EQ(s.eyeHeightSource, "eye bones");
    EXPECT_NEAR(jointAt(s, "LeftEye").y, p.eyeHeight, kMm);
    EXPECT_NEAR(jointAt(s, "RightEye").y, p.eyeHeight, kMm);
    EXPECT_NEAR(jointAt(s, "HeadTop_End").y, p.stature, kMm);
    EXPECT_NEAR(glm::distance(jointAt(s, "Neck"), jointAt(s, "Head")), p.neckLength, kMm);
    for (const char* side : {"Left", "Right"}) {
        const std::string lr = side;
        const Vec3 shoulder = jointAt(s, lr + "Arm"), elbow = jointAt(s, lr + "ForeArm"), wrist = jointAt(s, lr + "Hand");
        EXPECT_NEAR(glm::distance(shoulder, elbow), p.upperArmLength, kMm) << side;
        EXPECT_NEAR(glm::distance(elbow, wrist), p.forearmLength, kMm) << side;
        EXPECT_NEAR(glm::distance(wrist, jointAt(s, lr + "HandMiddle4")), p.handLength, kMm) << side;
        const Vec3 hip = jointAt(s, lr + "UpLeg"), knee = jointAt(s, lr + "Leg"), ankle = jointAt(s, lr + "Foot");
        EXPECT_NEAR(glm::distance(hip, knee) / glm::distance(knee, ankle), p.thighShinRatio, 1e-6) << side;
    }
    // The model-space convention: the hips over the origin, the right toward +X, T-pose arms
    // level, the toes forward (-Z).
    const Vec3 hips = jointAt(s, "Hips");
    EXPECT_NEAR(hips.x, 0, 1e-12);
    EXPECT_NEAR(hips.z, 0, 1e-12);
    EXPECT_GT(rArm.x, lArm.x);
    EXPECT_NEAR(jointAt(s, "LeftHand").y, lArm.y, 1e-12);
    EXPECT_LT(jointAt(s, "LeftToe_End").z, jointAt(s, "LeftFoot").z);
    EXPECT_LT(jointAt(s, "LeftEye").z, jointAt(s, "Head").z);
}

TEST_P(EveryPreset, HasEveryHumanoidBoneAndMixamoNames) {
    const Skeleton s = makeProceduralSkeleton(*presetProportions(GetParam()), GetParam());
    EXPECT_EQ(s.joints.size(), 67u);
    for (int b = 0; b < kHumanBoneCount; ++b) {
        const HumanBone bone = static_cast<HumanBone>(b);
        EXPECT_TRUE(s.has(bone)) << humanBoneName(bone);  // the optional ones too
    }
    std::set<std::string> names;
    for (size_t i = 0; i < s.joints.size(); ++i) {
        names.insert(s.joints[i].name);
        EXPECT_LT(s.joints[i].parent, static_cast<int>(i));
        EXPECT_EQ(s.joints[i].rotation, Quat(1, 0, 0, 0));
    }
    EXPECT_EQ(names.size(), s.joints.size());
    for (const char* n : {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "HeadTop_End", "LeftEye", "RightEye",
                          "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftHandThumb1", "LeftHandThumb4",
                          "LeftHandIndex1", "LeftHandMiddle4", "LeftHandRing2", "LeftHandPinky3", "RightHandPinky4",
                          "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "LeftToe_End", "RightToe_End"})
        EXPECT_TRUE(names.count(n)) << n;
    EXPECT_EQ(s.joints[s.bone[index(HumanBone::LeftUpperArm)]].name, "LeftArm");
    EXPECT_EQ(s.joints[s.bone[index(HumanBone::Chest)]].name, "Spine1");
    EXPECT_EQ(s.joints[s.bone[index(HumanBone::RightToes)]].name, "RightToeBase");
}

INSTANTIATE_TEST_SUITE_P(Presets, EveryPreset, ::testing::ValuesIn(presetNames()),
                         [](const auto& info) { return info.param; });

TEST(Presets, TenNamesAndNoOthers) {
    EXPECT_EQ(presetNames().size(), 10u);
    for (const std::string& n : presetNames()) EXPECT_TRUE(presetProportions(n)) << n;
    for (const char* bad : {"SA", "sa_male", "SA_males", "X_SA_male", "SA_other", ""})
        EXPECT_FALSE(presetProportions(bad)) << bad;
}

TEST(Presets, StandardAvatarFollowsTheVitruvianMan) {
    for (const char* name : {"SA_male", "SA_female"}) {
        const AvatarProportions p = *presetProportions(name);
        // Shoulders a quarter of the stature across the outside: joints H/5 apart, each
        // deltoid H/40 thick; the navel (0.09 H above the hip joints) at 1/phi of the stature.
        EXPECT_NEAR(p.shoulderWidth + 2 * p.stature / 40, p.stature / 4, 1e-12) << name;
        EXPECT_NEAR((p.legLength + 0.09 * p.stature) / p.stature, 2 / (1 + std::sqrt(5.0)), 1e-12) << name;
    }
    EXPECT_DOUBLE_EQ(presetProportions("SA_male")->stature, 1.75);
    EXPECT_DOUBLE_EQ(presetProportions("SA_female")->stature, 1.63);
}

TEST(Presets, NarrowStandardWideShoulders) {
    for (const char* g : {"_male", "_female"}) {
        const std::string gender = g;
        const AvatarProportions n = *presetProportions("N_SA" + gender), sa = *presetProportions("SA" + gender),
                                w = *presetProportions("W_SA" + gender);
        const auto width = [&](const AvatarProportions& p) {
            const Skeleton s = makeProceduralSkeleton(p, "x");
            return glm::distance(jointAt(s, "LeftArm"), jointAt(s, "RightArm"));
        };
        EXPECT_LT(width(n) + 0.02, width(sa)) << gender;
        EXPECT_LT(width(sa) + 0.02, width(w)) << gender;
        EXPECT_NEAR(width(n) / width(sa), 0.85, 1e-9);
        EXPECT_NEAR(width(w) / width(sa), 1.15, 1e-9);
        // Only the shoulders differ.
        EXPECT_EQ(n.legLength, sa.legLength);
        EXPECT_EQ(w.eyeHeight, sa.eyeHeight);
    }
}

TEST(Presets, LongAndShortLegsAtTheSameStatureAndEyeHeight) {
    for (const char* g : {"_male", "_female"}) {
        const std::string gender = g;
        const Skeleton l = makeProceduralSkeleton(*presetProportions("L_LA" + gender), "l");
        const Skeleton sa = makeProceduralSkeleton(*presetProportions("SA" + gender), "sa");
        const Skeleton sh = makeProceduralSkeleton(*presetProportions("S_LA" + gender), "s");
        const auto leg = [&](const Skeleton& s) { return jointAt(s, "LeftUpLeg").y; };
        const auto torso = [&](const Skeleton& s) { return jointAt(s, "LeftArm").y - jointAt(s, "LeftUpLeg").y; };
        EXPECT_GT(leg(l), leg(sa) + 0.05) << gender;
        EXPECT_GT(leg(sa), leg(sh) + 0.05) << gender;
        EXPECT_NEAR(l.eyeHeight, sa.eyeHeight, 0.01) << gender;
        EXPECT_NEAR(sh.eyeHeight, sa.eyeHeight, 0.01) << gender;
        EXPECT_NEAR(jointAt(l, "HeadTop_End").y, jointAt(sa, "HeadTop_End").y, kMm);
        // The upper body takes up the difference.
        EXPECT_NEAR(torso(l) + leg(l), torso(sa) + leg(sa), kMm);
        EXPECT_LT(torso(l), torso(sa));
        EXPECT_GT(torso(sh), torso(sa));
    }
}

// ---- The mesh and its .glb ------------------------------------------------------------
// The checks of a meshed preset, run together by Meshed below.

std::uint32_t u32At(const std::string& s, size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
    return v;
}

void RestPoseJointTimesInverseBindIsIdentity(const std::string& preset) {
    SCOPED_TRACE("RestPoseJointTimesInverseBindIsIdentity");
    const Avatar& a = meshed(preset);
    const std::vector<glm::dmat4> model = modelTransforms(a.skeleton);
    ASSERT_EQ(a.inverseBind.size(), model.size());
    for (size_t j = 0; j < model.size(); ++j) {
        const glm::dmat4 m = model[j] * a.inverseBind[j];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], c == r ? 1.0 : 0.0, 1e-12) << a.skeleton.joints[j].name;
    }
}

void WeightsSumToOneOnValidJointsAndNormalsAreUnit(const std::string& preset) {
    SCOPED_TRACE("WeightsSumToOneOnValidJointsAndNormalsAreUnit");
    const Avatar& a = meshed(preset);
    size_t triangles = 0;
    for (const AvatarPrimitive& p : a.primitives) {
        triangles += p.indices.size() / 3;
        for (std::uint32_t i : p.indices) ASSERT_LT(i, p.vertices.size());
        for (const AvatarVertex& v : p.vertices) {
            float sum = 0;
            std::set<int> used;
            for (int k = 0; k < 4; ++k) {
                ASSERT_LT(v.joints[k], a.skeleton.joints.size());
                ASSERT_GE(v.weights[k], 0.0f);
                sum += v.weights[k];
                if (v.weights[k] > 0) {
                    EXPECT_TRUE(used.insert(v.joints[k]).second) << "a joint twice in one vertex";
                } else {
                    EXPECT_EQ(v.joints[k], 0) << "an unused slot names a joint";
                }
            }
            ASSERT_NEAR(sum, 1.0f, 1e-6f);
            ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        }
    }
    EXPECT_GE(triangles, 10000u);
    EXPECT_LE(triangles, 40000u);
}

// The mesh is one closed surface (welded at the material seams), facing out, with a human's
// volume: a 1.75 m adult displaces 60 to 90 litres.
void ClosedOutwardFacingAndOfHumanVolume(const std::string& preset) {
    SCOPED_TRACE("ClosedOutwardFacingAndOfHumanVolume");
    const Avatar& a = meshed(preset);
    std::map<std::array<float, 3>, int> weld;
    std::map<std::pair<int, int>, int> edges;
    double volume = 0;
    for (const AvatarPrimitive& p : a.primitives) {
        std::vector<int> id(p.vertices.size());
        for (size_t i = 0; i < p.vertices.size(); ++i) {
            const glm::vec3& x = p.vertices[i].position;
            id[i] = weld.emplace(std::array<float, 3>{x.x, x.y, x.z}, static_cast<int>(weld.size())).first->second;
        }
        for (size_t t = 0; t < p.indices.size(); t += 3) {
            const glm::dvec3 v0(p.vertices[p.indices[t]].position), v1(p.vertices[p.indices[t + 1]].position),
                v2(p.vertices[p.indices[t + 2]].position);
            volume += glm::dot(v0, glm::cross(v1, v2)) / 6;
            for (int e = 0; e < 3; ++e) {
                const int u = id[p.indices[t + e]], v = id[p.indices[t + (e + 1) % 3]];
                ++edges[{std::min(u, v), std::max(u, v)}];
            }
        }
    }
    size_t open = 0, crowded = 0;
    for (const auto& [edge, count] : edges) {
        open += count == 1;
        crowded += count > 2;
    }
    EXPECT_EQ(open, 0u) << "edges with one triangle: holes";
    EXPECT_LT(crowded, edges.size() / 1000) << "edges shared by more than two triangles";
    const double s = presetProportions(preset)->stature / 1.75;
    EXPECT_GT(volume, 0.045 * s * s * s) << "litres: " << volume * 1000;
    EXPECT_LT(volume, 0.095 * s * s * s) << "litres: " << volume * 1000;
}

void BoundsMatchTheProportionsAndTheFaceLooksForward(const std::string& preset) {
    SCOPED_TRACE("BoundsMatchTheProportionsAndTheFaceLooksForward");
    const Avatar& a = meshed(preset);
    const AvatarProportions p = *presetProportions(preset);
    glm::vec3 lo(1e9f), hi(-1e9f);
    float faceFront = 1e9f;
    const Vec3 head = jointAt(a.skeleton, "Head"), eye = jointAt(a.skeleton, "LeftEye");
    for (const AvatarPrimitive& prim : a.primitives)
        for (const AvatarVertex& v : prim.vertices) {
            lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
            if (v.position.y > head.y - 0.03 && std::abs(v.position.x) < 0.03) faceFront = std::min(faceFront, v.position.z);
        }
    EXPECT_NEAR(lo.y, 0, 2 * kMm) << "soles on the floor";
    EXPECT_NEAR(hi.y, p.stature, 5 * kMm) << "top of the head";
    const double fingertip = jointAt(a.skeleton, "RightHandMiddle4").x;
    EXPECT_NEAR(hi.x, fingertip, 5 * kMm) << "arm span";
    EXPECT_NEAR(lo.x, -fingertip, 5 * kMm) << "arm span";
    EXPECT_NEAR(lo.z, jointAt(a.skeleton, "LeftToe_End").z, 5 * kMm) << "toes";
    // A nose: the face reaches well in front of the eyes, which are in front of the head joint.
    EXPECT_LT(faceFront, eye.z - 0.025);
    EXPECT_LT(eye.z, head.z - 0.06);
}

void WeightsFollowTheLimbsAndBlendAcrossTheJoints(const std::string& preset) {
    SCOPED_TRACE("WeightsFollowTheLimbsAndBlendAcrossTheJoints");
    const Avatar& a = meshed(preset);
    const Skeleton& s = a.skeleton;
    const int upper = jointIndex(s, "LeftArm"), fore = jointIndex(s, "LeftForeArm");
    const int thigh = jointIndex(s, "LeftUpLeg"), shin = jointIndex(s, "LeftLeg");
    const Vec3 elbow = jointAt(s, "LeftForeArm"), knee = jointAt(s, "LeftLeg"), wrist = jointAt(s, "LeftHand");
    const double sw = glm::distance(jointAt(s, "LeftArm"), jointAt(s, "RightArm"));
    int blendedElbow = 0, elbowVertices = 0, blendedKnee = 0, kneeVertices = 0;
    for (const AvatarPrimitive& prim : a.primitives)
        for (const AvatarVertex& v : prim.vertices) {
            auto weightOf = [&](int joint) {
                float w = 0;
                for (int k = 0; k < 4; ++k) w += v.joints[k] == joint ? v.weights[k] : 0.0f;
                return w;
            };
            const Vec3 x(v.position);
            // At the elbow and the knee both bones share the vertex.
            if (std::abs(x.x - elbow.x) < 0.004 && glm::distance(x, elbow) < 0.08) {
                ++elbowVertices;
                blendedElbow += weightOf(upper) > 0.2f && weightOf(fore) > 0.2f;
            }
            if (std::abs(x.y - knee.y) < 0.004 && glm::distance(x, knee) < 0.1) {
                ++kneeVertices;
                blendedKnee += weightOf(thigh) > 0.2f && weightOf(shin) > 0.2f;
            }
            // Away from the joints one bone has it all: mid-forearm.
            if (std::abs(x.x - 0.5 * (elbow.x + wrist.x)) < 0.004 && glm::distance(x, 0.5 * (elbow + wrist)) < 0.08) {
                EXPECT_GT(weightOf(fore), 0.95f);
            }
            // The middle of the torso follows no limb.
            if (std::abs(x.x) < 0.2 * sw && x.y > knee.y + 0.5 && x.y < elbow.y - 0.15) {
                EXPECT_LT(weightOf(upper) + weightOf(fore) + weightOf(thigh) + weightOf(shin), 0.05f);
            }
        }
    EXPECT_GT(elbowVertices, 10);
    EXPECT_GT(kneeVertices, 10);
    EXPECT_GT(blendedElbow, 0.8 * elbowVertices);
    EXPECT_GT(blendedKnee, 0.8 * kneeVertices);
}

// Bending the elbow a right angle keeps the elbow's flesh around the joint: no vertex of the
// elbow region falls into it (linear blend skinning thins a bent joint; it must not collapse).
void ABentElbowKeepsItsShape(const std::string& preset) {
    SCOPED_TRACE("ABentElbowKeepsItsShape");
    const Avatar& a = meshed(preset);
    Skeleton posed = a.skeleton;
    const int fore = jointIndex(posed, "LeftForeArm");
    posed.joints[fore].rotation = glm::angleAxis(glm::radians(90.0), Vec3(0, 1, 0));
    const std::vector<glm::dmat4> model = modelTransforms(posed);
    const Vec3 elbow(model[fore][3]);
    int near = 0;
    for (const AvatarPrimitive& prim : a.primitives)
        for (const AvatarVertex& v : prim.vertices) {
            const Vec3 rest(v.position);
            if (glm::distance(rest, elbow) > 0.05) continue;
            glm::dmat4 m(0.0);
            for (int k = 0; k < 4; ++k) m += double(v.weights[k]) * model[v.joints[k]] * a.inverseBind[v.joints[k]];
            const Vec3 moved(m * glm::dvec4(rest, 1.0));
            EXPECT_GT(glm::distance(moved, elbow), 0.5 * glm::distance(rest, elbow));
            ++near;
        }
    EXPECT_GT(near, 20);
}

void FourMaterials(const std::string& preset) {
    SCOPED_TRACE("FourMaterials");
    const Avatar& a = meshed(preset);
    std::vector<std::string> names;
    for (const AvatarMaterial& m : a.materials) names.push_back(m.name);
    EXPECT_THAT(names, ::testing::ElementsAre("skin", "shirt", "trousers", "dark"));
    ASSERT_EQ(a.primitives.size(), 4u);
    for (const AvatarPrimitive& p : a.primitives) EXPECT_GT(p.indices.size(), 300u);
}

void GlbHasTheExpectedAccessors(const std::string& preset) {
    SCOPED_TRACE("GlbHasTheExpectedAccessors");
    const Avatar& a = meshed(preset);
    const std::string glb = formatGlb(a);
    ASSERT_GT(glb.size(), 28u);
    EXPECT_EQ(glb.substr(0, 4), "glTF");
    EXPECT_EQ(u32At(glb, 4), 2u);
    EXPECT_EQ(u32At(glb, 8), glb.size());
    const std::uint32_t jsonLength = u32At(glb, 12);
    EXPECT_EQ(jsonLength % 4, 0u);
    EXPECT_EQ(u32At(glb, 16), 0x4E4F534Au);  // JSON
    const size_t binAt = 20 + jsonLength;
    ASSERT_LE(binAt + 8, glb.size());
    const std::uint32_t binLength = u32At(glb, binAt);
    EXPECT_EQ(binLength % 4, 0u);
    EXPECT_EQ(u32At(glb, binAt + 4), 0x004E4942u);  // BIN
    EXPECT_EQ(binAt + 8 + binLength, glb.size());

    const nlohmann::json j = nlohmann::json::parse(glb.substr(20, jsonLength));
    EXPECT_EQ(j["asset"]["version"], "2.0");
    EXPECT_EQ(j["buffers"][0]["byteLength"], binLength);
    for (const auto& view : j["bufferViews"]) {
        EXPECT_EQ(view["byteOffset"].get<size_t>() % 4, 0u);
        EXPECT_LE(view["byteOffset"].get<size_t>() + view["byteLength"].get<size_t>(), binLength);
    }
    const size_t joints = a.skeleton.joints.size();
    EXPECT_EQ(j["nodes"].size(), joints + 1);
    EXPECT_EQ(j["skins"][0]["joints"].size(), joints);
    EXPECT_EQ(j["skins"][0]["skeleton"], 0);
    EXPECT_EQ(j["accessors"][j["skins"][0]["inverseBindMatrices"].get<int>()]["count"], joints);
    EXPECT_EQ(j["nodes"][0]["name"], "Hips");
    const auto& prims = j["meshes"][0]["primitives"];
    ASSERT_EQ(prims.size(), a.primitives.size());
    for (size_t i = 0; i < prims.size(); ++i) {
        const auto& attr = prims[i]["attributes"];
        const auto& pos = j["accessors"][attr["POSITION"].get<int>()];
        EXPECT_EQ(pos["count"], a.primitives[i].vertices.size());
        EXPECT_EQ(pos["min"].size(), 3u);
        EXPECT_EQ(pos["max"].size(), 3u);
        EXPECT_EQ(j["accessors"][attr["JOINTS_0"].get<int>()]["componentType"], 5123);
        EXPECT_EQ(j["accessors"][attr["WEIGHTS_0"].get<int>()]["componentType"], 5126);
        EXPECT_EQ(j["accessors"][attr["NORMAL"].get<int>()]["count"], a.primitives[i].vertices.size());
        EXPECT_EQ(j["accessors"][prims[i]["indices"].get<int>()]["count"], a.primitives[i].indices.size());
        EXPECT_EQ(j["materials"][prims[i]["material"].get<int>()]["name"], a.materials[a.primitives[i].material].name);
    }
}

// What make-avatar writes, the project's own glTF reader reads back as the same avatar.
void GlbReadsBackThroughTheAvatarLoader(const std::string& preset) {
    SCOPED_TRACE("GlbReadsBackThroughTheAvatarLoader");
    const Avatar& a = meshed(preset);
    const Avatar b = parseAvatar(formatGlb(a), preset + ".glb", "", true);
    ASSERT_EQ(b.skeleton.joints.size(), a.skeleton.joints.size());
    const std::vector<glm::dmat4> ma = modelTransforms(a.skeleton), mb = modelTransforms(b.skeleton);
    for (size_t j = 0; j < ma.size(); ++j)
        EXPECT_LT(glm::distance(Vec3(ma[j][3]), Vec3(mb[j][3])), 1e-5) << a.skeleton.joints[j].name;
    for (int bone = 0; bone < kHumanBoneCount; ++bone) EXPECT_EQ(a.skeleton.bone[bone], b.skeleton.bone[bone]) << bone;
    EXPECT_NEAR(b.skeleton.eyeHeight, a.skeleton.eyeHeight, 1e-5);
    EXPECT_EQ(b.skeleton.eyeHeightSource, "eye bones");
    size_t ta = 0, tb = 0;
    for (const auto& p : a.primitives) ta += p.indices.size();
    for (const auto& p : b.primitives) tb += p.indices.size();
    EXPECT_EQ(ta, tb);
}

// Every check of the mesh on one avatar: making one takes a second or two, and ctest runs each
// test in a process of its own.
class Meshed : public ::testing::TestWithParam<std::string> {};

TEST_P(Meshed, BodyMeshSkinAndGlb) {
    RestPoseJointTimesInverseBindIsIdentity(GetParam());
    WeightsSumToOneOnValidJointsAndNormalsAreUnit(GetParam());
    ClosedOutwardFacingAndOfHumanVolume(GetParam());
    BoundsMatchTheProportionsAndTheFaceLooksForward(GetParam());
    WeightsFollowTheLimbsAndBlendAcrossTheJoints(GetParam());
    ABentElbowKeepsItsShape(GetParam());
    FourMaterials(GetParam());
    GlbHasTheExpectedAccessors(GetParam());
    GlbReadsBackThroughTheAvatarLoader(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Presets, Meshed, ::testing::Values("SA_male", "L_LA_female"),
                         [](const auto& info) { return info.param; });

// The writer on a small avatar of its own, with what the presets lack: a rotated joint and a
// textured material.
TEST(Glb, WritesRotationsTexturesAndInverseBindsOfAnyAvatar) {
    Avatar a;
    a.name = "tiny";
    SkeletonJoint root{"Root", -1, Vec3(0, 1, 0)}, child{"Child", 0, Vec3(0, 0.5, 0)};
    child.rotation = glm::angleAxis(0.5, Vec3(0, 0, 1));
    a.skeleton.joints = {root, child};
    for (const glm::dmat4& m : modelTransforms(a.skeleton)) a.inverseBind.push_back(glm::inverse(m));
    AvatarPrimitive prim;
    for (int i = 0; i < 3; ++i) {
        AvatarVertex v;
        v.position = glm::vec3(i == 1, 1 + 0.5f * (i == 2), 0);
        v.normal = glm::vec3(0, 0, 2);  // written unit length
        v.uv = glm::vec2(i * 0.5f, 0);
        v.joints = glm::u16vec4(i == 2 ? 1 : 0, 0, 0, 0);
        prim.vertices.push_back(v);
        prim.indices.push_back(i);
    }
    prim.material = 0;
    a.primitives.push_back(prim);
    AvatarMaterial painted;
    painted.name = "painted";
    painted.baseColor = glm::vec4(1, 0.5f, 0.25f, 1);
    painted.baseColorTexture = 0;
    a.materials.push_back(painted);
    a.textures.push_back({2, 2, std::vector<std::uint8_t>(16, 200)});

    const std::string glb = formatGlb(a);
    ASSERT_EQ(glb.substr(0, 4), "glTF");
    ASSERT_EQ(u32At(glb, 8), glb.size());
    const std::uint32_t jsonLength = u32At(glb, 12);
    const nlohmann::json j = nlohmann::json::parse(glb.substr(20, jsonLength));
    const std::string bin = glb.substr(20 + jsonLength + 8);
    EXPECT_EQ(j["nodes"].size(), 3u);
    EXPECT_EQ(j["nodes"][0]["children"], nlohmann::json::array({1}));
    EXPECT_NEAR(j["nodes"][1]["rotation"][2].get<double>(), std::sin(0.25), 1e-12);
    EXPECT_NEAR(j["nodes"][1]["rotation"][3].get<double>(), std::cos(0.25), 1e-12);
    const auto& attr = j["meshes"][0]["primitives"][0]["attributes"];
    ASSERT_TRUE(attr.contains("TEXCOORD_0"));
    EXPECT_EQ(j["accessors"][j["meshes"][0]["primitives"][0]["indices"].get<int>()]["componentType"], 5123);
    EXPECT_EQ(j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"], 0);
    ASSERT_EQ(j["images"].size(), 1u);
    EXPECT_EQ(j["images"][0]["mimeType"], "image/png");
    const auto& imageView = j["bufferViews"][j["images"][0]["bufferView"].get<int>()];
    EXPECT_EQ(bin.substr(imageView["byteOffset"].get<size_t>(), 4), "\x89PNG");
    // The inverse bind matrices as written, column-major.
    const auto& ibm = j["accessors"][j["skins"][0]["inverseBindMatrices"].get<int>()];
    const size_t at = j["bufferViews"][ibm["bufferView"].get<int>()]["byteOffset"].get<size_t>();
    for (int joint = 0; joint < 2; ++joint)
        for (int k = 0; k < 16; ++k) {
            float f;
            const std::uint32_t bits = u32At(bin, at + 4 * (16 * joint + k));
            std::memcpy(&f, &bits, 4);
            EXPECT_FLOAT_EQ(f, static_cast<float>(a.inverseBind[joint][k / 4][k % 4]));
        }
    const auto& normal = j["accessors"][attr["NORMAL"].get<int>()];
    const size_t n = j["bufferViews"][normal["bufferView"].get<int>()]["byteOffset"].get<size_t>();
    float z;
    const std::uint32_t bits = u32At(bin, n + 8);
    std::memcpy(&z, &bits, 4);
    EXPECT_FLOAT_EQ(z, 1.0f);

    a.primitives[0].vertices[0].joints[0] = 7;
    EXPECT_THROW(formatGlb(a), std::invalid_argument);
}

// ---- The proportions file -------------------------------------------------------------

// A preset as verbs resolve it comes from the .glb the build made (avatar_source.cpp), with
// make-avatar's own skeleton: the same avatar as made anew, its mesh to a float's rounding.
TEST(Presets, TheBuiltGlbGivesTheSameAvatarAsMakingItAnew) {
    const fs::path built = fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "assets" / "avatars" / "N_SA_female.glb";
    ASSERT_TRUE(fs::exists(built)) << built << ": the build makes the presets (app/CMakeLists.txt)";
    const Avatar resolved = resolveAvatar("N_SA_female");
    const Avatar made = makeProceduralAvatar(*presetProportions("N_SA_female"), "N_SA_female");
    EXPECT_EQ(resolved.name, "N_SA_female");
    ASSERT_EQ(resolved.skeleton.joints.size(), made.skeleton.joints.size());
    for (size_t j = 0; j < made.skeleton.joints.size(); ++j) {
        EXPECT_EQ(resolved.skeleton.joints[j].translation, made.skeleton.joints[j].translation) << j;
        EXPECT_EQ(resolved.skeleton.joints[j].rotation, made.skeleton.joints[j].rotation) << j;
        EXPECT_EQ(resolved.inverseBind[j], made.inverseBind[j]) << j;
    }
    EXPECT_EQ(resolved.skeleton.eyeHeight, made.skeleton.eyeHeight);
    ASSERT_EQ(resolved.primitives.size(), made.primitives.size());
    for (size_t p = 0; p < made.primitives.size(); ++p) {
        ASSERT_EQ(resolved.primitives[p].vertices.size(), made.primitives[p].vertices.size()) << p;
        EXPECT_EQ(resolved.primitives[p].indices, made.primitives[p].indices) << p;
        for (size_t v = 0; v < made.primitives[p].vertices.size(); ++v) {
            const AvatarVertex &a = resolved.primitives[p].vertices[v], &b = made.primitives[p].vertices[v];
            ASSERT_LT(glm::length(a.position - b.position), 1e-6f) << p << " " << v;
            ASSERT_EQ(a.joints, b.joints) << p << " " << v;
        }
    }
    ASSERT_EQ(resolved.materials.size(), made.materials.size());
    for (size_t m = 0; m < made.materials.size(); ++m) EXPECT_EQ(resolved.materials[m].name, made.materials[m].name);
}

TEST(ProportionsFile, EmptyObjectIsTheStandardMale) {
    const AvatarProportions p = parseProportions("{}", "p.json"), sa = *presetProportions("SA_male");
    for (const ProportionField& f : proportionFields()) EXPECT_EQ(p.*f.member, sa.*f.member) << f.key;
}

TEST(ProportionsFile, GenderAndStatureChooseTheDefaults) {
    const AvatarProportions f = parseProportions(R"({"gender": "female"})", "p.json");
    EXPECT_EQ(f.gender, BodyGender::Female);
    EXPECT_EQ(f.shoulderWidth, presetProportions("SA_female")->shoulderWidth);
    const AvatarProportions tall = parseProportions(R"({"stature": 1.90, "shoulder_width": 0.41})", "p.json");
    EXPECT_NEAR(tall.legLength, 1.90 / 1.75 * presetProportions("SA_male")->legLength, 1e-12);
    EXPECT_EQ(tall.shoulderWidth, 0.41);
    const Skeleton s = makeProceduralSkeleton(tall, "tall");
    EXPECT_NEAR(glm::distance(jointAt(s, "LeftArm"), jointAt(s, "RightArm")), 0.41, kMm);
    EXPECT_NEAR(jointAt(s, "HeadTop_End").y, 1.90, kMm);
}

TEST(ProportionsFile, BadFieldsAreRefusedByName) {
    auto refusal = [](const std::string& json) { return inputErrorOf([&] { parseProportions(json, "body.json"); }); };
    EXPECT_THAT(refusal(R"({"shoulder_width": "wide"})"), HasSubstr("body.json: shoulder_width: not a number"));
    EXPECT_THAT(refusal(R"({"shoulder_width": 5})"), HasSubstr("body.json: shoulder_width:"));
    EXPECT_THAT(refusal(R"({"leg_length": 1.3})"), HasSubstr("body.json: leg_length:"));
    EXPECT_THAT(refusal(R"({"upper_arm_girth": -0.3})"), HasSubstr("body.json: upper_arm_girth:"));
    EXPECT_THAT(refusal(R"({"thigh_shin_ratio": 0})"), HasSubstr("body.json: thigh_shin_ratio:"));
    EXPECT_THAT(refusal(R"({"stature": 9})"), HasSubstr("body.json: stature:"));
    EXPECT_THAT(refusal(R"({"eye_height": 1.74})"), HasSubstr("body.json: eye_height:"));
    EXPECT_THAT(refusal(R"({"gender": "robot"})"), HasSubstr("body.json: gender:"));
    EXPECT_THAT(refusal(R"({"sholder_width": 0.4})"), HasSubstr("body.json: sholder_width: not a proportions field"));
    EXPECT_THAT(refusal(R"({"hip_width": 0.34})"), HasSubstr("body.json: pelvis_width:"));
    EXPECT_THAT(refusal(R"([1, 2])"), HasSubstr("body.json: (top level): not a JSON object"));
    EXPECT_THAT(refusal(R"({"stature": )"), HasSubstr("body.json: not valid JSON"));
}

TEST(ProportionsFile, ReadFromDiskNamesTheFile) {
    const fs::path dir = fs::temp_directory_path() / ("fa_proportions_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "body.json";
    std::ofstream(file) << R"({"gender": "female", "leg_length": 0.9, "neck_girth": 0.31})";
    const AvatarProportions p = readProportions(file);
    EXPECT_EQ(p.legLength, 0.9);
    EXPECT_EQ(p.neckGirth, 0.31);
    EXPECT_EQ(p.gender, BodyGender::Female);
    EXPECT_THAT(inputErrorOf([&] { readProportions(dir / "missing.json"); }), HasSubstr("missing.json"));
    fs::remove_all(dir);
}

TEST(ProportionsFile, MakingAnAvatarChecksTheProportionsToo) {
    AvatarProportions p = *presetProportions("SA_male");
    p.neckLength = 0;
    EXPECT_THAT(inputErrorOf([&] { makeProceduralSkeleton(p, "mine"); }), HasSubstr("mine: neck_length:"));
}

// ---- The verb --------------------------------------------------------------------------

CommandResult run(const std::string& args, const fs::path& dir) { return runFittedAvatars(args, dir); }

class MakeAvatarVerb : public ScratchDirTest {};

TEST_F(MakeAvatarVerb, HelpListsThePresetsAndEveryField) {
    const CommandResult r = run("make-avatar --help", dir);
    EXPECT_EQ(r.status, 0);
    for (const std::string& p : presetNames()) EXPECT_THAT(r.out, HasSubstr(p));
    for (const ProportionField& f : proportionFields()) EXPECT_THAT(r.out, HasSubstr(f.key));
    EXPECT_THAT(r.out, HasSubstr("gender"));
}

// (The build runs --preset for all ten: app/CMakeLists.txt.)
TEST_F(MakeAvatarVerb, WritesTheGlbOfAProportionsFile) {
    std::ofstream(path("tall.json")) << R"({"stature": 1.95})";
    const CommandResult r = run("make-avatar --proportions " + path("tall.json") + " --out " + path("tall.glb"), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("make-avatar tall: 67 joints"));
    const Avatar tall = parseAvatar(readWholeFile(path("tall.glb")), "tall.glb", "", true);
    EXPECT_NEAR(tall.skeleton.eyeHeight, 0.936 * 1.95, kMm);
    EXPECT_EQ(tall.skeleton.joints.size(), 67u);
}

TEST_F(MakeAvatarVerb, BadArgumentsAndFilesEndWithStatusTwoAndOneLine) {
    std::ofstream(path("bad.json")) << R"({"hip_width": "broad"})";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"make-avatar --preset XL_male --out " + path("x.glb"), "XL_male"},
        {"make-avatar --out " + path("x.glb"), "exactly one of"},
        {"make-avatar --preset SA_male --proportions " + path("bad.json") + " --out " + path("x.glb"), "exactly one of"},
        {"make-avatar --preset SA_male", "--out"},
        {"make-avatar --proportions " + path("bad.json") + " --out " + path("x.glb"), "hip_width"},
        {"make-avatar --proportions " + path("none.json") + " --out " + path("x.glb"), "none.json"},
        {"make-avatar --preset SA_male --out " + path("no/such/dir/x.glb"), "cannot write"},
    };
    for (const auto& [args, needle] : cases) {
        const CommandResult r = run(args, dir);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_THAT(r.err, HasSubstr(needle)) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_FALSE(fs::exists(path("x.glb")));
}

}  // namespace
}  // namespace fa
