// The renderer on a real Vulkan device (lavapipe where there is no GPU), with the Khronos
// validation layer on: every test fails on any warning or error it reports. Each picture is
// checked against the scene's own geometry, projected with the camera that drew it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "avatar_coarse.h"
#include "avatar_source.h"
#include "render_fixture.h"
#include "renderer.h"
#include "skinning.h"
#include "stage_scene.h"
#include "test_support.h"

namespace fa::render {
namespace {

using namespace gpu_test;
using testing_support::kRadians;

// An avatar standing at the origin facing -Z in its rest T-pose, one arm optionally raised
// straight up (its upper arm's subtree turned about the shoulder), and devices where a user's
// would be.
struct Posed {
    std::vector<glm::dmat4> world;    // every joint, stage space
    std::vector<glm::mat4> palette;
    PerBodyPart<Pose> devices;
};

Posed posed(const Avatar& avatar, std::optional<HumanBone> raisedUpperArm = std::nullopt) {
    const Skeleton& s = avatar.skeleton;
    Posed p;
    p.world = modelTransforms(s);
    if (raisedUpperArm) {
        const int root = s.bone[index(*raisedUpperArm)];
        const Vec3 pivot(p.world[root][3]);
        // The left arm lies along -X, the right along +X: a quarter turn about Z takes each up.
        const double angle = *raisedUpperArm == HumanBone::LeftUpperArm ? -90.0 : 90.0;
        const glm::dmat4 turn = glm::translate(glm::dmat4(1.0), pivot) *
                                glm::rotate(glm::dmat4(1.0), angle * kRadians, Vec3(0, 0, 1)) *
                                glm::translate(glm::dmat4(1.0), -pivot);
        std::vector<bool> inside(s.joints.size(), false);
        for (size_t j = 0; j < s.joints.size(); ++j) {  // parents come first
            inside[j] = int(j) == root || (s.joints[j].parent >= 0 && inside[s.joints[j].parent]);
            if (inside[j]) p.world[j] = turn * p.world[j];
        }
    }
    FittedSkeleton unfitted;  // the avatar at its own size: the palette is world * inverse bind
    unfitted.skeleton = s;
    for (const glm::dmat4& m : skinningPalette(p.world, unfitted, avatar.inverseBind)) p.palette.emplace_back(m);
    auto at = [&](HumanBone b) { return Vec3(p.world[s.bone[index(b)]][3]); };
    p.devices[index(BodyPart::Head)] = {{0, s.eyeHeight, at(HumanBone::Head).z - 0.09}, {1, 0, 0, 0}};
    p.devices[index(BodyPart::LeftHand)] = {at(HumanBone::LeftHand), {1, 0, 0, 0}};
    p.devices[index(BodyPart::RightHand)] = {at(HumanBone::RightHand), {1, 0, 0, 0}};
    p.devices[index(BodyPart::Root)] = {at(HumanBone::Hips) + Vec3(0, 0.08, 0.14), {1, 0, 0, 0}};
    p.devices[index(BodyPart::LeftFoot)] = {at(HumanBone::LeftFoot) + Vec3(0, 0.03, -0.06), {1, 0, 0, 0}};
    p.devices[index(BodyPart::RightFoot)] = {at(HumanBone::RightFoot) + Vec3(0, 0.03, -0.06), {1, 0, 0, 0}};
    return p;
}

// The suite's context and renderer (render_fixture.h), with the SA avatar set.
class Render : public GpuSuite {
protected:
    static void SetUpTestSuite() {
        GpuSuite::SetUpTestSuite();
        ASSERT_NE(renderer_, nullptr);
        // Vulkan requires 4 samples of every framebuffer format: pictures are always antialiased.
        ASSERT_EQ(context_->pictureSamples(), VK_SAMPLE_COUNT_4_BIT);
        avatar_ = new Avatar(resolveAvatar("SA_male"));
        renderer_->setAvatar(*avatar_);
    }
    static void TearDownTestSuite() {
        GpuSuite::TearDownTestSuite();  // the renderer first: it draws the avatar
        delete avatar_;
        avatar_ = nullptr;
    }
    // Every skinned vertex of the avatar through a palette, stage space.
    static std::vector<Vec3> skinnedVertices(const Posed& p) {
        std::vector<glm::dmat4> palette(p.palette.begin(), p.palette.end());
        std::vector<Vec3> out;
        for (const AvatarPrimitive& prim : avatar_->primitives)
            for (const AvatarVertex& v : prim.vertices) out.push_back(skinPoint(palette, v));
        return out;
    }
    // Pixels that differ between two pictures must lie within `reach` pixels of a point of
    // the avatar's mesh: where it was, and nowhere else.
    static void expectDifferenceOnlyNear(const RgbaImage& a, const RgbaImage& b, const std::vector<glm::dvec3>& points,
                                         int reach, size_t& out_differing) {
        std::vector<bool> near(size_t(kW) * kH, false);
        for (const glm::dvec3& px : points) {
            if (!onPicture(px)) continue;
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    const int x = int(px.x) + dx, y = int(px.y) + dy;
                    if (x >= 0 && y >= 0 && x < int(kW) && y < int(kH)) near[size_t(y) * kW + x] = true;
                }
        }
        out_differing = 0;
        size_t stray = 0;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x)
                if (difference(a, b, x, y) > kDiffers) {
                    ++out_differing;
                    if (!near[size_t(y) * kW + x]) ++stray;
                }
        EXPECT_EQ(stray, 0u) << "of " << out_differing << " differing pixels";
    }

