// make-avatar's skeleton: where the joints of a body with given proportions are, named as
// Mixamo names them, and the avatar that binds the body mesh to them.
#include "procedural_avatar.h"

#include <cmath>
#include <initializer_list>
#include <numbers>

#include "error.h"
#include "procedural_body.h"
#include "procedural_mesh.h"

namespace fa {
namespace procedural {
namespace {

// Fingers of a hand in Mixamo's order. Per finger: where its knuckle (joint 1) is, as fractions
// of the hand's length out from the wrist and of the palm's breadth forward (-Z) of the hand's
// axis; its length knuckle to tip as a fraction of the hand's; its splay in the T-pose, toward
// the front. Hand anthropometry after Buryte & Gilbert (adult means); the middle finger ends at
// the hand length by definition.
struct FingerPlan {
    const char* name;
    double out, forward, length, splayDegrees;
};
constexpr FingerPlan kFingers[4] = {
    {"Index", 0.55, 0.36, 0.39, 7.0},
    {"Middle", 0.56, 0.12, 0.44, 1.5},
    {"Ring", 0.54, -0.12, 0.41, -4.0},
    {"Pinky", 0.50, -0.35, 0.33, -10.0},
};
constexpr double kPalmBreadthOfHand = 0.47;
constexpr double kPhalanx[3] = {0.45, 0.30, 0.25};  // proximal, middle, distal: of the finger

}  // namespace

BodyLayout layoutBody(const AvatarProportions& p) {
    BodyLayout L;
    L.p = p;
    const double H = p.stature;
    L.scale = H / 1.75;
    // The head: the eye joints at eye height, the chin head_height below the top; the Head joint
    // (skull base, the head's pivot) 0.6 of the way from the eyes down to the chin.
    L.chinY = H - p.headHeight;
    const double headJointY = p.eyeHeight - 0.6 * (p.eyeHeight - L.chinY);
    L.head = Vec3(0, headJointY, 0);
    L.neck = Vec3(0, headJointY - p.neckLength, 0);
    // Shoulder joint centres below the neck's base: clavicles slope down to the acromion, the
    // joint centre lies under it (0.045 H, so that SA's shoulder joints are at 0.80 H).
    L.shoulderY = L.neck.y - 0.045 * H;
    // Hips joint above the hip joint centres, as in Mixamo's rigs (the pelvis's centre).
    L.hips = Vec3(0, p.legLength + 0.04 * H, 0);
    // Spine, Spine1, Spine2 at 20%, 43% and 70% of the way from Hips to Neck (Mixamo's spacing:
    // the bones lengthen toward the chest).
    auto spineAt = [&](double f) { return Vec3(0, L.hips.y + f * (L.neck.y - L.hips.y), 0); };
    L.spine = spineAt(0.20);
    L.spine1 = spineAt(0.433);
    L.spine2 = spineAt(0.70);
    // The navel: SA's golden-ratio landmark, 0.09 H above the hip joints.
    L.navelY = p.legLength + 0.09 * H;

    const double headDepth = 0.86 * p.headHeight;
    L.headCentre = Vec3(0, H - 0.47 * p.headHeight, -0.02 * L.scale);
    L.headTop = Vec3(0, H, L.headCentre.z);
    const double eyeZ = L.headCentre.z - 0.5 * headDepth + 0.024 * L.scale;

    for (int s = 0; s < 2; ++s) {
        BodyLayout::Side& side = L.side[s];
        const double x = side.sign = s == 0 ? -1.0 : 1.0;  // left is -X (the avatar faces -Z)
        side.eye = Vec3(x * 0.032 * L.scale, p.eyeHeight, eyeZ);
        side.clavicle = Vec3(x * 0.3 * p.shoulderWidth / 2, L.shoulderY + 0.4 * (L.neck.y - L.shoulderY), 0);
        side.shoulder = Vec3(x * p.shoulderWidth / 2, L.shoulderY, 0);
        side.elbow = side.shoulder + Vec3(x * p.upperArmLength, 0, 0);
        side.wrist = side.elbow + Vec3(x * p.forearmLength, 0, 0);

        // The hand in the T-pose: palm down, fingers straight and a little spread, the thumb
        // forward, outward and below the palm.
        const Vec3 out(x, 0, 0), forward(0, 0, -1), up(0, 1, 0);
        const double HL = p.handLength, palm = kPalmBreadthOfHand * HL;
        for (int f = 0; f < 4; ++f) {
            const FingerPlan& plan = kFingers[f];
            const double a = plan.splayDegrees * std::numbers::pi / 180;
            const Vec3 dir = std::cos(a) * out + std::sin(a) * forward;
            auto& joints = side.fingers[f + 1];
            joints[0] = side.wrist + plan.out * HL * out + plan.forward * palm * forward;
            double along = 0;
            for (int k = 0; k < 3; ++k) {
                along += kPhalanx[k] * plan.length * HL;
                joints[k + 1] = joints[0] + along * dir;
            }
        }
        auto& thumb = side.fingers[0];
        thumb[0] = side.wrist + 0.10 * HL * out + 0.22 * palm * forward - 0.012 * L.scale * up;
        const Vec3 metacarpal = glm::normalize(0.45 * out + 0.75 * forward - 0.40 * up);
        const Vec3 phalanges = glm::normalize(0.70 * out + 0.62 * forward - 0.25 * up);
        thumb[1] = thumb[0] + 0.25 * HL * metacarpal;
        thumb[2] = thumb[1] + 0.17 * HL * phalanges;
        thumb[3] = thumb[2] + 0.15 * HL * phalanges;

        // Legs straight down under the hip joints; ankle height 0.039 H (Drillis & Contini).
        const double ankleY = 0.039 * H;
        const double shin = (p.legLength - ankleY) / (1 + p.thighShinRatio);
        side.hip = Vec3(x * p.hipWidth / 2, p.legLength, 0);
        side.knee = Vec3(side.hip.x, ankleY + shin, 0);
        side.ankle = Vec3(side.hip.x, ankleY, 0);
        // The foot: the heel 0.21 of its length behind the ankle, the ball (ToeBase) 0.72 of it
        // forward of the heel.
        const double FL = p.footLength;
        side.heel = Vec3(side.hip.x, 0, 0.21 * FL);
        side.ball = Vec3(side.hip.x, 0.085 * FL, side.heel.z - 0.72 * FL);
        side.toeTip = Vec3(side.hip.x, 0.045 * FL, side.heel.z - FL);
    }
    return L;
}

namespace {

struct SkeletonBuild {
    Skeleton skeleton;
    JointIndices joints;
    std::vector<Vec3> model;  // model-space position of each joint

