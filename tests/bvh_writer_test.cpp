// The BVH writer (engine/io/bvh_writer.h): its Euler angles, and a file read back by a small
// reader of the format's grammar here, whose forward kinematics must put every joint where
// the frames had it. Blender's reading of `animate --bvh` is checked by tests/blender_check.py
// (CTest export.blender; tests/bench/README.md, "BVH in Blender").
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "bvh_writer.h"
#include "error.h"

namespace fa {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dmat3 zxy(double a, double b, double c) {  // degrees
    const auto R = [](double deg, Vec3 axis) { return glm::dmat3(glm::rotate(glm::dmat4(1.0), deg * kPi / 180, axis)); };
    return R(a, {0, 0, 1}) * R(b, {1, 0, 0}) * R(c, {0, 1, 0});
}

TEST(BvhEuler, ZxyAnglesRebuildTheRotation) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-179, 179), pitch(-89, 89);
    for (int i = 0; i < 1000; ++i) {
        const glm::dmat3 r = zxy(angle(rng), pitch(rng), angle(rng));
        const Vec3 e = eulerZXYDegrees(r);
        const glm::dmat3 back = zxy(e.x, e.y, e.z);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) ASSERT_NEAR(back[c][k], r[c][k], 1e-9) << i;
    }
}

TEST(BvhEuler, GimbalLockStillRebuildsTheRotation) {
    for (double b : {90.0, -90.0}) {
        const glm::dmat3 r = zxy(30, b, 40);
        const Vec3 e = eulerZXYDegrees(r);
        EXPECT_NEAR(std::abs(e.y), 90, 1e-6);
        EXPECT_EQ(e.z, 0);
        const glm::dmat3 back = zxy(e.x, e.y, e.z);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[c][k], r[c][k], 1e-9);
    }
}

// A root, a spine of two joints with rest rotations, and two leaves; one leaf named as the
// format does not allow.
Skeleton smallSkeleton() {
    Skeleton s;
    s.joints = {{"Armature", -1, {0, 0, 0}, {1, 0, 0, 0}, {1, 1, 1}},
                {"Hips", 0, {0, 0.9, 0}, glm::angleAxis(0.3, Vec3(0, 1, 0)), {1, 1, 1}},
                {"Spine", 1, {0, 0.2, 0.01}, glm::angleAxis(-0.2, Vec3(1, 0, 0)), {1, 1, 1}},
                {"left leg", 1, {0.1, -0.05, 0}, {1, 0, 0, 0}, {1, 1, 1}},
                {"Spine", 2, {0, 0.25, 0}, {1, 0, 0, 0}, {1, 1, 1}}};
    s.bone[index(HumanBone::Hips)] = 1;
    return s;
}

std::vector<glm::dmat4> pose(const Skeleton& s, const std::vector<Quat>& turns, const Vec3& move) {
    std::vector<glm::dmat4> world(s.joints.size());
    for (size_t j = 0; j < s.joints.size(); ++j) {
        const SkeletonJoint& sj = s.joints[j];
        const glm::dmat4 local = glm::translate(glm::dmat4(1.0), sj.translation + (j == 0 ? move : Vec3(0.0))) *
                                 glm::mat4_cast(sj.rotation * turns[j]);
        world[j] = sj.parent < 0 ? local : world[sj.parent] * local;
    }
    return world;
}

// The format's grammar, enough to read back what the writer writes: names, offsets, channel
// counts, and the frames' numbers; joint positions by forward kinematics with R = Rz Rx Ry.
struct ReadBvh {
    std::vector<std::string> names;
    std::vector<int> parents;
    std::vector<Vec3> offsets;
    std::vector<std::vector<double>> frames;
    double frameTime = 0;

