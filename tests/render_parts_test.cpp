// What the renderer leaves out of a picture because it cannot be seen, on a real Vulkan device
// with validation on. The avatar split by body part and each part left out of a view that
// cannot see it (avatar_parts.h): the bounds hold every skinned vertex, a view from the eyes
// leaves most parts out, and the pictures with and without the culling are the same pixel for
// pixel, from the eyes, in the mirror, from above and close up. And the mirror's shortcuts
// inside the glass's outline (renderer.h): the same pictures, near the glass and far.
#include <functional>
#include <random>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "avatar_parts.h"
#include "avatar_picture.h"
#include "avatar_source.h"
#include "render_fixture.h"
#include "skinning.h"
#include "test_support.h"

namespace fa::render {
namespace {

using namespace gpu_test;
using testing_support::kRadians;

// The avatar's primitives split as the renderer splits them.
std::vector<std::pair<const AvatarPrimitive*, AvatarPart>> partsOf(const Avatar& a,
                                                                   std::vector<std::vector<uint32_t>>& reordered) {
    const std::vector<int> parts = jointParts(a.skeleton);
    std::vector<std::pair<const AvatarPrimitive*, AvatarPart>> out;
    reordered.clear();
    for (const AvatarPrimitive& p : a.primitives) {
        reordered.push_back(p.indices);
        for (AvatarPart& part : splitIntoParts(reordered.back(), p.vertices, parts)) out.emplace_back(&p, part);
    }
    return out;
}

TEST(AvatarParts, EverySkinnedVertexLiesWithinItsPartsBounds) {
    const Avatar a = resolveAvatar("SA_female");
    const std::vector<int> parts = jointParts(a.skeleton);
    EXPECT_EQ(parts[size_t(a.skeleton.bone[index(HumanBone::LeftHand)])], 2);
    EXPECT_EQ(parts[size_t(a.skeleton.bone[index(HumanBone::Head)])], 0);
    EXPECT_EQ(parts[size_t(a.skeleton.bone[index(HumanBone::RightFoot)])], 5);
    // Bent: the left elbow and right knee turned, the palette as the renderer gets it.
    Rest r = rest(a);
    for (HumanBone b : {HumanBone::LeftLowerArm, HumanBone::RightLowerLeg}) {
        const size_t j = size_t(a.skeleton.bone[index(b)]);
        const glm::mat4 bend = glm::translate(glm::mat4(1.0f), glm::vec3(r.world[j][3])) *
                               glm::rotate(glm::mat4(1.0f), 1.2f, glm::vec3(0, 0, 1)) *
                               glm::translate(glm::mat4(1.0f), -glm::vec3(r.world[j][3]));
        for (size_t k = 0; k < r.palette.size(); ++k)
            if (k == j || parts[k] == parts[j]) r.palette[k] = bend * r.palette[k];
    }
    // What the culling relies on: a plane with every moved sphere of a part wholly on its far
    // side has every skinned vertex of the part there too. Planes in 40 directions a part,
    // each just touching the spheres.
    std::mt19937 random(3);
    std::normal_distribution<float> gauss;
    std::vector<std::vector<uint32_t>> indices;
    size_t triangles = 0, beyond = 0;
    std::set<const AvatarPrimitive*> primitives;
    for (const auto& [p, part] : partsOf(a, indices)) {
        primitives.insert(p);
        triangles += part.indexCount / 3;
        const std::vector<uint32_t>& order = indices[size_t(p - a.primitives.data())];
        for (int k = 0; k < 40; ++k) {
            const glm::vec3 n = glm::normalize(glm::vec3(gauss(random), gauss(random), gauss(random)));
            float reach = -1e9f;  // the plane dot(n, x) = reach touches the farthest sphere
            for (const PartSphere& s : part.spheres) {
                const glm::mat4& m = r.palette[s.joint];
                reach = std::max(reach, glm::dot(n, glm::vec3(m * glm::vec4(s.centre, 1.0f))) + s.radius);
            }
            for (uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount; ++i) {
                const AvatarVertex& v = p->vertices[order[i]];
                glm::vec4 skinned(0.0f);
                for (int j = 0; j < 4; ++j) skinned += v.weights[j] * (r.palette[v.joints[j]] * glm::vec4(v.position, 1.0f));
                beyond += glm::dot(n, glm::vec3(skinned)) > reach + 1e-4f;
            }
        }
    }
    EXPECT_EQ(beyond, 0u);
    size_t all = 0;
    for (const AvatarPrimitive& p : a.primitives) all += p.indices.size() / 3;
    EXPECT_EQ(triangles, all);  // every triangle in one part
    EXPECT_EQ(primitives.size(), a.primitives.size());
}

TEST(AvatarParts, APartIsLeftOutOnlyWhenWhollyOutsideTheView) {
    AvatarPart part;
    part.spheres = {{0, glm::vec3(0.0f, 1.0f, 0.0f), 0.1f}};
    const std::vector<glm::mat4> identity(1, glm::mat4(1.0f));
    const Camera ahead = lookAtCamera({0, 1, 2}, {0, 1, 0}, 60.0 * kRadians, 1.0);
    const Camera away = lookAtCamera({0, 1, 2}, {0, 1, 4}, 60.0 * kRadians, 1.0);
    EXPECT_TRUE(partMayBeSeen(part, identity, glm::mat4(ahead.viewProjection())));
    EXPECT_FALSE(partMayBeSeen(part, identity, glm::mat4(away.viewProjection())));
    // Just beside the picture's edge (30 degrees off the axis, at 2 m) but reaching into it.
    const Camera beside = lookAtCamera({0, 1, 2}, {1.2, 1, 0}, 60.0 * kRadians, 1.0);
    EXPECT_TRUE(partMayBeSeen(part, identity, glm::mat4(beside.viewProjection())));
    // The eye inside the sphere (the head seen from its own eyes): not left out by its planes.
    const Camera inside = lookAtCamera({0, 1.05, 0}, {0, 1.05, -2}, 60.0 * kRadians, 1.0);
    EXPECT_TRUE(partMayBeSeen(part, identity, glm::mat4(inside.viewProjection())));
    // Moved by its joint's palette into the view, and stretched: the bound moves and grows.
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 4.0f));
    EXPECT_TRUE(partMayBeSeen(part, {moved}, glm::mat4(away.viewProjection())));
    std::vector<glm::mat4> nan(1, glm::mat4(std::nanf("")));
    EXPECT_TRUE(partMayBeSeen(part, nan, glm::mat4(away.viewProjection())));  // never silently gone
}

