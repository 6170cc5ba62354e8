// avatar_gltf: a real VRM from the wild, small glTF avatars built here in each convention
// (Mixamo in centimetres facing +Z, VRM 1.0, VRM 0.x), and one refusal for each kind of bad
// input, naming the file and the fault.
#include "avatar_gltf.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include "atomic_file.h"
#include "error.h"
#include "glb_writer.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;
using Json = nlohmann::json;
namespace fs = std::filesystem;

// --- A small humanoid glTF built in memory. ---------------------------------------------

// Joints by Mixamo base name and position in metres, the avatar facing +Z with its left
// toward +X (Mixamo's and VRM 1.0's way); parents by index.
struct RigJoint {
    std::string name;
    int parent;
    glm::dvec3 position;
};

std::vector<RigJoint> humanoidJoints(bool eyes, bool spine2) {
    std::vector<RigJoint> j = {
        {"Hips", -1, {0, 1.00, 0}},
        {"Spine", 0, {0, 1.10, 0}},
        {"Spine1", 1, {0, 1.20, 0}},
    };
    int top = 2;
    if (spine2) j.push_back({"Spine2", 2, {0, 1.30, 0}}), top = 3;
    const int neck = static_cast<int>(j.size());
    j.push_back({"Neck", top, {0, 1.45, 0}});
    j.push_back({"Head", neck, {0, 1.55, 0}});
    j.push_back({"HeadTop_End", neck + 1, {0, 1.75, 0}});
    if (eyes) {
        j.push_back({"LeftEye", neck + 1, {0.03, 1.64, 0.08}});
        j.push_back({"RightEye", neck + 1, {-0.03, 1.64, 0.08}});
    }
    for (double side : {1.0, -1.0}) {
        const std::string s = side > 0 ? "Left" : "Right";
        const int shoulder = static_cast<int>(j.size());
        j.push_back({s + "Shoulder", top, {0.05 * side, 1.40, 0}});
        j.push_back({s + "Arm", shoulder, {0.18 * side, 1.40, 0}});
        j.push_back({s + "ForeArm", shoulder + 1, {0.45 * side, 1.40, 0}});
        j.push_back({s + "Hand", shoulder + 2, {0.70 * side, 1.40, 0}});
        const int leg = static_cast<int>(j.size());
        j.push_back({s + "UpLeg", 0, {0.10 * side, 0.95, 0}});
        j.push_back({s + "Leg", leg, {0.10 * side, 0.52, 0}});
        j.push_back({s + "Foot", leg + 1, {0.10 * side, 0.08, 0}});
        j.push_back({s + "ToeBase", leg + 2, {0.10 * side, 0.02, 0.12}});
    }
    return j;
}

struct RigOptions {
    double unit = 1.0;           // file units per metre: 100 for centimetres
    double armatureScale = 1.0;  // the root node's scale: 0.01 for Mixamo in centimetres
    bool facesPlusZ = true;      // false: turned to face -Z (VRM 0.x)
    double yaw = 0;              // a further turn of the armature about +Y, radians
    glm::dvec3 armatureTranslation{0.0};
    bool armatureAsMatrix = false;
    bool indexed = true;
    bool eyes = false;
    bool spine2 = true;
    std::string prefix = "mixamorig:";
};

constexpr double kTop = 1.78;  // the top of the head triangle: the avatar's height

// Node 0 the armature, node 1 the skinned mesh (a child of it), node 2 + k rig joint k. Each
// joint carries a flat triangle around it skinned wholly to it, plus one on the floor under
// the left foot and one at the top of the head.
struct TestAvatar {
    Json doc;
    std::string bin;
    std::vector<RigJoint> rig;
    size_t positionsOffset = 0, jointsOffset = 0, weightsOffset = 0, matricesOffset = 0;
    size_t vertexCount = 0;

    int node(const std::string& baseName) const {
        for (size_t k = 0; k < rig.size(); ++k)
            if (rig[k].name == baseName) return static_cast<int>(k) + 2;
        ADD_FAILURE() << "no rig joint " << baseName;
        return -1;
    }
    // How this test writes the file.
    std::string gltf() const {
        Json d = doc;
        d["buffers"] =
            Json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        return d.dump();
    }
    std::string glb() const {
        Json d = doc;
        d["buffers"] = Json::array({{{"byteLength", bin.size()}}});
        std::string json = d.dump();
        while (json.size() % 4) json += ' ';
        std::string data = bin;
        while (data.size() % 4) data += '\0';
        std::string out = "glTF";
        auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        u32(2);
        u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + data.size()));
        u32(static_cast<std::uint32_t>(json.size()));
        out += "JSON";
        out += json;
        u32(static_cast<std::uint32_t>(data.size()));
        out += std::string("BIN\0", 4);
        out += data;
        return out;
    }
    static std::string base64(const std::string& in) {
        static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (size_t i = 0; i < in.size(); i += 3) {
            std::uint32_t v = static_cast<unsigned char>(in[i]) << 16;
            if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
            if (i + 2 < in.size()) v |= static_cast<unsigned char>(in[i + 2]);
            out += table[(v >> 18) & 63];
            out += table[(v >> 12) & 63];
            out += i + 1 < in.size() ? table[(v >> 6) & 63] : '=';
            out += i + 2 < in.size() ? table[v & 63] : '=';
        }
        return out;
    }
    void setFloat(size_t offset, float v) { std::memcpy(&bin[offset], &v, 4); }
    // Appends `bytes` to the buffer with a view of its own; returns the view.
    int addView(const void* data, size_t bytes) {
        while (bin.size() % 4) bin += '\0';
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
        bin.append(static_cast<const char*>(data), bytes);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }
    template <class T>
    int addAccessor(const std::vector<T>& values, int componentType, const char* type, int components) {
        const int view = addView(values.data(), values.size() * sizeof(T));
        doc["accessors"].push_back({{"bufferView", view},
                                    {"componentType", componentType},
                                    {"count", values.size() / components},
                                    {"type", type}});
        return static_cast<int>(doc["accessors"].size()) - 1;
    }
};