    explicit ReadBvh(const std::string& text) {
        std::istringstream in(text);
        std::string word;
        std::vector<int> stack;
        bool endSite = false;
        while (in >> word && word != "MOTION") {
            if (word == "ROOT" || word == "JOINT") {
                names.emplace_back();
                in >> names.back();
                parents.push_back(stack.empty() ? -1 : stack.back());
                offsets.emplace_back(0.0);
            } else if (word == "End") {
                in >> word;
                endSite = true;
            } else if (word == "{") {
                stack.push_back(endSite ? -2 : static_cast<int>(names.size()) - 1);
                endSite = false;
            } else if (word == "}") {
                stack.pop_back();
            } else if (word == "OFFSET") {
                Vec3 o;
                in >> o.x >> o.y >> o.z;
                if (stack.back() >= 0) offsets[stack.back()] = o;
            } else if (word == "CHANNELS") {
                int n = 0;
                in >> n;
                for (int i = 0; i < n; ++i) in >> word;
            }
        }
        size_t count = 0;
        in >> word >> count >> word >> word >> frameTime;
        for (size_t f = 0; f < count; ++f) {
            frames.emplace_back(6 + 3 * (names.size() - 1));
            for (double& v : frames.back()) in >> v;
        }
    }
    std::vector<Vec3> positions(size_t f) const {
        std::vector<glm::dmat4> world(names.size());
        const std::vector<double>& v = frames[f];
        size_t at = 0;
        for (size_t j = 0; j < names.size(); ++j) {
            Vec3 t = offsets[j];
            if (parents[j] < 0) t = {v[0], v[1], v[2]}, at = 3;
            const glm::dmat4 local = glm::translate(glm::dmat4(1.0), t) * glm::dmat4(zxy(v[at], v[at + 1], v[at + 2]));
            at += 3;
            world[j] = parents[j] < 0 ? local : world[parents[j]] * local;
        }
        std::vector<Vec3> out;
        for (const glm::dmat4& w : world) out.emplace_back(w[3]);
        return out;
    }
};

TEST(BvhWriter, ReadBackEveryJointIsWhereTheFrameHadIt) {
    const Skeleton s = smallSkeleton();
    std::vector<std::vector<glm::dmat4>> frames;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int f = 0; f < 20; ++f) {
        std::vector<Quat> turns;
        for (size_t j = 0; j < s.joints.size(); ++j)
            turns.push_back(glm::angleAxis(2.0 * u(rng), glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0, 0, 0.01))));
        frames.push_back(pose(s, turns, Vec3(u(rng), 0.1 * u(rng), u(rng))));
    }
    BvhWriter writer(s, frames.size(), 1.0 / 90);
    for (const auto& f : frames) writer.frame(f);
    const std::string text = writer.finish();
    const ReadBvh read(text);
    EXPECT_THAT(read.names, testing::ElementsAre("Armature", "hips", "Spine", "Spine_2", "left_leg"));
    ASSERT_EQ(read.frames.size(), frames.size());
    EXPECT_NEAR(read.frameTime, 1.0 / 90, 1e-9);
    // The reader's joints are in the file's (depth-first) order: Armature, hips, Spine, Spine_2, left_leg.
    const int fileToJoint[] = {0, 1, 2, 4, 3};
    for (size_t f = 0; f < frames.size(); ++f) {
        const std::vector<Vec3> p = read.positions(f);
        for (int j = 0; j < 5; ++j)
            EXPECT_LT(glm::length(p[j] - Vec3(frames[f][fileToJoint[j]][3])), 2e-6) << "frame " << f << " joint " << j;
    }
    EXPECT_NE(text.find("End Site"), std::string::npos);
}

TEST(BvhWriter, BadFramesAreRefusedNamingWhatIsWrong) {
    const Skeleton s = smallSkeleton();
    BvhWriter writer(s, 2, 1.0 / 90);
    std::vector<glm::dmat4> world = pose(s, std::vector<Quat>(5, Quat(1, 0, 0, 0)), Vec3(0.0));
    world.pop_back();
    EXPECT_THROW(
        try { writer.frame(world); } catch (const InputError& e) {
            EXPECT_THAT(e.what(), testing::HasSubstr("frame 0 has 4 joints, the skeleton 5"));
            throw;
        },
        InputError);
    world = pose(s, std::vector<Quat>(5, Quat(1, 0, 0, 0)), Vec3(0.0));
    world[2] = glm::scale(world[2], Vec3(2.0));
    EXPECT_THROW(writer.frame(world), InputError);
    world[2] = glm::dmat4(std::nan(""));
    EXPECT_THROW(writer.frame(world), InputError);
    EXPECT_THROW(writer.finish(), InputError);  // none of the two frames came
    EXPECT_THROW(BvhWriter(s, 1, 0.0), InputError);
    Skeleton twoRoots = s;
    twoRoots.joints[3].parent = -1;
    EXPECT_THROW(BvhWriter(twoRoots, 1, 1.0), InputError);
}

}  // namespace
}  // namespace fa
