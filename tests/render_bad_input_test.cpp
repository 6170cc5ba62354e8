// What bad input does to the renderer, on a real Vulkan device with the validation layer on:
// an avatar of a thousand bones is drawn, each vertex by its own joint's palette matrix; one
// with more joints than the palette can address is refused with a message naming the limit,
// keeping the avatar before; a lost device is an error saying so, at once and ever after,
// never a hang, and everything is still destroyed cleanly.
#include <chrono>

#include "render_fixture.h"
#include "test_support.h"

namespace fa::render {
namespace {

using namespace gpu_test;
using testing_support::kRadians;

constexpr int kBones = 1000, kPerRow = 40;
constexpr double kSpacing = 0.05;  // metres between the bones' squares

// Bone j's square at rest: a 3 cm square facing +Z on a 40 x 25 grid, 5 cm apart, in the
// plane z = 0 around (0, 1.2, 0).
Vec3 restCentre(int j) {
    return {(j % kPerRow - (kPerRow - 1) / 2.0) * kSpacing, 1.2 + (j / kPerRow - 12) * kSpacing, 0.0};
}

// A chain of a thousand joints, each skinning only its own square.
Avatar thousandBones() {
    Avatar a;
    a.name = "a thousand bones";
    AvatarPrimitive p;
    for (int j = 0; j < kBones; ++j) {
        SkeletonJoint joint;
        joint.name = "bone" + std::to_string(j);
        joint.parent = j - 1;
        a.skeleton.joints.push_back(joint);
        const Vec3 c = restCentre(j);
        const uint32_t first = uint32_t(p.vertices.size());
        for (auto [dx, dy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            AvatarVertex v;
            v.position = glm::vec3(c + Vec3(dx * 0.015, dy * 0.015, 0.0));
            v.normal = {0, 0, 1};
            v.joints = glm::u16vec4(j, 0, 0, 0);
            v.weights = {1, 0, 0, 0};
            p.vertices.push_back(v);
        }
        for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(first + k);
    }
    a.materials.assign(1, AvatarMaterial{});
    a.materials[0].name = "red";
    a.materials[0].baseColor = glm::vec4(0.9f, 0.1f, 0.1f, 1.0f);  // against the grey wall behind
    p.material = 0;
    a.primitives = {p};
    a.inverseBind.assign(kBones, glm::dmat4(1.0));
    return a;
}

Camera frontCamera() { return lookAtCamera({0.0, 1.2, 2.6}, {0, 1.2, 0}, 50.0 * kRadians, double(kW) / kH); }

class RenderBadInput : public GpuSuite {};

TEST_F(RenderBadInput, AThousandBonesAreDrawnEachByItsOwnJoint) {
    const Avatar a = thousandBones();
    renderer_->setAvatar(a);
    ASSERT_EQ(renderer_->avatarJointCount(), size_t(kBones));
    EXPECT_GE(renderer_->maxAvatarJoints(), size_t(kBones));
    // Every joint where it rests, but the last, lifted 30 cm above the grid.
    RenderScene scene;
    scene.palette.assign(kBones, glm::mat4(1.0f));
    const Vec3 lift(0, 0.3, 0);
    scene.palette[kBones - 1] = glm::translate(glm::mat4(1.0f), glm::vec3(lift));
    const Camera camera = frontCamera();
    const RgbaImage with = renderer_->render(scene, camera);
    RenderScene empty;
    const RgbaImage without = renderer_->render(empty, camera);
    auto drawn = [&](const Vec3& p) {
        const glm::dvec3 px = projectToPixel(camera, p, kW, kH);
        EXPECT_TRUE(onPicture(px));
        return difference(with, without, int(px.x), int(px.y)) > 30;
    };
    int missing = 0;
    for (int j = 0; j < kBones - 1; ++j) missing += !drawn(restCentre(j));
    EXPECT_EQ(missing, 0);
    EXPECT_TRUE(drawn(restCentre(kBones - 1) + lift));  // joint 999's matrix moved its square
    EXPECT_FALSE(drawn(restCentre(kBones - 1)));        // and nothing is left where it was
}

// The choosers and the study switch avatars on one renderer: each switch frees the last
// avatar's memory, so a user who switches fifty times holds one avatar's blocks, and the
// renderer's own arena does not grow; the last avatar is the one drawn.
TEST_F(RenderBadInput, SwitchingAvatarsFreesTheLastOnesMemory) {
    Avatar a = thousandBones();
    // A white 1024 x 1024 texture (4 MiB) too: fifty kept would be 200 MiB.
    a.textures = {AvatarTexture{1024, 1024, std::vector<std::uint8_t>(size_t(1024) * 1024 * 4, 255)}};
    a.materials[0].baseColorTexture = 0;
    renderer_->setAvatar(a);
    const size_t ownBlocks = renderer_->arena().blockCount();
    const size_t avatarBlocks = renderer_->avatarMemoryBlocks();
    ASSERT_GT(avatarBlocks, 0u);
    for (int k = 0; k < 50; ++k) {
        a.materials[0].baseColor = k % 2 ? glm::vec4(0.1f, 0.9f, 0.1f, 1.0f) : glm::vec4(0.9f, 0.1f, 0.1f, 1.0f);
        renderer_->setAvatar(a);
    }
    EXPECT_EQ(renderer_->avatarMemoryBlocks(), avatarBlocks);
    EXPECT_EQ(renderer_->arena().blockCount(), ownBlocks);
    // The 50th (k = 49, odd): green.
    RenderScene scene;
    scene.palette.assign(kBones, glm::mat4(1.0f));
    const RgbaImage picture = renderer_->render(scene, frontCamera());
    const glm::dvec3 px = projectToPixel(frontCamera(), restCentre(500), kW, kH);
    const std::uint8_t* rgba = picture.at(int(px.x), int(px.y));
    EXPECT_GT(rgba[1], rgba[0] + 60) << "red " << int(rgba[0]) << " green " << int(rgba[1]);
}

// The views of one device upload an avatar once (Renderer::shareAvatar: the window's mirror
// and top view). A view sharing it draws what its own upload would, byte for byte, with its own
// pose; the first view's next avatar leaves the sharer drawing the one it shares.
TEST_F(RenderBadInput, ViewsOfOneDeviceShareTheAvatarsUploadAndEachPosesItsOwn) {
    const Avatar red = thousandBones();
    Avatar green = red;
    green.materials[0].baseColor = glm::vec4(0.1f, 0.9f, 0.1f, 1.0f);
    auto a = Renderer::build(*context_, kW, kH), b = Renderer::build(*context_, kW, kH);
    ASSERT_TRUE(a) << a.error();
    ASSERT_TRUE(b) << b.error();
    Renderer &first = *a.value(), &sharer = *b.value();
    EXPECT_THROW(sharer.shareAvatar(first), std::invalid_argument);  // nothing to share yet
    first.setAvatar(red);
    sharer.shareAvatar(first);
    EXPECT_TRUE(sharer.sharesAvatarWith(first));
    EXPECT_EQ(sharer.avatarJointCount(), size_t(kBones));
    renderer_->setAvatar(red);  // an upload of its own
    EXPECT_FALSE(renderer_->sharesAvatarWith(first));

    RenderScene still;
    still.palette.assign(kBones, glm::mat4(1.0f));
    RenderScene raised = still;  // bone 500's square 20 cm up
    raised.palette[500] = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.2f, 0.0f));
    const RgbaImage own = renderer_->render(raised, frontCamera());
    const RgbaImage firstStill = first.render(still, frontCamera());
    const RgbaImage shared = sharer.render(raised, frontCamera());
    EXPECT_EQ(shared.pixels, own.pixels);
    EXPECT_EQ(first.render(still, frontCamera()).pixels, firstStill.pixels);  // its own palette, still
    const glm::dvec3 at = projectToPixel(frontCamera(), restCentre(500), kW, kH);
    EXPECT_GT(difference(firstStill, shared, int(at.x), int(at.y)), 30);