TestAvatar makeAvatar(const RigOptions& o = {}) {
    TestAvatar a;
    a.rig = humanoidJoints(o.eyes, o.spine2);
    const int jointCount = static_cast<int>(a.rig.size());
    // In the file: turned to face -Z if asked, in file units, relative to the armature.
    auto inFile = [&](glm::dvec3 p) { return (o.facesPlusZ ? p : glm::dvec3(-p.x, p.y, -p.z)) * o.unit; };

    Json nodes = Json::array();
    Json armature = {{"name", "Armature"}, {"children", {1, 2}}};
    const glm::dquat yaw = glm::angleAxis(o.yaw, glm::dvec3(0, 1, 0));
    if (o.armatureAsMatrix) {
        const glm::dmat4 m = glm::translate(glm::dmat4(1.0), o.armatureTranslation) * glm::mat4_cast(yaw) *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(o.armatureScale));
        Json values = Json::array();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) values.push_back(m[c][r]);
        armature["matrix"] = values;
    } else {
        armature["translation"] = {o.armatureTranslation.x, o.armatureTranslation.y, o.armatureTranslation.z};
        armature["rotation"] = {yaw.x, yaw.y, yaw.z, yaw.w};
        armature["scale"] = {o.armatureScale, o.armatureScale, o.armatureScale};
    }
    nodes.push_back(armature);
    nodes.push_back({{"name", "Body"}, {"mesh", 0}, {"skin", 0}});
    for (int k = 0; k < jointCount; ++k) {
        const RigJoint& j = a.rig[k];
        const glm::dvec3 parent = j.parent < 0 ? glm::dvec3(0.0) : inFile(a.rig[j.parent].position);
        const glm::dvec3 t = inFile(j.position) - parent;
        Json n = {{"name", o.prefix + j.name}, {"translation", {t.x, t.y, t.z}}};
        Json children = Json::array();
        for (int c = 0; c < jointCount; ++c)
            if (a.rig[c].parent == k) children.push_back(c + 2);
        if (!children.empty()) n["children"] = children;
        nodes.push_back(n);
    }
    nodes[0]["children"] = {1, 2};  // the hips are rig joint 0

    // Skin joints in the reverse of node order, so that JOINTS_0 must be remapped.
    Json skinJoints = Json::array();
    std::vector<int> skinIndexOfRig(jointCount);
    for (int k = jointCount - 1; k >= 0; --k)
        skinIndexOfRig[k] = static_cast<int>(skinJoints.size()), skinJoints.push_back(k + 2);

    std::vector<float> positions;
    std::vector<std::uint8_t> joints;
    std::vector<float> weights;
    auto triangle = [&](glm::dvec3 centre, int rigJoint) {  // flat, at the centre's height
        for (glm::dvec3 d : {glm::dvec3(0.01, 0, 0), glm::dvec3(-0.01, 0, 0), glm::dvec3(0, 0, 0.01)}) {
            const glm::dvec3 p = inFile(centre + d);
            positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
            joints.insert(joints.end(), {std::uint8_t(skinIndexOfRig[rigJoint]), 0, 0, 0});
            weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
        }
    };
    for (int k = 0; k < jointCount; ++k) triangle(a.rig[k].position, k);
    int leftFoot = 0, head = 0;
    for (int k = 0; k < jointCount; ++k)
        leftFoot = a.rig[k].name == "LeftFoot" ? k : leftFoot, head = a.rig[k].name == "Head" ? k : head;
    triangle({0.10, 0.0, 0.05}, leftFoot);
    triangle({0.0, kTop, 0.0}, head);
    a.vertexCount = positions.size() / 3;

    auto append = [&](const void* data, size_t bytes) {
        while (a.bin.size() % 4) a.bin += '\0';
        const size_t offset = a.bin.size();
        a.bin.append(static_cast<const char*>(data), bytes);
        return offset;
    };
    a.positionsOffset = append(positions.data(), positions.size() * 4);
    a.jointsOffset = append(joints.data(), joints.size());
    a.weightsOffset = append(weights.data(), weights.size() * 4);
    std::vector<std::uint16_t> indices;
    for (size_t i = 0; i < a.vertexCount; ++i) indices.push_back(static_cast<std::uint16_t>(i));
    const size_t indicesOffset = append(indices.data(), indices.size() * 2);
    std::vector<float> matrices;  // mesh space is the armature's, so IBM = translate(-joint)
    for (const Json& n : skinJoints) {
        const glm::dvec3 p = inFile(a.rig[n.get<int>() - 2].position);
        const glm::dmat4 m = glm::translate(glm::dmat4(1.0), -p);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) matrices.push_back(float(m[c][r]));
    }
    a.matricesOffset = append(matrices.data(), matrices.size() * 4);

    const auto count = static_cast<int>(a.vertexCount);
    Json views = Json::array(), accessors = Json::array();
    auto view = [&](size_t offset, size_t length) {
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
        return static_cast<int>(views.size()) - 1;
    };
    auto accessor = [&](int v, int componentType, int n, const char* type) {
        accessors.push_back({{"bufferView", v}, {"componentType", componentType}, {"count", n}, {"type", type}});
        return static_cast<int>(accessors.size()) - 1;
    };
    const int pos = accessor(view(a.positionsOffset, count * 12), 5126, count, "VEC3");
    accessors[pos]["min"] = {-1e3, -1e3, -1e3};
    accessors[pos]["max"] = {1e3, 1e3, 1e3};
    const int jnt = accessor(view(a.jointsOffset, count * 4), 5121, count, "VEC4");
    const int wgt = accessor(view(a.weightsOffset, count * 16), 5126, count, "VEC4");
    const int idx = accessor(view(indicesOffset, count * 2), 5123, count, "SCALAR");
    const int ibm = accessor(view(a.matricesOffset, matrices.size() * 4), 5126, jointCount, "MAT4");
    Json primitive = {{"attributes", {{"POSITION", pos}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}}, {"material", 0}};
    if (o.indexed) primitive["indices"] = idx;

    a.doc = {
        {"asset", {{"version", "2.0"}, {"generator", "avatar_gltf_test"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", nodes},
        {"meshes", {{{"name", "Body"}, {"primitives", {primitive}}}}},
        {"skins", {{{"joints", skinJoints}, {"inverseBindMatrices", ibm}}}},
        {"materials", {{{"name", "Skin"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.6, 0.5, 1.0}}}}}}},
        {"accessors", accessors},
        {"bufferViews", views},
    };
    return a;
}

