// The spring-bone step (engine/anim/spring_bone_job.h) and its fixed-rate clock
// (engine/anim/spring_bone_animator.h) against the VRM specification's algorithm: where a chain
// settles under gravity (the balance of stiffness and gravity, worked out here), that it comes
// to rest when its parent stands still, colliders, the centre frame, and the off switch.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "spring_bone_animator.h"
#include "spring_bone_job.h"

namespace fa {
namespace {

constexpr float kDt = 1.0f / 90.0f;
constexpr double kDegree = 3.14159265358979 / 180;

// A root joint at the origin and a chain of `bones` spring joints along +X, `length` apart,
// each one's tail the next joint (the last one's `length` on).
struct Chain {
    FittedSkeleton fitted;
    SpringBones springs;
};

Chain makeChain(int bones, float length, float stiffness, float gravityPower, float dragForce) {
    Chain c;
    c.fitted.skeleton.joints.push_back({"root", -1, Vec3(0.0), Quat(1, 0, 0, 0), Vec3(1.0)});
    for (int b = 0; b < bones; ++b) {
        c.fitted.skeleton.joints.push_back(
            {"bone" + std::to_string(b), b, b == 0 ? Vec3(0.0) : Vec3(length, 0, 0), Quat(1, 0, 0, 0), Vec3(1.0)});
        SpringJoint s;
        s.joint = b + 1;
        s.tail = glm::vec3(length, 0, 0);
        s.stiffness = stiffness;
        s.gravityPower = gravityPower;
        s.dragForce = dragForce;
        c.springs.joints.push_back(s);
    }
    return c;
}

std::vector<glm::mat4> restPose(const Chain& c, const glm::mat4& place = glm::mat4(1.0f)) {
    std::vector<glm::mat4> out;
    for (const glm::dmat4& m : modelTransforms(c.fitted.skeleton)) out.push_back(place * glm::mat4(m));
    return out;
}

glm::vec3 at(const std::vector<glm::mat4>& model, int j) { return glm::vec3(model[j][3]); }

// Where each bone of the chain settles, worked out from the step's fixed point: with the tail
// still (current = previous), the step adds deltaTime (k r + g gravityDir) to the tail and puts
// it back at the bone's length, which leaves it where it was only if it lies along
// F = k r + g gravityDir. So each bone points along normalize(k r + g down), r being its rest
// direction as its parent now turns it: the parent's settled direction, the chain being
// straight at rest.
std::vector<glm::dvec3> settledDirections(int bones, double k, double g, const glm::dvec3& rest,
                                          const glm::dvec3& down) {
    std::vector<glm::dvec3> out;
    glm::dvec3 r = rest;
    for (int b = 0; b < bones; ++b) {
        r = glm::normalize(k * r + g * down);
        out.push_back(r);
    }
    return out;
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) / kDegree;
}

struct Stepper {
    SpringBoneRig rig;
    SpringBoneState state;
    SpringBoneJob job;
    explicit Stepper(const Chain& c) : rig(c.springs, c.fitted) {
        state.reset(rig);
        job.rig = &rig;
        job.state = &state;
    }
    void step(std::vector<glm::mat4>& model, float dt = kDt) {
        job.model = model;
        job.deltaTime = dt;
        ASSERT_TRUE(job.Validate());
        ASSERT_TRUE(job.Run());
    }
};

// Each case again under a moved and a turned (about the vertical, gravity's axis) parent: the
// chain settles the same way relative to its parent.
class SpringUnderParent : public ::testing::TestWithParam<int> {};

glm::mat4 placeOf(int which) {
    if (which == 1) return glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 0.8f, -2.0f));
    if (which == 2)
        return glm::translate(glm::mat4(1.0f), glm::vec3(-0.5f, 1.0f, 0.3f)) *
               glm::rotate(glm::mat4(1.0f), glm::radians(130.0f), glm::vec3(0, 1, 0));
    return glm::mat4(1.0f);
}