    first.setAvatar(green);
    EXPECT_FALSE(sharer.sharesAvatarWith(first));
    EXPECT_EQ(sharer.render(raised, frontCamera()).pixels, own.pixels);  // still the red one
    const glm::dvec3 px = projectToPixel(frontCamera(), restCentre(10), kW, kH);
    sharer.shareAvatar(first);
    const RgbaImage now = sharer.render(still, frontCamera());
    EXPECT_GT(now.at(int(px.x), int(px.y))[1], now.at(int(px.x), int(px.y))[0] + 60) << "the green avatar";
}

TEST_F(RenderBadInput, MoreJointsThanThePaletteAddressesAreRefusedNamingTheLimit) {
    const Avatar before = thousandBones();
    renderer_->setAvatar(before);
    Avatar tooMany = before;
    tooMany.name = "seventy thousand bones";
    tooMany.skeleton.joints.resize(70000);  // vertices still name only the first thousand
    for (size_t j = kBones; j < tooMany.skeleton.joints.size(); ++j) tooMany.skeleton.joints[j].parent = int(j) - 1;
    try {
        renderer_->setAvatar(tooMany);
        ADD_FAILURE() << "an avatar of 70000 joints was taken";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("'seventy thousand bones' has 70000 joints"), std::string::npos) << m;
        EXPECT_NE(m.find("at most 65536"), std::string::npos) << m;  // 16-bit joint indices
    }
    // The avatar before is still drawn.
    EXPECT_EQ(renderer_->avatarJointCount(), size_t(kBones));
    RenderScene scene;
    scene.palette.assign(kBones, glm::mat4(1.0f));
    const RgbaImage after = renderer_->render(scene, frontCamera());
    const RgbaImage without = renderer_->render(RenderScene{}, frontCamera());
    const glm::dvec3 px = projectToPixel(frontCamera(), restCentre(500), kW, kH);
    EXPECT_GT(difference(after, without, int(px.x), int(px.y)), 30);
    // And a palette of the wrong length is the caller's bug, not a crash.
    scene.palette.resize(70000);
    EXPECT_THROW(renderer_->render(scene, frontCamera()), std::invalid_argument);
}