Avatar parseGltf(const TestAvatar& a, const std::string& name = "avatar.gltf") {
    return parseAvatar(a.gltf(), name, {}, false);
}

// --- What every loaded avatar must satisfy. ---------------------------------------------

double lowestY(const Avatar& a) {
    double low = std::numeric_limits<double>::infinity();
    for (const AvatarPrimitive& p : a.primitives)
        for (const AvatarVertex& v : p.vertices) low = std::min(low, double(v.position.y));
    return low;
}
double highestY(const Avatar& a) {
    double high = -std::numeric_limits<double>::infinity();
    for (const AvatarPrimitive& p : a.primitives)
        for (const AvatarVertex& v : p.vertices) high = std::max(high, double(v.position.y));
    return high;
}

void expectModelSpace(const Avatar& a) {
    const Skeleton& s = a.skeleton;
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (isRequiredBone(static_cast<HumanBone>(b))) {
            EXPECT_GE(s.bone[b], 0) << humanBoneName(static_cast<HumanBone>(b));
        }
    EXPECT_NEAR(lowestY(a), 0.0, 1e-5) << "floor under the soles";
    const Vec3 hips = restPosition(s, HumanBone::Hips);
    EXPECT_NEAR(hips.x, 0.0, 1e-6);
    EXPECT_NEAR(hips.z, 0.0, 1e-6);
    // Facing -Z with its right toward +X: the right arm at +x, the left at -x, level in z.
    const Vec3 right = restPosition(s, HumanBone::RightUpperArm) - restPosition(s, HumanBone::LeftUpperArm);
    EXPECT_GT(right.x, 0.1);
    EXPECT_NEAR(right.z, 0.0, 1e-6);
    ASSERT_EQ(a.inverseBind.size(), s.joints.size());
    const std::vector<glm::dmat4> joints = modelTransforms(s);
    for (size_t j = 0; j < joints.size(); ++j) {
        const glm::dmat4 product = joints[j] * a.inverseBind[j];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-9) << "joint " << j;
        EXPECT_EQ(s.joints[j].scale, Vec3(1.0)) << "joint frames are rigid";
    }
    for (const AvatarPrimitive& p : a.primitives)
        for (const AvatarVertex& v : p.vertices) {
            EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z + v.weights.w, 1.0f, 1e-5f);
            EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
            for (int k = 0; k < 4; ++k) EXPECT_LT(v.joints[k], s.joints.size());
        }
}

// The synthetic rig's joint positions after normalisation: facing -Z, so the left is -x and
// the toes at -z; the floor triangle is at y = 0 already.
void expectRigPositions(const Avatar& a) {
    auto near = [&](HumanBone b, glm::dvec3 expected) {
        const Vec3 p = restPosition(a.skeleton, b);
        EXPECT_NEAR(glm::length(p - expected), 0.0, 0.1 * kMm)
            << humanBoneName(b) << " at " << p.x << " " << p.y << " " << p.z;
    };
    near(HumanBone::Hips, {0, 1.00, 0});
    near(HumanBone::Head, {0, 1.55, 0});
    near(HumanBone::LeftUpperArm, {-0.18, 1.40, 0});
    near(HumanBone::RightHand, {0.70, 1.40, 0});
    near(HumanBone::LeftFoot, {-0.10, 0.08, 0});
    near(HumanBone::RightToes, {0.10, 0.02, -0.12});
    EXPECT_NEAR(highestY(a), kTop, 1e-5);
}

// --- The real avatar. ---------------------------------------------------------------------

TEST(AvatarGltf, CryptovoxelsVrmIsInModelSpaceWithPlausibleEyes) {
    const fs::path file = FA_SHARED_DIR "/avatars/cryptovoxels.vrm";
    if (!fs::exists(file)) GTEST_SKIP() << "no third-party avatar at " << file << " (../shared/avatars is absent)";
    const Avatar a = loadAvatar(file);
    expectModelSpace(a);
    const double height = highestY(a);
    EXPECT_GT(height, 1.3);
    EXPECT_LT(height, 1.7);
    EXPECT_GT(a.skeleton.eyeHeight, 0.85 * height);
    EXPECT_LT(a.skeleton.eyeHeight, 0.97 * height);
    EXPECT_EQ(a.skeleton.eyeHeightSource, "head estimate");  // its firstPersonBoneOffset is zero
    // Its toes point forward, to -Z.
    EXPECT_LT(restPosition(a.skeleton, HumanBone::LeftToes).z, restPosition(a.skeleton, HumanBone::LeftFoot).z - 0.03);
    EXPECT_EQ(a.skeleton.joints[a.skeleton.bone[index(HumanBone::LeftLowerArm)]].name, "Left elbow");
    EXPECT_FALSE(a.primitives.empty());
    EXPECT_EQ(a.name, file.string());
}

// --- Conventions, on built avatars. -------------------------------------------------------