TEST_P(SpringUnderParent, AChainUnderGravitySettlesWhereStiffnessBalancesGravity) {
    const glm::mat4 place = placeOf(GetParam());
    const float k = 1.0f, g = 0.6f;
    const Chain c = makeChain(3, 0.05f, k, g, 0.4f);
    Stepper s(c);
    std::vector<glm::mat4> model = restPose(c, place);
    for (int n = 0; n < 3000; ++n) {
        model = restPose(c, place);
        s.step(model);
    }
    const glm::dvec3 rest = glm::dvec3(glm::mat3(place) * glm::vec3(1, 0, 0));
    const std::vector<glm::dvec3> expected = settledDirections(3, k, g, rest, {0, -1, 0});
    for (int b = 0; b < 3; ++b) {
        const glm::dvec3 bone = glm::dvec3(glm::vec3(model[b + 1] * glm::vec4(0.05f, 0, 0, 1)) - at(model, b + 1));
        EXPECT_LT(angleDeg(bone, expected[b]), 0.05) << "bone " << b;  // a twentieth of a degree
        EXPECT_NEAR(glm::length(bone), 0.05, 1e-6) << "the bone keeps its length";
        // The joint turned so that its next joint sits at its tail.
        if (b < 2) {
            EXPECT_LT(glm::length(at(model, b + 2) - glm::vec3(model[b + 1] * glm::vec4(0.05f, 0, 0, 1))), 1e-6f);
        }
    }
    // The first bone hangs atan(g / k) below its rest direction: 31 degrees here.
    EXPECT_NEAR(angleDeg(glm::dvec3(at(model, 2) - at(model, 1)), rest), std::atan2(g, k) / kDegree, 0.05);
}

TEST_P(SpringUnderParent, AChainComesToRestWhenItsParentStandsStill) {
    const glm::mat4 place = placeOf(GetParam());
    const Chain c = makeChain(4, 0.04f, 0.8f, 0.3f, 0.3f);
    Stepper s(c);
    std::vector<glm::mat4> model;
    // The parent swings back and forth for a second, then stands still for ten.
    for (int n = 0; n < 990; ++n) {
        const float t = n * kDt;
        const float sway = t < 1.0f ? 0.2f * std::sin(6.0f * t) : 0.2f * std::sin(6.0f);
        model = restPose(c, place * glm::translate(glm::mat4(1.0f), glm::vec3(sway, 0, 0.5f * sway)));
        s.step(model);
    }
    for (size_t b = 0; b < s.state.currentTail.size(); ++b)
        EXPECT_LT(glm::length(s.state.currentTail[b] - s.state.previousTail[b]), 1e-6f)
            << "bone " << b << " still moves (metres per step)";
    const glm::dvec3 rest = glm::dvec3(glm::mat3(place) * glm::vec3(1, 0, 0));
    const std::vector<glm::dvec3> expected = settledDirections(4, 0.8, 0.3, rest, {0, -1, 0});
    for (int b = 0; b < 3; ++b)
        EXPECT_LT(angleDeg(glm::dvec3(at(model, b + 2) - at(model, b + 1)), expected[b]), 0.05) << "bone " << b;
}

INSTANTIATE_TEST_SUITE_P(Parents, SpringUnderParent, ::testing::Values(0, 1, 2),
                         [](const auto& info) { return std::string(info.param == 0 ? "Identity" : info.param == 1 ? "Moved" : "MovedAndTurned"); });