    static Avatar* avatar_;
};
Avatar* Render::avatar_ = nullptr;

const HumanBone kBodyJoints[] = {
    HumanBone::Hips, HumanBone::Spine, HumanBone::Chest, HumanBone::Neck, HumanBone::Head,
    HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand, HumanBone::RightUpperArm,
    HumanBone::RightLowerArm, HumanBone::RightHand, HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg,
    HumanBone::LeftFoot, HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot};

TEST_F(Render, TheSilhouetteCoversEveryProjectedJointAndNothingElse) {
    const Posed p = posed(*avatar_);
    RenderScene scene;  // the room only, no mirror, no devices
    scene.palette = p.palette;
    const Camera camera = lookAtCamera({0.3, 1.1, 3.2}, {0, 0.9, 0}, 50.0 * kRadians, double(kW) / kH);
    const RgbaImage with = renderer_->render(scene, camera);
    scene.palette.clear();
    const RgbaImage without = renderer_->render(scene, camera);
    for (HumanBone b : kBodyJoints) {
        const glm::dvec3 px = projectToPixel(camera, Vec3(p.world[avatar_->skeleton.bone[index(b)]][3]), kW, kH);
        ASSERT_TRUE(onPicture(px)) << humanBoneName(b);
        EXPECT_GT(difference(with, without, int(px.x), int(px.y)), 30) << humanBoneName(b) << " at " << px.x << ","
                                                                         << px.y;
    }
    std::vector<glm::dvec3> mesh;
    for (const Vec3& v : skinnedVertices(p)) mesh.push_back(projectToPixel(camera, v, kW, kH));
    size_t differing = 0;
    expectDifferenceOnlyNear(with, without, mesh, 2, differing);
    EXPECT_GT(differing, 3000u);  // the avatar is about 250 pixels tall here
    // And every vertex not hidden lands on the silhouette (or within a pixel of its edge).
    size_t covered = 0, total = 0;
    for (const glm::dvec3& px : mesh) {
        if (!onPicture(px)) continue;
        ++total;
        bool hit = false;
        for (int dy = -1; dy <= 1 && !hit; ++dy)
            for (int dx = -1; dx <= 1 && !hit; ++dx) {
                const int x = std::clamp(int(px.x) + dx, 0, int(kW) - 1), y = std::clamp(int(px.y) + dy, 0, int(kH) - 1);
                hit = difference(with, without, x, y) > kDiffers;
            }
        covered += hit;
    }
    EXPECT_GT(double(covered) / double(total), 0.99) << covered << " of " << total;
}