using RenderParts = AvatarPictureSuite;

// The number of pixels that differ between the scene drawn from `camera` with a shortcut on and
// off (`set` turns it on or off); left on.
size_t differingWithout(Renderer& renderer, const RenderScene& scene, const Camera& camera,
                        const std::function<void(Renderer&, bool)>& set) {
    set(renderer, true);
    const RgbaImage with = renderer.render(scene, camera);
    set(renderer, false);
    const RgbaImage without = renderer.render(scene, camera);
    set(renderer, true);
    size_t differing = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) differing += difference(with, without, x, y) > 0;
    return differing;
}

TEST_F(RenderParts, PicturesWithAndWithoutTheCullingAreTheSame) {
    const Avatar a = resolveAvatar("SA_male");
    renderer_->setAvatar(a);
    const Rest r = rest(a);
    const Vec3 eye = Vec3(r.world[size_t(a.skeleton.bone[index(HumanBone::Head)])][3]) + Vec3(0, 0.08, -0.08);
    Mirror mirror;
    mirror.centre = {0, 1.05, -1.5};
    mirror.normal = {0, 0, 1};
    const double aspect = double(kW) / kH;
    const Camera cameras[] = {
        lookAtCamera(eye, {0, 1.2, -1.5}, 70.0 * kRadians, aspect),          // from the eyes, at the mirror
        lookAtCamera(eye, {0.3, 0.2, -0.6}, 70.0 * kRadians, aspect),        // from the eyes, looking down
        lookAtCamera({0.6, 1.0, 0.7}, {-0.3, 1.3, 0}, 40.0 * kRadians, aspect),  // close to the left hand
        topCamera({0, 0, 0}, {0, 0, -1}, 1.4, aspect),                       // from above
        frontCamera(),
    };
    RenderScene scene;
    scene.palette = r.palette;
    scene.mirror = mirror;
    int index = 0;
    for (const Camera& c : cameras) {
        SCOPED_TRACE(index++);
        EXPECT_EQ(differingWithout(*renderer_, scene, c, [](Renderer& r, bool on) { r.setPartCulling(on); }), 0u);
    }
    // From the eyes at the mirror, the parts below the picture (the legs, the lower body) are
    // left out of the direct view: 6 of SA_male's 14 primitives' parts here.
    std::vector<std::vector<uint32_t>> indices;
    size_t seen = 0, parts = 0;
    for (const auto& [p, part] : partsOf(a, indices)) {
        ++parts;
        seen += partMayBeSeen(part, r.palette, glm::mat4(cameras[0].viewProjection()));
    }
    EXPECT_LE(seen + 4, parts) << seen << " of " << parts << " parts seen from the eyes";
}

TEST_F(RenderParts, TheMirrorsShortcutsInsideTheGlassChangeNoPixel) {
    const Avatar a = resolveAvatar("SA_male");
    renderer_->setAvatar(a);
    const Rest r = rest(a);
    RenderScene scene;
    scene.palette = r.palette;
    Mirror mirror;
    mirror.centre = {0, 1.05, -1.5};
    mirror.normal = {0, 0, 1};
    scene.mirror = mirror;
    // A prop through the glass's plane: inside the outline its far half is clipped, not hidden
    // by the glass's depth.
    scene.spheres = {{Vec3(0.3, 1.2, -1.5), 0.15, glm::vec3(0.8f, 0.2f, 0.1f)}};
    const double aspect = double(kW) / kH;
    const Camera cameras[] = {
        lookAtCamera({0, 1.6, 0}, {0, 1.2, -1.5}, 70.0 * kRadians, aspect),        // the user's eyes
        lookAtCamera({0.8, 1.4, -0.4}, {0, 1.0, -1.5}, 60.0 * kRadians, aspect),   // from the side
        lookAtCamera({0.1, 1.1, -1.42}, {0, 1.05, -1.6}, 90.0 * kRadians, aspect), // leaning in, 8 cm
        lookAtCamera({0, 1.05, -1.47}, {0, 1.05, -3.0}, 90.0 * kRadians, aspect),  // 3 cm: near-clipped
        poseCamera({{0, 1.5, 0}, glm::angleAxis(0.6, Vec3(0, 0, 1))}, 70.0 * kRadians, aspect),  // rolled
    };
    int index = 0;
    for (const Camera& c : cameras) {
        SCOPED_TRACE(index++);
        // None, the prop's cut by the plane included (its clipped edge falls where the glass's
        // depth hid the rest).
        EXPECT_EQ(differingWithout(*renderer_, scene, c, [](Renderer& r, bool on) { r.setMirrorShortcuts(on); }), 0u);
    }
}

}  // namespace
}  // namespace fa::render