// The specification's step for one bone and one collider, written out plainly in double
// precision: what the engine's float step must follow.
glm::dvec3 specStep(const glm::dvec3& p, const glm::dvec3& restDir, double length, glm::dvec3& current,
                    glm::dvec3& previous, double k, double drag, const glm::dvec3& a, const glm::dvec3& b, double reach) {
    glm::dvec3 next = current + (current - previous) * (1 - drag) + double(kDt) * k * restDir;
    next = p + glm::normalize(next - p) * length;
    const glm::dvec3 ab = b - a;
    const double t = glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(next - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
    const glm::dvec3 nearest = a + t * ab;
    if (glm::length(next - nearest) < reach) {
        next = nearest + glm::normalize(next - nearest) * reach;
        next = p + glm::normalize(next - p) * length;
    }
    previous = current;
    current = next;
    return next;
}

// One bone hanging straight down, 0.2 m, pulled back toward its rest direction, into a collider
// that its rest tail sits inside of.
void expectPushedOut(bool capsule) {
    Chain c;
    c.fitted.skeleton.joints.push_back({"root", -1, Vec3(0.0), Quat(1, 0, 0, 0), Vec3(1.0)});
    c.fitted.skeleton.joints.push_back({"bone", 0, Vec3(0.0), Quat(1, 0, 0, 0), Vec3(1.0)});
    SpringJoint j;
    j.joint = 1;
    j.tail = glm::vec3(0, -0.2f, 0);
    j.stiffness = 1.0f;
    j.gravityPower = 0.0f;
    j.dragForce = 0.4f;
    j.hitRadius = 0.02f;
    j.colliderCount = 1;
    c.springs.joints.push_back(j);
    SpringCollider collider;
    collider.joint = 0;
    collider.offset = capsule ? glm::vec3(0.02f, -0.2f, -0.1f) : glm::vec3(0.02f, -0.2f, 0.0f);
    collider.tail = glm::vec3(0.02f, -0.2f, 0.1f);
    collider.capsule = capsule;
    collider.radius = 0.05f;
    c.springs.colliders.push_back(collider);
    c.springs.jointColliders.push_back(0);
    Stepper s(c);
    glm::dvec3 current(0, -0.2, 0), previous = current;
    const glm::dvec3 a(collider.offset), b = capsule ? glm::dvec3(collider.tail) : a;
    const double reach = 0.05 + 0.02;
    std::vector<glm::mat4> model;
    for (int n = 0; n < 300; ++n) {
        model = restPose(c);
        s.step(model);
        if (n == 0) continue;  // the first run puts the tail at rest
        const glm::dvec3 spec = specStep({0, 0, 0}, {0, -1, 0}, 0.2, current, previous, 1.0, 0.4, a, b, reach);
        const glm::dvec3 tail(s.state.currentTail[0]);
        ASSERT_LT(glm::length(tail - spec), 1e-5) << "step " << n << ": 0.01 mm from the specification's step";
    }
    const glm::dvec3 tail(s.state.currentTail[0]);
    // Pushed out to radius + hitRadius from the sphere's centre (the capsule's axis), within the
    // millimetre the re-lengthening after the push gives back, and away from the collider (-X).
    const glm::dvec3 axisPoint = capsule ? glm::dvec3(0.02, -0.2, tail.z) : a;
    EXPECT_GT(glm::length(tail - axisPoint), reach - 1e-3);
    EXPECT_LT(tail.x, -0.04);
    EXPECT_NEAR(glm::length(tail), 0.2, 1e-6);
    // The joint points at the tail.
    EXPECT_LT(glm::length(glm::dvec3(glm::vec3(model[1] * glm::vec4(0, -0.2f, 0, 1))) - tail), 1e-6);
}

TEST(SpringBoneJob, ASphereColliderPushesTheTailOutToRadiusPlusHitRadius) { expectPushedOut(false); }
TEST(SpringBoneJob, ACapsuleColliderPushesTheTailOutToRadiusPlusHitRadius) { expectPushedOut(true); }

TEST(SpringBoneJob, TailsInTheCentresFrameMoveWithIt) {
    // The root jumps a metre: tails kept in its frame jump with it and the chain does not swing.
    Chain c = makeChain(2, 0.05f, 1.0f, 0.0f, 0.4f);
    for (SpringJoint& j : c.springs.joints) j.center = 0;
    Stepper s(c);
    std::vector<glm::mat4> model = restPose(c);
    s.step(model);
    model = restPose(c, glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));
    s.step(model);
    EXPECT_LT(angleDeg(glm::dvec3(at(model, 2) - at(model, 1)), {1, 0, 0}), 1e-3);

    // Without the centre, the same jump leaves the tail behind: the bone swings round.
    for (SpringJoint& j : c.springs.joints) j.center = -1;
    Stepper free(c);
    model = restPose(c);
    free.step(model);
    model = restPose(c, glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));
    free.step(model);
    EXPECT_GT(angleDeg(glm::dvec3(at(model, 2) - at(model, 1)), {1, 0, 0}), 90.0);
}

TEST(SpringBoneJob, ValidateRefusesAPoseOfTheWrongSizeAndABadTimeStep) {
    const Chain c = makeChain(2, 0.05f, 1.0f, 0.5f, 0.4f);
    Stepper s(c);
    std::vector<glm::mat4> model = restPose(c);
    s.job.model = model;
    EXPECT_TRUE(s.job.Validate());
    std::vector<glm::mat4> shorter(model.begin(), model.end() - 1);
    s.job.model = shorter;
    EXPECT_FALSE(s.job.Validate());
    EXPECT_FALSE(s.job.Run());
    s.job.model = model;
    s.job.deltaTime = std::nanf("");
    EXPECT_FALSE(s.job.Validate());
    s.job.deltaTime = -kDt;
    EXPECT_FALSE(s.job.Validate());
}