TEST_F(Render, RaisingTheLeftArmRaisesTheArmOnTheLeftOfTheMirror) {
    for (HumanBone arm : {HumanBone::LeftUpperArm, HumanBone::RightUpperArm}) {
        const bool left = arm == HumanBone::LeftUpperArm;
        const Posed rest = posed(*avatar_), raised = posed(*avatar_, arm);
        Shot a = stageShot(rest.devices, rest.devices[index(BodyPart::Head)], rest.palette, View::Mirror, double(kW) / kH);
        Shot b = stageShot(raised.devices, raised.devices[index(BodyPart::Head)], raised.palette, View::Mirror,
                           double(kW) / kH);
        // The same devices in both, so only the arm differs.
        b.scene.devices = a.scene.devices;
        const RgbaImage restPicture = renderer_->render(a.scene, a.camera);
        const RgbaImage raisedPicture = renderer_->render(b.scene, a.camera);

        double sumX = 0;
        size_t n = 0, wrongHalf = 0;
        int top = kH;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x)
                if (difference(restPicture, raisedPicture, x, y) > kDiffers) {
                    sumX += x;
                    ++n;
                    top = std::min(top, y);
                    if ((x < int(kW) / 2) != left) ++wrongHalf;
                }
        ASSERT_GT(n, 200u) << humanBoneName(arm);
        EXPECT_EQ(wrongHalf, 0u) << humanBoneName(arm) << ": " << n << " differing pixels";
        EXPECT_EQ(sumX / n < kW / 2.0, left) << humanBoneName(arm);

        // The raised hand's mirror image: on the arm's side, above the shoulders', drawn.
        const Mirror& m = *a.scene.mirror;
        const glm::dmat4 reflect = reflectionAbout(m);
        const Skeleton& s = avatar_->skeleton;
        auto image = [&](const Posed& p, HumanBone bone) {
            return projectToPixel(a.camera, Vec3(reflect * p.world[s.bone[index(bone)]][3]), kW, kH);
        };
        const HumanBone hand = left ? HumanBone::LeftHand : HumanBone::RightHand;
        const glm::dvec3 handImage = image(raised, hand), shoulderImage = image(rest, arm);
        ASSERT_TRUE(onPicture(handImage));
        EXPECT_EQ(handImage.x < kW / 2.0, left);
        EXPECT_LT(handImage.y, shoulderImage.y);
        EXPECT_LE(top, handImage.y);
        EXPECT_GT(difference(restPicture, raisedPicture, int(handImage.x), int(handImage.y + 3)), 30);
    }
}

TEST_F(Render, RemovingTheAvatarChangesOnlyItsPixelsAndItsReflection) {
    const Posed p = posed(*avatar_, HumanBone::LeftUpperArm);
    Shot shot = stageShot(p.devices, p.devices[index(BodyPart::Head)], p.palette, View::Mirror, double(kW) / kH);
    shot.scene.devices.clear();
    const RgbaImage with = renderer_->render(shot.scene, shot.camera);
    shot.scene.palette.clear();
    const RgbaImage without = renderer_->render(shot.scene, shot.camera);
    const glm::dmat4 reflect = reflectionAbout(*shot.scene.mirror);
    std::vector<glm::dvec3> where;
    for (const Vec3& v : skinnedVertices(p)) {
        where.push_back(projectToPixel(shot.camera, v, kW, kH));
        where.push_back(projectToPixel(shot.camera, Vec3(reflect * glm::dvec4(v, 1.0)), kW, kH));
    }
    size_t differing = 0;
    expectDifferenceOnlyNear(with, without, where, 2, differing);
    EXPECT_GT(differing, 2000u);
}

