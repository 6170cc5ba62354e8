// VRM's first person in the renderer (engine/render/first_person.h, issue 21): from the eyes,
// a head that surrounds them with double-sided material never fills the picture, while the
// reflection and any view not from the eyes show the whole avatar.
#include <gtest/gtest.h>

#include <cstdio>

#include "avatar_parts.h"
#include "avatar_picture.h"
#include "avatar_source.h"
#include "first_person.h"

namespace fa::render {
namespace {

using namespace gpu_test;

class RenderFirstPerson : public AvatarPictureSuite {
protected:
    // SA_male in its rest pose, one green double-sided material, its head three times its
    // size about the eyes: a head that surrounds them beyond the near plane, as a voxel
    // avatar's box head does, with no face of it culled.
    static Avatar doubleSidedHead() {
        Avatar a = withMaterial(resolveAvatar("SA_male"), glm::vec4(0.1f, 0.7f, 0.1f, 1.0f), -1);
        a.materials[0].doubleSided = true;
        const glm::vec3 eyes(eyesOf(a));
        const std::vector<bool> head = firstPersonHeadJoints(a);
        for (AvatarPrimitive& p : a.primitives)
            for (AvatarVertex& v : p.vertices)
                if (head[v.joints[0]] && v.weights[0] >= 0.5f) v.position = eyes + 3.0f * (v.position - eyes);
        return a;
    }
    static Vec3 eyesOf(const Avatar& a) {
        const std::vector<glm::dmat4> world = modelTransforms(a.skeleton);
        const Skeleton& s = a.skeleton;
        return 0.5 * (Vec3(world[s.bone[index(HumanBone::LeftEye)]][3]) + Vec3(world[s.bone[index(HumanBone::RightEye)]][3]));
    }
    // 3 cm behind the eye bones (the avatar faces -Z): inside the head.
    static Vec3 insideTheHead(const Avatar& a, const Rest&) { return eyesOf(a) + Vec3(0, 0, 0.03); }
    // The share of the picture where the avatar is: pixels that differ from the same scene
    // without it.
    double avatarShare(RenderScene scene, const Camera& camera) const {
        const RgbaImage with = renderer_->render(scene, camera);
        scene.palette.clear();
        const RgbaImage without = renderer_->render(scene, camera);
        size_t differing = 0;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x) differing += difference(with, without, x, y) > kDiffers;
        return double(differing) / (kW * kH);
    }
    RenderScene sceneAtTheMirror(const Rest& r, bool fromTheEyes) const {
        RenderScene scene;
        scene.palette = r.palette;
        scene.mirror = Mirror{};
        scene.mirror->centre = {0, 1.05, -1.5};
        scene.mirror->normal = {0, 0, 1};
        scene.hideHmd = fromTheEyes;
        return scene;
    }
};

TEST_F(RenderFirstPerson, FromTheEyesTheHeadsInsideNeverFillsThePicture) {
    const Avatar a = doubleSidedHead();
    renderer_->setAvatar(a);
    const Rest r = rest(a);
    const Camera eyes = lookAtCamera(insideTheHead(a, r), {0, 1.2, -1.5}, 70.0 * testing_support::kRadians,
                                     double(kW) / kH);
    // A camera at the same place that is not the eyes (a spectator inside the head): the
    // inside faces cover the picture. What the eyes would see without VRM's first person.
    const double inside = avatarShare(sceneAtTheMirror(r, false), eyes);
    EXPECT_GT(inside, 0.6) << "the camera is not inside the head, so the test shows nothing";
    const double seen = avatarShare(sceneAtTheMirror(r, true), eyes);
    std::printf("from inside the head: the avatar covers %.1f %% of the picture as a spectator, %.1f %% from the eyes\n",
                100 * inside, 100 * seen);
    EXPECT_LT(seen, 0.15) << "the head's inside from its own eyes";
}

TEST_F(RenderFirstPerson, TheReflectionStillShowsTheHead) {
    const Avatar a = doubleSidedHead();
    const Rest r = rest(a);
    const Camera eyes = lookAtCamera(insideTheHead(a, r), {0, 1.2, -1.5}, 70.0 * testing_support::kRadians,
                                     double(kW) / kH);
    renderer_->setAvatar(a);
    const RgbaImage whole = renderer_->render(sceneAtTheMirror(r, true), eyes);
    // The same avatar with its head's triangles taken out altogether: the reflection loses them.
    Avatar headless = a;
    const std::vector<bool> head = firstPersonHeadJoints(a);
    for (AvatarPrimitive& p : headless.primitives) {
        p.indices = splitForFirstPerson(FirstPersonUse::Auto, p.vertices, p.indices, head).both;
        p.firstPerson = FirstPersonUse::Both;
    }
    renderer_->setAvatar(headless);
    const RgbaImage without = renderer_->render(sceneAtTheMirror(r, true), eyes);
    size_t differing = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) differing += difference(whole, without, x, y) > kDiffers;
    EXPECT_GT(differing, 300u) << "the reflected head's pixels";
}

TEST_F(RenderFirstPerson, AnnotationsChooseTheViews) {
    Avatar a = doubleSidedHead();
    const Rest r = rest(a);
    const Camera eyes = lookAtCamera(insideTheHead(a, r), {0, 1.2, -1.5}, 70.0 * testing_support::kRadians,
                                     double(kW) / kH);
    // Both: VRM's "seen by both", so the head's inside shows from the eyes too.
    for (AvatarPrimitive& p : a.primitives) p.firstPerson = FirstPersonUse::Both;
    renderer_->setAvatar(a);
    EXPECT_GT(avatarShare(sceneAtTheMirror(r, true), eyes), 0.6);
    // First person only: nothing of the avatar in the top view or the reflection.
    for (AvatarPrimitive& p : a.primitives) p.firstPerson = FirstPersonUse::FirstPersonOnly;
    renderer_->setAvatar(a);
    RenderScene top = sceneAtTheMirror(r, false);
    top.mirror.reset();
    const Camera above = topCamera({0, 0, 0}, {0, 0, -1}, 1.4, double(kW) / kH);
    EXPECT_EQ(avatarShare(top, above), 0.0);
    // Third person only: nothing from the eyes, all of it from above.
    for (AvatarPrimitive& p : a.primitives) p.firstPerson = FirstPersonUse::ThirdPersonOnly;
    renderer_->setAvatar(a);
    RenderScene fromEyes = sceneAtTheMirror(r, true);
    fromEyes.mirror.reset();
    EXPECT_EQ(avatarShare(fromEyes, eyes), 0.0);
    EXPECT_GT(avatarShare(top, above), 0.02);
}

}  // namespace
}  // namespace fa::render