TEST(AvatarGltf, MixamoInCentimetresFacingPlusZBecomesMetresFacingMinusZ) {
    RigOptions o;
    o.unit = 100, o.armatureScale = 0.01;
    o.armatureTranslation = {1.5, 0.25, -2.0};  // placed away from the origin, above the floor
    o.yaw = 0.4;                                // and turned
    const TestAvatar t = makeAvatar(o);
    const Avatar a = parseAvatar(t.glb(), "mixamo.glb", {}, true);
    expectModelSpace(a);
    expectRigPositions(a);
    const Skeleton& s = a.skeleton;
    EXPECT_EQ(s.joints[s.bone[index(HumanBone::Chest)]].name, "mixamorig:Spine1");
    EXPECT_EQ(s.joints[s.bone[index(HumanBone::UpperChest)]].name, "mixamorig:Spine2");
    EXPECT_EQ(s.joints[s.bone[index(HumanBone::LeftToes)]].name, "mixamorig:LeftToeBase");
    // Translations in metres: the wrist is 0.25 m from the elbow.
    EXPECT_NEAR(glm::length(s.joints[s.bone[index(HumanBone::LeftHand)]].translation), 0.25, 1e-6);
    EXPECT_EQ(s.joints[0].name, "Armature");
    EXPECT_EQ(s.joints.size(), t.rig.size() + 1);
    // No eyes and no VRM offset: the head joint plus 0.45 of the way to the top of the head.
    EXPECT_EQ(s.eyeHeightSource, "head estimate");
    EXPECT_NEAR(s.eyeHeight, 1.55 + kEyeFractionOfHead * (kTop - 1.55), 1e-5);
    // JOINTS_0 remapped from skin order (reversed here) to skeleton joints.
    const AvatarPrimitive& p = a.primitives.at(0);
    for (size_t k = 0; k < t.rig.size(); ++k)
        EXPECT_EQ(s.joints[p.vertices[3 * k].joints[0]].name, "mixamorig:" + t.rig[k].name);
    ASSERT_EQ(a.materials.size(), 1u);
    EXPECT_EQ(a.materials[0].baseColor, glm::vec4(0.8f, 0.6f, 0.5f, 1.0f));
    EXPECT_EQ(a.materials[0].baseColorTexture, -1);
    EXPECT_EQ(p.material, 0);
}

TEST(AvatarGltf, MatrixRootAndNonIndexedTrianglesGiveTheSameAvatar) {
    RigOptions o;
    o.unit = 100, o.armatureScale = 0.01, o.yaw = -2.0, o.armatureTranslation = {0.3, 0, 0.7};
    o.armatureAsMatrix = true, o.indexed = false;
    const Avatar a = parseGltf(makeAvatar(o));
    expectModelSpace(a);
    expectRigPositions(a);
    EXPECT_EQ(a.primitives.at(0).indices.size(), a.primitives.at(0).vertices.size());
}

TEST(AvatarGltf, MixamoWithoutSpine2MapsSpine1ToChest) {
    RigOptions o;
    o.spine2 = false, o.prefix = "";
    const Avatar a = parseGltf(makeAvatar(o));
    expectModelSpace(a);
    EXPECT_EQ(a.skeleton.joints[a.skeleton.bone[index(HumanBone::Chest)]].name, "Spine1");
    EXPECT_FALSE(a.skeleton.has(HumanBone::UpperChest));
}

TEST(AvatarGltf, EyeBonesGiveTheEyeHeight) {
    RigOptions o;
    o.eyes = true, o.prefix = "mixamorig1:";
    const Avatar a = parseGltf(makeAvatar(o));
    expectModelSpace(a);
    EXPECT_EQ(a.skeleton.eyeHeightSource, "eye bones");
    EXPECT_NEAR(a.skeleton.eyeHeight, 1.64, 1e-6);
}

// Nodes named as no convention knows, mapped by the extension alone.
TestAvatar unnamedRig(const RigOptions& o) {
    RigOptions renamed = o;
    renamed.prefix = "J_Bip_";
    return makeAvatar(renamed);
}

const std::map<std::string, std::string> kVrmOfMixamo = {
    {"Hips", "hips"},
    {"Spine", "spine"},
    {"Spine1", "chest"},
    {"Spine2", "upperChest"},
    {"Neck", "neck"},
    {"Head", "head"},
    {"LeftShoulder", "leftShoulder"},
    {"LeftArm", "leftUpperArm"},
    {"LeftForeArm", "leftLowerArm"},
    {"LeftHand", "leftHand"},
    {"RightShoulder", "rightShoulder"},
    {"RightArm", "rightUpperArm"},
    {"RightForeArm", "rightLowerArm"},
    {"RightHand", "rightHand"},
    {"LeftUpLeg", "leftUpperLeg"},
    {"LeftLeg", "leftLowerLeg"},
    {"LeftFoot", "leftFoot"},
    {"LeftToeBase", "leftToes"},
    {"RightUpLeg", "rightUpperLeg"},
    {"RightLeg", "rightLowerLeg"},
    {"RightFoot", "rightFoot"},
    {"RightToeBase", "rightToes"},
};

void addVrm1(TestAvatar& t) {
    Json bones = Json::object();
    for (const auto& [mixamo, vrm] : kVrmOfMixamo) bones[vrm] = {{"node", t.node(mixamo)}};
    bones["leftThumbProximal"] = {{"node", t.node("LeftHand")}};  // a finger: ignored
    t.doc["extensionsUsed"] = {"VRMC_vrm"};
    t.doc["extensions"]["VRMC_vrm"] = {{"specVersion", "1.0"}, {"humanoid", {{"humanBones", bones}}}};
}