float toLinear(std::uint8_t v) {
    const float c = v / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float toSrgb255(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return 255.0f * (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f);
}

TEST_F(Render, TheMirrorShowsWhatACameraBehindTheGlassSeesTurnedLeftForRight) {
    // A reflection is a proper camera at the eye's mirror image, its picture flipped left for
    // right. From 0.9 m before the glass it fills the whole picture; the avatar (left arm up,
    // so left and right differ) stands behind the eye, seen only in the mirror.
    const Posed p = posed(*avatar_, HumanBone::LeftUpperArm);
    Shot shot = stageShot(p.devices, p.devices[index(BodyPart::Head)], p.palette, View::Mirror, double(kW) / kH);
    const Mirror m = *shot.scene.mirror;
    const Vec3 eye(0, 1.0, m.centre.z + 0.9), target(0, 1.0, m.centre.z);
    const Camera camera = lookAtCamera(eye, target, 50.0 * kRadians, double(kW) / kH);
    const glm::dmat4 reflect = reflectionAbout(m);
    for (double sx : {-1.0, 1.0})  // the glass's edges are outside the picture
        for (double sy : {-1.0, 1.0}) {
            const glm::dvec3 corner = projectToPixel(camera, m.centre + sx * m.width / 2 * m.right() + sy * m.height / 2 * Vec3(0, 1, 0), kW, kH);
            EXPECT_TRUE(corner.x < 0 || corner.x > kW || corner.y < 0 || corner.y > kH);
        }
    const RgbaImage inMirror = renderer_->render(shot.scene, camera);

    RenderScene direct = shot.scene;
    direct.mirror.reset();
    const Camera behind = lookAtCamera(Vec3(reflect * glm::dvec4(eye, 1.0)), target, 50.0 * kRadians, double(kW) / kH);
    const RgbaImage seen = renderer_->render(direct, behind);
    direct.palette.clear();
    const RgbaImage seenWithoutAvatar = renderer_->render(direct, behind);

    // The glass's tint over what the camera behind it sees, blended in linear light as the GPU does.
    const glm::vec4 tint = mirrorGlass(m)[0].colour;
    size_t close = 0, avatarPixels = 0, avatarClose = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) {
            const int fx = int(kW) - 1 - x;
            int d = 0;
            for (int c = 0; c < 3; ++c) {
                const float expected = toSrgb255(toLinear(seen.at(fx, y)[c]) * (1 - tint.a) + tint[c] * tint.a);
                d += int(std::abs(expected - inMirror.at(x, y)[c]));
            }
            const bool ok = d <= 12;
            close += ok;
            if (difference(seen, seenWithoutAvatar, fx, y) > kDiffers) {
                ++avatarPixels;
                avatarClose += ok;
            }
        }
    EXPECT_GT(double(close) / (kW * kH), 0.98);
    ASSERT_GT(avatarPixels, 3000u);
    // The avatar's front faces, not its inside: the reflected pass's winding is flipped (with
    // the winding left unflipped, under a fifth match). Its edge pixels may differ: the
    // multisampling's sample positions are not mirrored with the picture.
    EXPECT_GT(double(avatarClose) / avatarPixels, 0.9) << avatarClose << " of " << avatarPixels;
}

// Which role's colour a pixel shows: the nearest chromaticity among the six.
int nearestRole(const std::uint8_t* rgb) {
    auto chroma = [](glm::vec3 c) { return c / std::max(c.r + c.g + c.b, 1e-6f); };
    auto linear = [](std::uint8_t v) { return std::pow(v / 255.0f, 2.2f); };
    const glm::vec3 seen = chroma({linear(rgb[0]), linear(rgb[1]), linear(rgb[2])});
    int best = -1;
    float bestDistance = 1e9f;
    for (int part = 0; part < kBodyPartCount; ++part) {
        const float d = glm::length(seen - chroma(roleColour(static_cast<BodyPart>(part))));
        if (d < bestDistance) bestDistance = d, best = part;
    }
    return best;
}