    int add(const std::string& name, int parent, const Vec3& at) {
        SkeletonJoint j;
        j.name = name;
        j.parent = parent;
        j.translation = parent < 0 ? at : at - model[parent];
        skeleton.joints.push_back(j);
        model.push_back(at);
        return static_cast<int>(model.size()) - 1;
    }

    // A joint of a chain: its name after the chain's prefix, its model-space position, and where
    // its index goes.
    struct Link {
        const char* name;
        Vec3 at;
        int* index;
    };
    // Adds the links below `parent` in order, each the child of the one before.
    void addChain(const std::string& prefix, int parent, std::initializer_list<Link> links) {
        for (const Link& l : links) parent = *l.index = add(prefix + l.name, parent, l.at);
    }
};

SkeletonBuild buildSkeleton(const AvatarProportions& p, const std::string& name) {
    if (auto fault = proportionsFault(p)) throw InputError(name + ": " + *fault);
    const BodyLayout L = layoutBody(p);
    SkeletonBuild b;
    JointIndices& J = b.joints;
    b.addChain("", -1, {{"Hips", L.hips, &J.hips}, {"Spine", L.spine, &J.spine}, {"Spine1", L.spine1, &J.spine1},
                        {"Spine2", L.spine2, &J.spine2}, {"Neck", L.neck, &J.neck}, {"Head", L.head, &J.head},
                        {"HeadTop_End", L.headTop, &J.headTop}});
    J.side[0].eye = b.add("LeftEye", J.head, L.side[0].eye);
    J.side[1].eye = b.add("RightEye", J.head, L.side[1].eye);
    static const char* kFingerNames[5] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
    for (int s = 0; s < 2; ++s) {
        const std::string lr = s == 0 ? "Left" : "Right";
        const BodyLayout::Side& side = L.side[s];
        JointIndices::Side& js = J.side[s];
        b.addChain(lr, J.spine2, {{"Shoulder", side.clavicle, &js.shoulder}, {"Arm", side.shoulder, &js.arm},
                                  {"ForeArm", side.elbow, &js.foreArm}, {"Hand", side.wrist, &js.hand}});
        for (int f = 0; f < 5; ++f) {
            int parent = js.hand;
            for (int k = 0; k < 4; ++k)
                parent = js.fingers[f][k] = b.add(lr + "Hand" + kFingerNames[f] + std::to_string(k + 1), parent,
                                                  side.fingers[f][k]);
        }
    }
    for (int s = 0; s < 2; ++s) {
        JointIndices::Side& js = J.side[s];
        const BodyLayout::Side& side = L.side[s];
        b.addChain(s == 0 ? "Left" : "Right", J.hips,
                   {{"UpLeg", side.hip, &js.upLeg}, {"Leg", side.knee, &js.leg}, {"Foot", side.ankle, &js.foot},
                    {"ToeBase", side.ball, &js.toeBase}, {"Toe_End", side.toeTip, &js.toeEnd}});
    }

    Skeleton& sk = b.skeleton;
    auto map = [&](HumanBone bone, int joint) { sk.bone[index(bone)] = joint; };
    map(HumanBone::Hips, J.hips);
    map(HumanBone::Spine, J.spine);
    map(HumanBone::Chest, J.spine1);
    map(HumanBone::UpperChest, J.spine2);
    map(HumanBone::Neck, J.neck);
    map(HumanBone::Head, J.head);
    map(HumanBone::LeftEye, J.side[0].eye);
    map(HumanBone::RightEye, J.side[1].eye);
    const HumanBone arms[2][4] = {
        {HumanBone::LeftShoulder, HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand},
        {HumanBone::RightShoulder, HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand}};
    const HumanBone legs[2][4] = {
        {HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot, HumanBone::LeftToes},
        {HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot, HumanBone::RightToes}};
    for (int s = 0; s < 2; ++s) {
        const JointIndices::Side& js = J.side[s];
        map(arms[s][0], js.shoulder);
        map(arms[s][1], js.arm);
        map(arms[s][2], js.foreArm);
        map(arms[s][3], js.hand);
        map(legs[s][0], js.upLeg);
        map(legs[s][1], js.leg);
        map(legs[s][2], js.foot);
        map(legs[s][3], js.toeBase);
    }
    J.count = static_cast<int>(sk.joints.size());
    sk.eyeHeight = 0.5 * (L.side[0].eye.y + L.side[1].eye.y);
    sk.eyeHeightSource = "eye bones";
    return b;
}

}  // namespace
}  // namespace procedural

Skeleton makeProceduralSkeleton(const AvatarProportions& p, const std::string& name) {
    return procedural::buildSkeleton(p, name).skeleton;
}

Avatar makeProceduralAvatar(const AvatarProportions& p, const std::string& name) {
    using namespace procedural;
    SkeletonBuild build = buildSkeleton(p, name);
    Avatar avatar;
    avatar.name = name;
    avatar.skeleton = std::move(build.skeleton);
    for (const glm::dmat4& m : modelTransforms(avatar.skeleton)) avatar.inverseBind.push_back(glm::inverse(m));

    const BodyShape shape(layoutBody(p), build.joints);
    const BodyMesh mesh = meshBody(shape);

    // One primitive per material; a vertex on a seam between materials is in both.
    static const char* kNames[kMaterialCount] = {"skin", "shirt", "trousers", "dark"};
    const bool male = p.gender == BodyGender::Male;
    // Linear RGB: a light skin tone, a blue shirt (a teal one for the female avatars, so that a
    // mirror tells the two apart at a glance), grey-blue trousers, near-black hair and shoes.
    const glm::vec4 colours[kMaterialCount] = {
        {0.80f, 0.53f, 0.40f, 1.0f},
        male ? glm::vec4(0.12f, 0.24f, 0.55f, 1.0f) : glm::vec4(0.10f, 0.45f, 0.42f, 1.0f),
        {0.16f, 0.17f, 0.22f, 1.0f},
        {0.035f, 0.025f, 0.02f, 1.0f},
    };
    for (int m = 0; m < kMaterialCount; ++m) {
        AvatarPrimitive prim;
        prim.material = m;
        std::vector<std::uint32_t> remap(mesh.positions.size(), UINT32_MAX);
        for (size_t t = 0; t < mesh.triangleMaterial.size(); ++t) {
            if (mesh.triangleMaterial[t] != m) continue;
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t v = mesh.triangles[3 * t + c];
                if (remap[v] == UINT32_MAX) {
                    remap[v] = static_cast<std::uint32_t>(prim.vertices.size());
                    AvatarVertex av;
                    av.position = glm::vec3(mesh.positions[v]);
                    av.normal = glm::vec3(mesh.normals[v]);
                    // In single precision the weights must still sum to 1 (glTF checks the float
                    // sum): the rounding goes to the largest.
                    float sum = 0;
                    for (int k = 0; k < 4; ++k) {
                        av.joints[k] = static_cast<std::uint16_t>(mesh.weights[v].joint[k]);
                        av.weights[k] = static_cast<float>(mesh.weights[v].weight[k]);
                        if (k > 0) sum += av.weights[k];
                    }
                    av.weights[0] = 1.0f - sum;
                    prim.vertices.push_back(av);
                }
                prim.indices.push_back(remap[v]);
            }
        }
        if (prim.indices.empty()) continue;
        AvatarMaterial material;
        material.name = kNames[m];
        material.baseColor = colours[m];
        avatar.materials.push_back(material);
        prim.material = static_cast<int>(avatar.materials.size()) - 1;
        avatar.primitives.push_back(std::move(prim));
    }
    return avatar;
}

}  // namespace fa