TEST(AvatarGltf, Vrm1MappingFacingPlusZWithLookAtOffset) {
    TestAvatar t = unnamedRig({});
    addVrm1(t);
    t.doc["extensions"]["VRMC_vrm"]["lookAt"] = {{"offsetFromHeadBone", {0.0, 0.06, 0.08}}};
    const Avatar a = parseAvatar(t.glb(), "avatar.vrm", {}, true);
    expectModelSpace(a);
    expectRigPositions(a);
    EXPECT_EQ(a.skeleton.joints[a.skeleton.bone[index(HumanBone::LeftLowerArm)]].name, "J_Bip_LeftForeArm");
    EXPECT_EQ(a.skeleton.eyeHeightSource, "VRM first-person offset");
    EXPECT_NEAR(a.skeleton.eyeHeight, 1.55 + 0.06, 1e-6);
}

TEST(AvatarGltf, Vrm0MappingFacingMinusZWithFirstPersonOffset) {
    RigOptions o;
    o.facesPlusZ = false;
    TestAvatar t = unnamedRig(o);
    Json bones = Json::array();
    for (const auto& [mixamo, vrm] : kVrmOfMixamo) bones.push_back({{"bone", vrm}, {"node", t.node(mixamo)}});
    t.doc["extensions"]["VRM"] = {
        {"humanoid", {{"humanBones", bones}}},
        {"firstPerson",
         {{"firstPersonBone", t.node("Head")}, {"firstPersonBoneOffset", {{"x", 0}, {"y", 0.07}, {"z", 0.05}}}}}};
    Avatar a = parseGltf(t);
    expectModelSpace(a);
    expectRigPositions(a);
    EXPECT_EQ(a.skeleton.eyeHeightSource, "VRM first-person offset");
    EXPECT_NEAR(a.skeleton.eyeHeight, 1.55 + 0.07, 1e-6);

    // A zero offset is "not set": the estimate from the head.
    t.doc["extensions"]["VRM"]["firstPerson"]["firstPersonBoneOffset"] = {{"x", 0}, {"y", 0}, {"z", 0}};
    a = parseGltf(t);
    EXPECT_EQ(a.skeleton.eyeHeightSource, "head estimate");
}

// VRM's first-person annotations (issue 21): VRM 0.x by mesh, VRM 1.0 by node; none is Auto.
TEST(AvatarGltf, FirstPersonAnnotationsMarkTheirPrimitives) {
    TestAvatar t = unnamedRig({});
    Json bones = Json::array();
    for (const auto& [mixamo, vrm] : kVrmOfMixamo) bones.push_back({{"bone", vrm}, {"node", t.node(mixamo)}});
    t.doc["extensions"]["VRM"] = {{"humanoid", {{"humanBones", bones}}}};
    EXPECT_EQ(parseGltf(t).primitives.at(0).firstPerson, FirstPersonUse::Auto);
    t.doc["extensions"]["VRM"]["firstPerson"] = {
        {"meshAnnotations", {{{"mesh", 0}, {"firstPersonFlag", "ThirdPersonOnly"}}}}};
    EXPECT_EQ(parseGltf(t).primitives.at(0).firstPerson, FirstPersonUse::ThirdPersonOnly);
    t.doc["extensions"]["VRM"]["firstPerson"]["meshAnnotations"][0]["firstPersonFlag"] = "Sideways";
    EXPECT_THROW(
        try { parseGltf(t); } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr("extensions.VRM.firstPerson.meshAnnotations[0].firstPersonFlag 'Sideways' "
                                            "is not one of VRM's"));
            throw;
        },
        InputError);
    t.doc["extensions"]["VRM"]["firstPerson"]["meshAnnotations"][0] = {{"mesh", 7}, {"firstPersonFlag", "Both"}};
    EXPECT_THROW(parseGltf(t), InputError);  // no mesh 7

    TestAvatar u = unnamedRig({});
    addVrm1(u);
    u.doc["extensions"]["VRMC_vrm"]["firstPerson"] = {
        {"meshAnnotations", {{{"node", 1}, {"type", "firstPersonOnly"}}}}};  // node 1: Body
    EXPECT_EQ(parseAvatar(u.glb(), "avatar.vrm", {}, true).primitives.at(0).firstPerson, FirstPersonUse::FirstPersonOnly);
}

TEST(AvatarGltf, BaseColorTextureDecodesToRgba) {
    TestAvatar t = makeAvatar();
    const unsigned char pixels[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 40};
    std::string png;
    stbi_write_png_to_func([](void* context, void* data,
                              int size) { static_cast<std::string*>(context)->append(static_cast<char*>(data), size); },
                           &png, 2, 2, 4, pixels, 2 * 4);
    t.doc["images"] = {{{"uri", "data:image/png;base64," + TestAvatar::base64(png)}}};
    t.doc["textures"] = {{{"source", 0}}};
    t.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    const Avatar a = parseGltf(t);
    ASSERT_EQ(a.textures.size(), 1u);
    EXPECT_EQ(a.materials[0].baseColorTexture, 0);
    EXPECT_EQ(a.textures[0].width, 2);
    EXPECT_EQ(a.textures[0].height, 2);
    EXPECT_EQ(a.textures[0].rgba, std::vector<std::uint8_t>(pixels, pixels + 16));
}

// A 1x1 PNG of these bytes, as a data URI.
std::string pngUri(const unsigned char (&rgba)[4]) {
    std::string png;
    stbi_write_png_to_func([](void* context, void* data,
                              int size) { static_cast<std::string*>(context)->append(static_cast<char*>(data), size); },
                           &png, 1, 1, 4, rgba, 4);
    return "data:image/png;base64," + TestAvatar::base64(png);
}

// The avatar's one material, textured through a sampler of these values.
TestAvatar withSampledMaterial(const Json& sampler) {
    TestAvatar t = makeAvatar();
    const unsigned char pixels[4] = {200, 100, 50, 128};
    t.doc["images"] = {{{"uri", pngUri(pixels)}}};
    t.doc["samplers"] = Json::array({sampler});  // not {sampler}: Clang takes that for a copy
    t.doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
    t.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    return t;
}