TEST_F(Render, TheTopViewShowsTheAvatarAndTrackersAtTheirFloorPositions) {
    // The user turned to face +X, standing 1 m off the stage's origin.
    const Posed p = posed(*avatar_);
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), Vec3(1.0, 0, -0.5)) *
                             glm::rotate(glm::dmat4(1.0), -90.0 * kRadians, Vec3(0, 1, 0));
    const Quat turn = glm::quat_cast(glm::dmat3(place));
    Posed moved = p;
    for (glm::dmat4& m : moved.world) m = place * m;
    for (glm::mat4& m : moved.palette) m = glm::mat4(place) * m;
    for (Pose& d : moved.devices) d = {Vec3(place * glm::dvec4(d.position, 1.0)), turn * d.rotation};

    Shot shot = stageShot(moved.devices, moved.devices[index(BodyPart::Head)], moved.palette, View::Top, double(kW) / kH);
    const RgbaImage all = renderer_->render(shot.scene, shot.camera);
    for (int part = 0; part < kBodyPartCount; ++part) {
        const Vec3 d = moved.devices[part].position;
        const glm::dvec3 px = projectToPixel(shot.camera, Vec3(d.x, 0, d.z), kW, kH);
        ASSERT_TRUE(onPicture(px)) << bodyPartName(BodyPart(part));
        EXPECT_EQ(nearestRole(all.at(int(px.x), int(px.y))), part) << bodyPartName(BodyPart(part));
    }
    // The avatar: its shoulders, elbows and hands from above, against the empty floor.
    shot.scene.devices.clear();
    const RgbaImage avatarOnly = renderer_->render(shot.scene, shot.camera);
    shot.scene.palette.clear();
    const RgbaImage floor = renderer_->render(shot.scene, shot.camera);
    const Skeleton& s = avatar_->skeleton;
    for (HumanBone b : {HumanBone::LeftUpperArm, HumanBone::RightUpperArm, HumanBone::LeftLowerArm,
                        HumanBone::RightLowerArm, HumanBone::LeftHand, HumanBone::RightHand, HumanBone::Head}) {
        const Vec3 j(moved.world[s.bone[index(b)]][3]);
        const glm::dvec3 px = projectToPixel(shot.camera, Vec3(j.x, 0, j.z), kW, kH);
        ASSERT_TRUE(onPicture(px));
        EXPECT_GT(difference(avatarOnly, floor, int(px.x), int(px.y)), 30) << humanBoneName(b);
    }
    // The user faces up the picture: the left hand on the left, the right on the right.
    auto floorPixel = [&](HumanBone b) {
        const Vec3 j(moved.world[s.bone[index(b)]][3]);
        return projectToPixel(shot.camera, Vec3(j.x, 0, j.z), kW, kH);
    };
    EXPECT_LT(floorPixel(HumanBone::LeftHand).x, kW / 2.0 - 50);
    EXPECT_GT(floorPixel(HumanBone::RightHand).x, kW / 2.0 + 50);
    // A metre ahead of the user there is only floor.
    const Vec3 ahead = moved.devices[index(BodyPart::Root)].position + Vec3(1.0, 0, 0);
    const glm::dvec3 px = projectToPixel(shot.camera, Vec3(ahead.x, 0, ahead.z), kW, kH);
    EXPECT_EQ(difference(avatarOnly, floor, int(px.x), int(px.y)), 0);
}

// The renderer's coarse meshes (avatar_coarse.h) of SA_male, in its 1.25 and 2.5 cm cubes: every
// vertex one keeps is one of the full mesh's, with its joints and weights, so it bends the same;
// every vertex of the full mesh has one within two cubes' diagonals (a cluster lies in one
// cube, but a part thinner than a cube, a fingertip, may fold away with all its triangles and
// leave a neighbouring cluster the nearest); and they have far fewer triangles, which is what
// they are for (SA_male's 26 000: 19 558 and 7 461).
TEST(AvatarCoarse, KeepsTheFullMeshsVerticesNearEveryOneAndFewerTriangles) {
    const Avatar avatar = resolveAvatar("SA_male");
    for (const auto& [cell, share] : {std::pair{0.0125f, 0.8}, std::pair{0.025f, 0.3}}) {
        size_t fullTriangles = 0, coarseTriangles = 0;
        double farthest = 0;
        for (const AvatarPrimitive& prim : avatar.primitives) {
            const AvatarPrimitive coarse = coarsePrimitive(prim, cell);
            EXPECT_EQ(coarse.material, prim.material);
            fullTriangles += prim.indices.size() / 3;
            coarseTriangles += coarse.indices.size() / 3;
            for (uint32_t i : coarse.indices) ASSERT_LT(i, coarse.vertices.size());
            // The full mesh's vertices by their every attribute; the coarse ones in cubes of the
            // bound's size, so the nearest within it is in one of the 27 cubes around a vertex.
            auto attributes = [](const AvatarVertex& v) {
                return std::array<float, 16>{v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y,
                                             v.normal.z, v.uv.x, v.uv.y, float(v.joints[0]), float(v.joints[1]),
                                             float(v.joints[2]), float(v.joints[3]), v.weights[0], v.weights[1],
                                             v.weights[2], v.weights[3]};
            };
            std::set<std::array<float, 16>> full;
            for (const AvatarVertex& v : prim.vertices) full.insert(attributes(v));
            const double bound = 2.0 * std::sqrt(3.0) * cell;
            auto cubeOf = [&](const glm::vec3& q, int dx = 0, int dy = 0, int dz = 0) {
                return std::array<int, 3>{int(std::floor(q.x / bound)) + dx, int(std::floor(q.y / bound)) + dy,
                                          int(std::floor(q.z / bound)) + dz};
            };
            std::map<std::array<int, 3>, std::vector<glm::vec3>> near;
            for (const AvatarVertex& c : coarse.vertices) {
                ASSERT_TRUE(full.count(attributes(c)))
                    << "a coarse vertex at " << c.position.x << ", " << c.position.y << ", " << c.position.z;
                near[cubeOf(c.position)].push_back(c.position);
            }
            for (const AvatarVertex& v : prim.vertices) {
                double nearest = 1e9;
                for (int dx = -1; dx <= 1; ++dx)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dz = -1; dz <= 1; ++dz)
                            if (auto it = near.find(cubeOf(v.position, dx, dy, dz)); it != near.end())
                                for (const glm::vec3& c : it->second)
                                    nearest = std::min(nearest, double(glm::distance(v.position, c)));
                farthest = std::max(farthest, nearest);
            }
        }
        std::printf("SA_male in %.2f cm cubes: %zu triangles of %zu; the farthest full vertex %.1f mm from a coarse one\n",
                    cell * 100.0, coarseTriangles, fullTriangles, farthest * 1e3);
        EXPECT_LE(farthest, 2.0 * std::sqrt(3.0) * cell);
        EXPECT_LT(double(coarseTriangles), share * double(fullTriangles));
    }
    EXPECT_THROW(coarsePrimitive(avatar.primitives[0], 0.0f), std::invalid_argument);
    EXPECT_THROW(coarsePrimitive(avatar.primitives[0], NAN), std::invalid_argument);
}