TEST(RenderDeviceLoss, ALostDeviceIsAnErrorSayingSoNeverAHang) {
    auto c = GpuContextBuilder().requestValidation(true).build();
    ASSERT_TRUE(c) << c.error();
    const GpuContext& ctx = *c.value();
    {
        auto r = Renderer::build(ctx, kW, kH);
        ASSERT_TRUE(r) << r.error();
        Renderer& renderer = *r.value();
        const RgbaImage before = renderer.render(RenderScene{}, frontCamera());
        EXPECT_FALSE(ctx.lost());

        ctx.simulateDeviceLoss();
        for (int attempt = 0; attempt < 2; ++attempt) {  // the first loss, and every picture after
            const auto start = std::chrono::steady_clock::now();
            try {
                renderer.render(RenderScene{}, frontCamera());
                ADD_FAILURE() << "a picture from a lost device";
            } catch (const GpuError& e) {
                const std::string m = e.what();
                EXPECT_NE(m.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << m;
                EXPECT_NE(m.find("the GPU was lost"), std::string::npos) << m;
            }
            EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
            EXPECT_TRUE(ctx.lost());
        }
        // An avatar's texture upload is a submission too.
        Avatar textured;
        textured.name = "textured";
        textured.skeleton.joints.resize(1);
        AvatarPrimitive p;
        p.vertices.resize(3);
        p.indices = {0, 1, 2};
        p.material = 0;
        textured.primitives = {p};
        textured.materials.assign(1, AvatarMaterial{});
        textured.materials[0].baseColorTexture = 0;
        textured.textures = {{1, 1, {1, 2, 3, 255}}};
        EXPECT_THROW(renderer.setAvatar(textured), GpuError);
    }  // the renderer goes without waiting on the lost device
    EXPECT_EQ(ctx.validation().warningsAndErrors(), 0);
    for (const std::string& m : ctx.validation().messages()) ADD_FAILURE() << m;
}

}  // namespace
}  // namespace fa::render