TEST(AvatarGltf, AlphaModeSidesUnlitAndTheTexturesSamplerAreRead) {
    TestAvatar t = withSampledMaterial({{"magFilter", 9728}, {"minFilter", 9984}, {"wrapS", 33071}, {"wrapT", 33648}});
    Json& m = t.doc["materials"][0];
    m["alphaMode"] = "MASK";
    m["alphaCutoff"] = 0.3;
    m["doubleSided"] = true;
    m["extensions"] = {{"KHR_materials_unlit", Json::object()}};
    t.doc["extensionsUsed"] = Json::array({"KHR_materials_unlit"});
    Json blend = {{"name", "Hair"}, {"alphaMode", "BLEND"}};
    t.doc["materials"].push_back(blend);
    const Avatar a = parseGltf(t);
    ASSERT_EQ(a.materials.size(), 2u);
    const AvatarMaterial& mask = a.materials[0];
    EXPECT_EQ(mask.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(mask.alphaCutoff, 0.3f);
    EXPECT_TRUE(mask.doubleSided);
    EXPECT_TRUE(mask.unlit);
    EXPECT_EQ(mask.baseColorSampler, (AvatarSampler{9728, 9984, 33071, 33648}));
    const AvatarMaterial& hair = a.materials[1];
    EXPECT_EQ(hair.alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(hair.alphaCutoff, 0.5f);  // glTF's default
    EXPECT_FALSE(hair.doubleSided);
    EXPECT_FALSE(hair.unlit);
    EXPECT_EQ(hair.baseColorSampler, AvatarSampler{});  // no texture: the defaults

    // What make-avatar's writer writes of them reads back the same.
    const Avatar back = parseAvatar(formatGlb(a), "back.glb", "", true);
    ASSERT_EQ(back.materials.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(back.materials[i].alphaMode, a.materials[i].alphaMode);
        EXPECT_FLOAT_EQ(back.materials[i].alphaCutoff, a.materials[i].alphaCutoff);
        EXPECT_EQ(back.materials[i].doubleSided, a.materials[i].doubleSided);
        EXPECT_EQ(back.materials[i].unlit, a.materials[i].unlit);
        EXPECT_EQ(back.materials[i].baseColorSampler, a.materials[i].baseColorSampler);
    }
}

TEST(AvatarGltfRefuses, AnAlphaModeOrSamplerOutsideGltfsLists) {
    TestAvatar t = makeAvatar();
    t.doc["materials"][0]["alphaMode"] = "CUTOUT";
    EXPECT_THAT(inputErrorOf([&] { parseGltf(t); }),
                HasSubstr("material 0 'Skin': alphaMode 'CUTOUT' is not OPAQUE, MASK or BLEND"));
    t = makeAvatar();
    t.doc["materials"][0]["alphaCutoff"] = -0.5;
    EXPECT_THAT(inputErrorOf([&] { parseGltf(t); }), HasSubstr("alphaCutoff -0.5"));
    t = withSampledMaterial({{"wrapS", 1234}});
    EXPECT_THAT(inputErrorOf([&] { parseGltf(t); }),
                HasSubstr("material 0 'Skin': sampler 0: wrapS 1234 is not one of glTF's"));
    t = withSampledMaterial({{"minFilter", 9729}});
    t.doc["textures"][0]["sampler"] = 3;
    EXPECT_THAT(inputErrorOf([&] { parseGltf(t); }), HasSubstr("texture 0 has sampler 3, which does not exist"));
}

TEST(AvatarGltf, TextureThatDoesNotDecodeIsRefusedNamingTheImage) {
    TestAvatar t = makeAvatar();
    const unsigned char pixels[4] = {1, 2, 3, 255};
    std::string png;
    stbi_write_png_to_func([](void* context, void* data,
                              int size) { static_cast<std::string*>(context)->append(static_cast<char*>(data), size); },
                           &png, 1, 1, 4, pixels, 4);
    png[png.size() - 20] ^= 0x55;  // inside the image data: its checksum no longer holds
    t.doc["images"] = {{{"uri", "data:image/png;base64," + TestAvatar::base64(png)}, {"name", "skin"}}};
    t.doc["textures"] = {{{"source", 0}}};
    t.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    EXPECT_THAT(inputErrorOf([&] { parseGltf(t); }), HasSubstr("image 0 'skin' does not decode: PNG: "));
}

TEST(AvatarGltf, RigidMeshUnderAJointAndUnweightedVertices) {
    TestAvatar t = makeAvatar();
    // Glasses: an unskinned triangle on a node under the head, 10 cm in front of it.
    const int glasses = t.addAccessor(std::vector<float>{-0.05f, 0, 0, 0.05f, 0, 0, 0, 0.02f, 0}, 5126, "VEC3", 3);
    t.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", glasses}}}}}}});
    t.doc["nodes"].push_back({{"name", "Glasses"}, {"mesh", 1}, {"translation", {0, 0.09, 0.10}}});
    t.doc["nodes"][t.node("Head")]["children"].push_back(static_cast<int>(t.doc["nodes"].size()) - 1);
    // A prop outside the skeleton: skipped.
    t.doc["nodes"].push_back({{"name", "Prop"}, {"mesh", 1}, {"translation", {5, 0, 0}}});
    t.doc["scenes"][0]["nodes"].push_back(static_cast<int>(t.doc["nodes"].size()) - 1);
    // The hips' triangle without weights: bound to the mesh node's joint, the armature.
    for (int v = 0; v < 3; ++v) t.setFloat(t.weightsOffset + 16 * v, 0.0f);
    const Avatar a = parseGltf(t);
    expectModelSpace(a);
    ASSERT_EQ(a.primitives.size(), 2u);
    const Skeleton& s = a.skeleton;
    const AvatarPrimitive& g = a.primitives[1];
    for (const AvatarVertex& v : g.vertices) {
        EXPECT_EQ(s.joints[v.joints[0]].name, "mixamorig:Head");
        EXPECT_EQ(v.weights, glm::vec4(1, 0, 0, 0));
    }
    // Facing -Z after the turn: in front of the head is -z.
    EXPECT_NEAR(glm::length(glm::dvec3(g.vertices[2].position) - glm::dvec3(0, 1.66, -0.10)), 0.0, 1e-6);
    const AvatarVertex& hips = a.primitives[0].vertices[0];
    EXPECT_EQ(s.joints[hips.joints[0]].name, "Armature");
    EXPECT_NEAR(glm::length(glm::dvec3(hips.position) - glm::dvec3(-0.01, 1.0, 0)), 0.0, 1e-6);
}

TEST(AvatarGltf, SparsePositionsAndTriangleStrips) {
    TestAvatar t = makeAvatar();
    // Sparse: the head-top triangle's first vertex raised 2 cm.
    const int last = static_cast<int>(t.vertexCount) - 3;
    const std::vector<std::uint16_t> which{static_cast<std::uint16_t>(last)};
    const std::vector<float> raised{0.01f, kTop + 0.02f, 0};
    Json& position = t.doc["accessors"][0];
    position["sparse"] = {{"count", 1},
                          {"indices", {{"bufferView", t.addView(which.data(), 2)}, {"componentType", 5123}}},
                          {"values", {{"bufferView", t.addView(raised.data(), 12)}}}};
    // A strip of four vertices skinned to the hips: two triangles, the second turned back.
    const int strip =
        t.addAccessor(std::vector<float>{0, 1, 0, 0.1f, 1, 0, 0, 1.1f, 0, 0.1f, 1.1f, 0}, 5126, "VEC3", 3);
    const int stripJoints = t.addAccessor(std::vector<std::uint8_t>(16, 0), 5121, "VEC4", 4);
    const int stripWeights =
        t.addAccessor(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 5126, "VEC4", 4);
    t.doc["meshes"][0]["primitives"].push_back(
        {{"attributes", {{"POSITION", strip}, {"JOINTS_0", stripJoints}, {"WEIGHTS_0", stripWeights}}}, {"mode", 5}});
    t.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", strip}}}, {"mode", 1}});  // lines: skipped
    const Avatar a = parseGltf(t);
    expectModelSpace(a);
    EXPECT_NEAR(highestY(a), kTop + 0.02, 1e-6);
    ASSERT_EQ(a.primitives.size(), 2u);
    EXPECT_EQ(a.primitives[1].indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
}

// --- Files on disk: the extension picks the format; external files only from the folder. --

class AvatarFiles : public ::testing::Test {
protected:
    void SetUp() override {
        root = fs::temp_directory_path() / ("avatar_gltf_test_" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root / "avatar");
    }
    void TearDown() override { fs::remove_all(root); }
    void write(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }
    // The avatar as avatar/avatar.gltf with its buffer in `uri` (written at `binPath`).
    fs::path withExternalBuffer(const std::string& uri, const fs::path& binPath) {
        TestAvatar t = makeAvatar();
        Json d = Json::parse(t.gltf());
        d["buffers"][0]["uri"] = uri;
        if (!binPath.empty()) write(binPath, t.bin);
        write(root / "avatar" / "avatar.gltf", d.dump());
        return root / "avatar" / "avatar.gltf";
    }
    fs::path root;
};

TEST_F(AvatarFiles, GlbVrmAndGltfWithItsBufferBesideIt) {
    const TestAvatar t = makeAvatar();
    write(root / "avatar" / "a.glb", t.glb());
    write(root / "avatar" / "a.VRM", t.glb());
    expectModelSpace(loadAvatar(root / "avatar" / "a.glb"));
    expectModelSpace(loadAvatar(root / "avatar" / "a.VRM"));
    fs::create_directories(root / "avatar" / "data");
    expectModelSpace(
        loadAvatar(withExternalBuffer("data/body%20mesh.bin", root / "avatar" / "data" / "body mesh.bin")));
}

TEST_F(AvatarFiles, MissingBuffer) {
    const fs::path file = withExternalBuffer("missing.bin", {});
    const std::string message = inputErrorOf([&] { loadAvatar(file); });
    EXPECT_THAT(message, HasSubstr(file.string() + ": "));
    EXPECT_THAT(message, HasSubstr("File not found"));
    EXPECT_THAT(message, HasSubstr("missing.bin"));
}

TEST_F(AvatarFiles, ExternalUriOutsideTheFolderIsRefused) {
    const fs::path file = withExternalBuffer("../outside.bin", root / "outside.bin");
    EXPECT_THAT(inputErrorOf([&] { loadAvatar(file); }),
                HasSubstr("'../outside.bin': it is outside the avatar's folder"));
    // And in memory without a folder, nothing external is read at all.
    EXPECT_THAT(inputErrorOf([&] { parseAvatar(readWholeFile(file), "a.gltf", {}, false); }),
                HasSubstr("no folder to read it from"));
}

TEST_F(AvatarFiles, UnreadableFileAndUnknownExtension) {
    EXPECT_THAT(inputErrorOf([&] { loadAvatar(root / "none.glb"); }), HasSubstr("cannot read"));
    write(root / "a.fbx", "x");
    EXPECT_THAT(inputErrorOf([&] { loadAvatar(root / "a.fbx"); }), HasSubstr("a.fbx: not an avatar file"));
}

// --- Bad input: one refusal each, naming the file and the fault. -------------------------

std::string refusalOf(const std::string& bytes, bool binary, const std::string& name = "avatar.glb") {
    return inputErrorOf([&] { parseAvatar(bytes, name, {}, binary); });
}

TEST(AvatarGltfRefuses, NotGltf) {
    EXPECT_THAT(refusalOf("PK\x03\x04 this is a zip file, not glTF", true),
                HasSubstr("avatar.glb: not a glTF binary file"));
    EXPECT_THAT(refusalOf("PK\x03\x04 this is a zip file, not glTF", false, "a.gltf"),
                HasSubstr("a.gltf: not a glTF JSON file"));
}

TEST(AvatarGltfRefuses, TruncatedGlb) {
    const std::string glb = makeAvatar().glb();
    EXPECT_THAT(refusalOf(glb.substr(0, glb.size() / 2), true), HasSubstr("avatar.glb: not a glTF binary file"));
    EXPECT_THAT(refusalOf(glb.substr(0, 10), true), HasSubstr("avatar.glb: not a glTF binary file"));
}

TEST(AvatarGltfRefuses, MalformedJson) {
    const std::string text = makeAvatar().gltf();
    EXPECT_THAT(refusalOf(text.substr(0, text.size() - 40), false, "a.gltf"), HasSubstr("parse error"));
    EXPECT_THAT(refusalOf(std::string(100, '[') + std::string(100, ']'), false, "a.gltf"), HasSubstr("nested deeper"));
}

TEST(AvatarGltfRefuses, MalformedDataUri) {
    TestAvatar t = makeAvatar();
    Json d = Json::parse(t.gltf());
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64,!!!notbase64";
    EXPECT_THAT(refusalOf(d.dump(), false, "a.gltf"), HasSubstr("Failed to decode 'uri'"));
}

TEST(AvatarGltfRefuses, NoSkin) {
    TestAvatar t = makeAvatar();
    t.doc.erase("skins");
    t.doc["nodes"][1].erase("skin");
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("avatar.glb: no skin"));
}

TEST(AvatarGltfRefuses, MissingRequiredBonesAreAllNamed) {
    TestAvatar t = makeAvatar();
    t.doc["nodes"][t.node("LeftForeArm")]["name"] = "mixamorig:LeftElbow";
    t.doc["nodes"][t.node("RightForeArm")]["name"] = "mixamorig:RightElbow";
    EXPECT_EQ(refusalOf(t.glb(), true),
              "avatar.glb: not a humanoid the paper can fit: missing leftLowerArm, rightLowerArm");
}

TEST(AvatarGltfRefuses, BoneOnANodeOutsideTheSkeleton) {
    TestAvatar t = unnamedRig({});
    addVrm1(t);
    t.doc["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]["head"] = {{"node", 1}};  // the mesh node
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("humanoid bone head is node 1 'Body', which is not a joint"));
}

TEST(AvatarGltfRefuses, AbsurdScale) {
    RigOptions o;
    o.unit = 100;  // centimetres, without Mixamo's 0.01
    EXPECT_THAT(refusalOf(makeAvatar(o).glb(), true), HasSubstr("absurd scale: the avatar is 178 m tall"));
}

TEST(AvatarGltfRefuses, LyingDown) {
    TestAvatar t = makeAvatar();
    const glm::dquat onItsBack = glm::angleAxis(-kPi / 2, glm::dvec3(1, 0, 0));  // as a Z-up export
    t.doc["nodes"][0]["rotation"] = {onItsBack.x, onItsBack.y, onItsBack.z, onItsBack.w};
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("the head is not above the hips"));
}

TEST(AvatarGltfRefuses, MirroredRig) {
    TestAvatar t = makeAvatar();
    t.doc["nodes"][0]["scale"] = {-1.0, 1.0, 1.0};  // the left arm now at -x while it faces +Z
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("the toes point backwards: is the rig mirrored"));
}

