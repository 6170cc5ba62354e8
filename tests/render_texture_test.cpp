// Avatars' base-colour textures (avatar_textures.h) on a real Vulkan device with the
// validation layer on: a textured avatar shows its texture's colours where its UVs point, a
// texture-less one its material's colour, exactly as if it had a 1x1 white texture (the
// documented fallback), and a texture the renderer cannot hold is refused without losing the
// avatar it had.
#include <algorithm>
#include <filesystem>
#include <map>

#include "avatar_picture.h"
#include "avatar_source.h"
#include "render_fixture.h"
#include "test_support.h"

namespace fa::render {
namespace {

using namespace gpu_test;

using RenderTexture = AvatarPictureSuite;
using testing_support::kRadians;

TEST_F(RenderTexture, ATexturedAvatarShowsItsTexturesColoursWhereItsUvsPoint) {
    std::map<Hue, size_t> minusX, plusX;
    armHues(twoColoured(resolveAvatar("SA_male")), minusX, plusX);
    ASSERT_GT(minusX.size() + plusX.size(), 0u);
    // The arms are red on the -X side, blue on the +X side (edges blend with the wall).
    EXPECT_GT(share(minusX, Hue::Red), 0.98) << minusX[Hue::Red] << " red of the -X arm's pixels";
    EXPECT_GT(share(plusX, Hue::Blue), 0.98) << plusX[Hue::Blue] << " blue of the +X arm's pixels";
    EXPECT_GT(minusX[Hue::Red], 300u);
    EXPECT_GT(plusX[Hue::Blue], 300u);
}

TEST_F(RenderTexture, ATexturelessAvatarDrawsInItsMaterialColourAsOverAWhiteTexture) {
    const Avatar plain = withMaterial(resolveAvatar("SA_male"), glm::vec4(0.15f, 0.6f, 0.2f, 1.0f), -1);
    std::map<Hue, size_t> minusX, plusX;
    armHues(plain, minusX, plusX);
    EXPECT_GT(share(minusX, Hue::Green), 0.98);
    EXPECT_GT(share(plusX, Hue::Green), 0.98);
    EXPECT_LT(minusX[Hue::Grey] + plusX[Hue::Grey], minusX[Hue::Green] + plusX[Hue::Green]);
    EXPECT_GT(minusX[Hue::Green] + plusX[Hue::Green], 600u);

    // The fallback is white: the same avatar with an explicit 1x1 white texture draws the same.
    const Rest r = rest(plain);
    RenderScene scene;
    scene.palette = r.palette;
    renderer_->setAvatar(plain);
    const RgbaImage fallback = renderer_->render(scene, frontCamera());
    Avatar white = plain;
    white.textures = {{1, 1, {255, 255, 255, 255}}};
    white.materials[0].baseColorTexture = 0;
    renderer_->setAvatar(white);
    const RgbaImage explicitWhite = renderer_->render(scene, frontCamera());
    size_t differing = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) differing += difference(fallback, explicitWhite, x, y) > 1;
    EXPECT_EQ(differing, 0u);
}

TEST_F(RenderTexture, TheThirdPartyAvatarHasNoTextureAndDrawsInItsMaterialColour) {
    const std::filesystem::path file = std::filesystem::path(FA_SHARED_DIR) / "avatars" / "cryptovoxels.vrm";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not there (shared/avatars/README.md)";
    const Avatar a = resolveAvatar(file.string());
    // Its one material: a white factor and no baseColorTexture (checked in the file's JSON).
    ASSERT_EQ(a.textures.size(), 0u);
    ASSERT_EQ(a.materials.size(), 1u);
    EXPECT_EQ(a.materials[0].baseColorTexture, -1);
    std::map<Hue, size_t> minusX, plusX;
    armHues(a, minusX, plusX);
    // White, lit: the arms are grey, hardly a pixel of them coloured.
    const size_t grey = minusX[Hue::Grey] + plusX[Hue::Grey];
    EXPECT_GT(grey, 200u);
    EXPECT_LT(minusX[Hue::Red] + minusX[Hue::Green] + minusX[Hue::Blue] + plusX[Hue::Red] + plusX[Hue::Green] +
                  plusX[Hue::Blue],
              grey / 50);
}

TEST_F(RenderTexture, ATextureThatCannotBeHeldIsRefusedAndTheAvatarBeforeIsKept) {
    const Avatar before = twoColoured(resolveAvatar("SA_male"));
    renderer_->setAvatar(before);
    Avatar broken = resolveAvatar("SA_female");
    broken.textures = {{4, 4, std::vector<std::uint8_t>(10, 0)}};  // not 4 x 4 x 4 bytes
    broken.materials[0].baseColorTexture = 0;
    try {
        renderer_->setAvatar(broken);
        ADD_FAILURE() << "a texture of 10 bytes for 4x4 pixels was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("texture 0 (4x4)"), std::string::npos) << e.what();
    }
    Avatar huge = broken;
    huge.textures = {{1 << 20, 1, {}}};  // a million pixels wide: no device's 2D images are
    huge.textures[0].rgba.assign(size_t(4) << 20, 128);
    EXPECT_THROW(renderer_->setAvatar(huge), std::invalid_argument);
    // The avatar before is still the one drawn, its texture too.
    EXPECT_EQ(renderer_->avatarJointCount(), before.skeleton.joints.size());
    std::map<Hue, size_t> minusX, plusX;
    armHues(before, minusX, plusX, false);
    EXPECT_GT(share(minusX, Hue::Red), 0.98);
    EXPECT_GT(minusX[Hue::Red], 300u);
}

}  // namespace
}  // namespace fa::render