TEST(SpringBoneJob, EveryInstructionSetGivesTheSameTails) {
    // The portable copy and the x86-64-v3 one (engine/anim/cpu_dispatch.h) on a swaying chain with
    // a collider: the same tails to a micrometre (FMA rounds differently, no more).
    Chain c = makeChain(4, 0.04f, 0.8f, 0.3f, 0.3f);
    SpringCollider collider;
    collider.joint = 0;
    collider.offset = glm::vec3(0.1f, -0.05f, 0.0f);
    collider.radius = 0.04f;
    c.springs.colliders.push_back(collider);
    c.springs.jointColliders.push_back(0);
    for (SpringJoint& j : c.springs.joints) j.colliderCount = 1;
    const cpu::Path best = cpu::best();
    std::vector<std::vector<glm::vec3>> tails;
    for (cpu::Path path : {cpu::Path::Portable, best}) {
        cpu::use(path);
        Stepper s(c);
        std::vector<glm::mat4> model;
        for (int n = 0; n < 300; ++n) {
            model = restPose(c, glm::translate(glm::mat4(1.0f), glm::vec3(0.1f * std::sin(0.05f * n), 0, 0)));
            s.step(model);
        }
        tails.push_back(s.state.currentTail);
    }
    cpu::use(best);
    for (size_t b = 0; b < tails[0].size(); ++b) EXPECT_LT(glm::length(tails[0][b] - tails[1][b]), 1e-6f) << "bone " << b;
}

TEST(SpringBoneAnimator, OffLeavesThePoseExactlyAsSolved) {
    const Chain c = makeChain(3, 0.05f, 1.0f, 0.6f, 0.4f);
    SpringBoneAnimator off(c.springs, c.fitted, false);
    SpringBoneAnimator none(SpringBones{}, c.fitted, true);
    EXPECT_FALSE(off.active());
    EXPECT_FALSE(none.active());
    for (int n = 0; n < 200; ++n) {
        const std::vector<glm::mat4> solved =
            restPose(c, glm::translate(glm::mat4(1.0f), glm::vec3(0.3f * std::sin(0.1f * n), 0, 0)));
        std::vector<glm::mat4> a = solved, b = solved;
        off.animate(n * kDt, a);
        none.animate(n * kDt, b);
        ASSERT_EQ(std::memcmp(a.data(), solved.data(), solved.size() * sizeof(glm::mat4)), 0) << "frame " << n;
        ASSERT_EQ(std::memcmp(b.data(), solved.data(), solved.size() * sizeof(glm::mat4)), 0) << "frame " << n;
    }
    // On, the same poses do move the chain: the switch is what kept it still.
    SpringBoneAnimator on(c.springs, c.fitted, true);
    std::vector<glm::mat4> moved = restPose(c);
    for (int n = 0; n < 90; ++n) {
        moved = restPose(c);
        on.animate(n * kDt, moved);
    }
    EXPECT_GT(angleDeg(glm::dvec3(at(moved, 2) - at(moved, 1)), {1, 0, 0}), 5.0);
}

TEST(SpringBoneAnimator, StepsAtNinetyHertzWhateverTheFrameRate) {
    // Frames at 60 Hz and at 144 Hz over the same second: the same 90 steps on the same pose,
    // so the same tails to the bit.
    const Chain c = makeChain(3, 0.05f, 1.0f, 0.6f, 0.4f);
    SpringBoneAnimator slow(c.springs, c.fitted, true), fast(c.springs, c.fitted, true);
    std::vector<glm::mat4> model;
    for (int n = 0; n <= 60; ++n) {
        model = restPose(c);
        slow.animate(n / 60.0, model);
    }
    for (int n = 0; n <= 144; ++n) {
        model = restPose(c);
        fast.animate(n / 144.0, model);
    }
    ASSERT_EQ(slow.state().currentTail.size(), 3u);
    for (size_t b = 0; b < 3; ++b) {
        EXPECT_EQ(slow.state().currentTail[b], fast.state().currentTail[b]) << "bone " << b;
        EXPECT_EQ(slow.state().previousTail[b], fast.state().previousTail[b]) << "bone " << b;
    }
    // And they did move: 90 steps of gravity.
    EXPECT_GT(glm::length(slow.state().currentTail[0] - glm::vec3(0.05f, 0, 0)), 0.005f);
}

TEST(SpringBoneAnimator, TimeGoingBackStartsAgainAtRest) {
    const Chain c = makeChain(2, 0.05f, 1.0f, 0.6f, 0.4f);
    SpringBoneAnimator a(c.springs, c.fitted, true);
    std::vector<glm::mat4> model;
    for (int n = 0; n < 90; ++n) {
        model = restPose(c);
        a.animate(10.0 + n * kDt, model);
    }
    model = restPose(c);
    a.animate(0.0, model);
    EXPECT_LT(glm::length(at(model, 2) - glm::vec3(0.05f, 0, 0)), 1e-6f);
}

}  // namespace
}  // namespace fa