TEST(AvatarGltfRefuses, ZeroLengthBone) {
    TestAvatar t = makeAvatar();
    t.doc["nodes"][t.node("LeftForeArm")]["translation"] = {0, 0, 0};
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("zero-length bones: leftLowerArm is at leftUpperArm"));
}

TEST(AvatarGltfRefuses, InfinityInATransform) {
    TestAvatar t = makeAvatar();
    t.doc["nodes"][0]["scale"] = {1e300, 1e300, 1e300};
    t.doc["nodes"][t.node("Hips")]["translation"] = {0, 1e300, 0};
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("'mixamorig:Hips': its transform overflows to infinity"));
    // JSON itself cannot carry one: tinygltf's parser refuses the number.
    std::string text = makeAvatar().gltf();
    text.insert(text.find("\"translation\":[") + 15, "1e999,");
    EXPECT_THAT(refusalOf(text, false, "a.gltf"), HasSubstr("number overflow"));
}

TEST(AvatarGltfRefuses, NanInAnAccessor) {
    TestAvatar t = makeAvatar();
    t.setFloat(t.positionsOffset + 4 * 7, std::numeric_limits<float>::quiet_NaN());
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("POSITION (accessor 0): element 2 is a NaN or infinity"));
}

TEST(AvatarGltfRefuses, InfinityInAnInverseBindMatrix) {
    TestAvatar t = makeAvatar();
    t.setFloat(t.matricesOffset + 64 * 3 + 4 * 12, std::numeric_limits<float>::infinity());
    EXPECT_THAT(refusalOf(t.glb(), true),
                HasSubstr("inverseBindMatrices (accessor 4): element 3 is a NaN or infinity"));
}

TEST(AvatarGltfRefuses, JointIndexBeyondTheSkin) {
    TestAvatar t = makeAvatar();
    t.bin[t.jointsOffset + 4 * 5] = static_cast<char>(200);
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("vertex 5 uses joint 200 of a skin with 23 joints"));
}

TEST(AvatarGltfRefuses, CyclicNodeGraph) {
    TestAvatar t = makeAvatar();
    t.doc["nodes"][t.node("Hips")]["children"].push_back(0);  // the armature under its own hips
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("the node graph has a cycle"));
}

TEST(AvatarGltfRefuses, MultiplyParentedNode) {
    TestAvatar t = makeAvatar();
    t.doc["nodes"][t.node("LeftHand")]["children"] = {t.node("RightHand")};
    EXPECT_THAT(refusalOf(t.glb(), true), HasSubstr("has two parents"));
}

}  // namespace
}  // namespace fa