// The top view and the mirror view at the suite's 400x300 are small enough for the renderer to
// draw the avatar's coarse meshes (the top view spans 2.8 m in 300 pixels: 2.7 pixels a 2.5 cm
// cube); drawn again with the full mesh (the prepared scene's scales set to 0), the two avatars'
// outlines differ only near each other: a coarse vertex is one of the full mesh's moved by at
// most a cube's diagonal, and the renderer picks cubes of at most 4 pixels, so the outline moves
// by at most 7 pixels; and a pixel goes in or out of the avatar in under a tenth of its pixels.
// (Inside, the light differs a little where fewer vertices' normals are interpolated.)
TEST_F(Render, TheCoarseAvatarDiffersFromTheFullOneOnlyAtItsOutline) {
    const Posed p = posed(*avatar_);
    GpuArena arena(*context_);
    OffscreenTarget target(*context_, arena, kW, kH);
    Pipelines pipelines(*context_, target.renderPass(), context_->pictureSamples());
    for (const View view : {View::Top, View::Mirror}) {
        SCOPED_TRACE(view == View::Top ? "top view" : "mirror view");
        Shot shot = stageShot(p.devices, p.devices[index(BodyPart::Head)], p.palette, view, double(kW) / kH);
        shot.scene.devices.clear();
        bool coarser = false;
        auto draw = [&](const RenderScene& scene, bool full) {
            Renderer::Prepared prepared = renderer_->prepare(scene, shot.camera);
            // Under 4 pixels a 2.5 cm cube: a coarse mesh, in the view or its mirror.
            const float scale = view == View::Top ? prepared.directAvatarScale : prepared.mirroredAvatarScale;
            coarser = 0.025f * scale * float(kH) <= 4.0f;
            if (full) prepared.directAvatarScale = prepared.mirroredAvatarScale = 0.0f;
            context_->submitAndWait([&](VkCommandBuffer cmd) {
                beginScenePass(cmd, target.renderPass(), target.framebuffer(), {kW, kH}, kBackground);
                renderer_->record(cmd, pipelines, prepared, {kW, kH});
                vkCmdEndRenderPass(cmd);
                target.recordReadback(cmd);
            });
            return target.read();
        };
        const RgbaImage coarse = draw(shot.scene, false);
        EXPECT_TRUE(coarser);
        const RgbaImage full = draw(shot.scene, true);
        RenderScene empty = shot.scene;
        empty.palette.clear();
        const RgbaImage floor = draw(empty, true);
        // The full avatar's pixels; a change is near its outline when a pixel within reach is
        // on the other side of it.
        auto isAvatar = [&](const RgbaImage& a, int x, int y) { return difference(a, floor, x, y) > kDiffers; };
        size_t avatarPixels = 0, changed = 0, changedAway = 0, shadedOtherwise = 0;
        constexpr int kReach = 7;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x) {
                const bool inFull = isAvatar(full, x, y);
                avatarPixels += inFull;
                if (isAvatar(coarse, x, y) == inFull) {  // the same side of the outline: shaded alike?
                    shadedOtherwise += inFull && difference(coarse, full, x, y) > 60;
                    continue;
                }
                ++changed;
                bool nearOutline = false;
                for (int dy = -kReach; dy <= kReach && !nearOutline; ++dy)
                    for (int dx = -kReach; dx <= kReach && !nearOutline; ++dx) {
                        const int u = x + dx, v = y + dy;
                        if (u >= 0 && v >= 0 && u < int(kW) && v < int(kH)) nearOutline = isAvatar(full, u, v) != inFull;
                    }
                changedAway += !nearOutline;
            }
        std::printf("the avatar %zu pixels; %zu in or out of it with the coarse mesh, %zu of them away from the "
                    "outline; %zu inside shaded otherwise (the normals of fewer vertices)\n",
                    avatarPixels, changed, changedAway, shadedOtherwise);
        ASSERT_GT(avatarPixels, 500u);
        EXPECT_EQ(changedAway, 0u);
        EXPECT_LT(changed * 10, avatarPixels);
    }
}

TEST_F(Render, ThePaletteMustMatchTheAvatar) {
    RenderScene scene;
    scene.palette.resize(3);
    EXPECT_THROW(renderer_->render(scene, lookAtCamera({0, 1, 3}, {0, 1, 0}, 1.0, 1.0)), std::invalid_argument);
}

TEST(RenderContext, TheMessengerCountsAValidationError) {
    auto c = GpuContextBuilder().requestValidation(true).build();
    ASSERT_TRUE(c) << c.error();
    GpuContext& ctx = *c.value();
    EXPECT_TRUE(ctx.validationEnabled());
    EXPECT_EQ(ctx.validation().warningsAndErrors(), 0);
    // A buffer of size 0 is invalid usage (VUID-VkBufferCreateInfo-size-00912).
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    VkBuffer b = VK_NULL_HANDLE;
    vkCreateBuffer(ctx.device(), &info, nullptr, &b);
    if (b) vkDestroyBuffer(ctx.device(), b, nullptr);
    EXPECT_GE(ctx.validation().warningsAndErrors(), 1);
    ASSERT_FALSE(ctx.validation().messages().empty());
    EXPECT_NE(ctx.validation().messages()[0].find("00912"), std::string::npos) << ctx.validation().messages()[0];
}

TEST(RenderContext, TheArenaSharesBlocksAndKeepsAlignment) {
    auto c = GpuContextBuilder().requestValidation(true).build();
    ASSERT_TRUE(c) << c.error();
    const GpuContext& ctx = *c.value();
    {
        GpuArena arena(ctx, 1 << 20);
        std::vector<GpuBuffer> buffers;
        for (VkDeviceSize size : {100, 1000, 4096, 33, 70000})
            buffers.push_back(createBuffer(ctx, arena, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostVisible));
        EXPECT_EQ(arena.blockCount(), 1u);  // 75 KB in one 1 MiB block
        for (size_t i = 0; i < buffers.size(); ++i) {
            VkMemoryRequirements req;
            vkGetBufferMemoryRequirements(ctx.device(), buffers[i].buffer, &req);
            EXPECT_EQ(buffers[i].memory.offset % req.alignment, 0u);
            ASSERT_NE(buffers[i].memory.mapped, nullptr);
            std::memset(buffers[i].memory.mapped, int(i + 1), buffers[i].size);
        }
        for (size_t i = 0; i < buffers.size(); ++i)  // no two overlap: each kept its own bytes
            EXPECT_EQ(static_cast<const std::uint8_t*>(buffers[i].memory.mapped)[buffers[i].size - 1], i + 1);
        // Larger than a block: a block of its own.
        buffers.push_back(createBuffer(ctx, arena, 3 << 20, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostVisible));
        EXPECT_EQ(arena.blockCount(), 2u);
        for (GpuBuffer& b : buffers) destroyBuffer(ctx, b);
    }
    EXPECT_EQ(ctx.validation().warningsAndErrors(), 0);
    for (const std::string& m : ctx.validation().messages()) ADD_FAILURE() << m;
}

}  // namespace
}  // namespace fa::render
