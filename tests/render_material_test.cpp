// The avatar's materials beyond their colour and texture (avatar.h's AvatarMaterial), on a real
// Vulkan device with the validation layer on: glTF's alpha modes (a mask cuts out, a blend lets
// the room through by the alpha, opaque ignores it), double-sided surfaces seen from behind,
// unlit materials in their colour exactly, and the texture's sampler: its wrap, its filters,
// and the mipmaps that keep a fine texture seen from afar from shimmering.
#include <cmath>
#include <map>
#include <vector>

#include "avatar_picture.h"
#include "avatar_source.h"
#include "render_fixture.h"

namespace fa::render {
namespace {

using namespace gpu_test;
using RenderMaterial = AvatarPictureSuite;

Avatar alphaMode(Avatar a, AlphaMode mode, float cutoff = 0.5f) {
    for (AvatarMaterial& m : a.materials) m.alphaMode = mode, m.alphaCutoff = cutoff;
    return a;
}

// twoColoured's texture with its red texel (the -X side's) fully transparent.
Avatar redSideTransparent(Avatar a) {
    a = twoColoured(std::move(a));
    a.textures[0].rgba[3] = 0;
    return a;
}

double linear(std::uint8_t srgb) {
    const double c = srgb / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The picture of the avatar at rest before frontCamera, and the room's without it.
struct Pictures {
    RgbaImage with, without;
};
Pictures pictures(Renderer& renderer, const Avatar& avatar) {
    renderer.setAvatar(avatar);
    RenderScene scene;
    scene.palette = rest(avatar).palette;
    Pictures p;
    p.with = renderer.render(scene, frontCamera());
    scene.palette.clear();
    p.without = renderer.render(scene, frontCamera());
    return p;
}

size_t differing(const RgbaImage& a, const RgbaImage& b) {
    size_t n = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) n += difference(a, b, x, y) > kDiffers;
    return n;
}

TEST_F(RenderMaterial, AMaskCutsOutWhereTheTexturesAlphaIsUnderTheCutoff) {
    const Avatar base = redSideTransparent(resolveAvatar("SA_male"));
    std::map<Hue, size_t> minusX, plusX;
    armHues(alphaMode(base, AlphaMode::Mask), minusX, plusX);
    // The -X side's texel is cut out: nothing of that arm differs from the room behind it.
    size_t left = 0;
    for (const auto& [hue, n] : minusX) left += n;
    EXPECT_EQ(left, 0u) << minusX[Hue::Red] << " red pixels on the cut-out side";
    EXPECT_GT(share(plusX, Hue::Blue), 0.98);
    EXPECT_GT(plusX[Hue::Blue], 300u);
    // Opaque, the same texture's alpha is ignored: the arm is red.
    minusX.clear(), plusX.clear();
    armHues(base, minusX, plusX);
    EXPECT_GT(share(minusX, Hue::Red), 0.98);
    EXPECT_GT(minusX[Hue::Red], 300u);
}

TEST_F(RenderMaterial, AMaterialItsAlphaHidesEverywhereIsNotDrawn) {
    Avatar a = withMaterial(resolveAvatar("SA_male"), glm::vec4(0.9f, 0.1f, 0.1f, 0.2f), -1);
    const Pictures masked = pictures(*renderer_, alphaMode(a, AlphaMode::Mask, 0.5f));
    EXPECT_EQ(differing(masked.with, masked.without), 0u);
    a.materials[0].baseColor.a = 0.0f;
    const Pictures blended = pictures(*renderer_, alphaMode(a, AlphaMode::Blend));
    EXPECT_EQ(differing(blended.with, blended.without), 0u);
}

TEST_F(RenderMaterial, ABlendLetsTheRoomThroughByTheAlpha) {
    const Avatar a = withMaterial(resolveAvatar("SA_male"), glm::vec4(0.9f, 0.1f, 0.1f, 0.4f), -1);
    const Pictures opaque = pictures(*renderer_, a);
    const Pictures blended = pictures(*renderer_, alphaMode(a, AlphaMode::Blend));
    // In linear light each pixel is 0.4 of the opaque avatar's over 0.6 of the room's.
    size_t avatarPixels = 0, asBlended = 0;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x) {
            if (difference(opaque.with, opaque.without, x, y) <= kDiffers) continue;
            ++avatarPixels;
            bool all = true;
            for (int c = 0; c < 3; ++c) {
                const double want = 0.4 * linear(opaque.with.at(x, y)[c]) + 0.6 * linear(opaque.without.at(x, y)[c]);
                all = all && std::abs(linear(blended.with.at(x, y)[c]) - want) < 0.02;
            }
            asBlended += all;
        }
    ASSERT_GT(avatarPixels, 2000u);
    // Where the avatar's own front surfaces overlap on screen (an arm before the body's side),
    // each blends over the other: a few pixels more.
    EXPECT_GT(double(asBlended) / double(avatarPixels), 0.9) << asBlended << " of " << avatarPixels;
}

// A green square of 0.3 m, 0.5 m before the avatar's hips toward the camera, its front face
// turned away from the camera: drawn only if double-sided.
Avatar withSquareFacingAway(Avatar a, bool doubleSided) {
    AvatarMaterial green;
    green.name = "square";
    green.baseColor = glm::vec4(0.1f, 0.8f, 0.1f, 1.0f);
    green.doubleSided = doubleSided;
    a.materials.push_back(green);
    AvatarPrimitive square;
    square.material = int(a.materials.size()) - 1;
    const uint16_t hips = uint16_t(a.skeleton.bone[index(HumanBone::Hips)]);
    for (const glm::vec2 corner : {glm::vec2(-0.15f, 0.8f), glm::vec2(0.15f, 0.8f), glm::vec2(0.15f, 1.1f),
                                   glm::vec2(-0.15f, 1.1f)}) {
        AvatarVertex v;
        v.position = glm::vec3(corner, 0.5f);
        v.normal = glm::vec3(0.0f, 0.0f, -1.0f);  // away from the camera at +Z
        v.joints = glm::u16vec4(hips, 0, 0, 0);
        square.vertices.push_back(v);
    }
    // Counter-clockwise seen from -Z (its front), so clockwise from the camera.
    square.indices = {0, 2, 1, 0, 3, 2};
    a.primitives.push_back(square);
    return a;
}

TEST_F(RenderMaterial, ADoubleSidedSurfaceIsSeenFromBehindLitAsFacingTheViewer) {
    const Avatar base = resolveAvatar("SA_male");
    const glm::dvec3 middle = projectToPixel(frontCamera(), Vec3(0.0, 0.95, 0.5), kW, kH);
    auto greenAround = [&](const RgbaImage& image) {
        size_t n = 0;
        for (int dy = -5; dy <= 5; ++dy)
            for (int dx = -5; dx <= 5; ++dx) n += hueOf(image.at(int(middle.x) + dx, int(middle.y) + dy)) == Hue::Green;
        return n;
    };
    const Pictures oneSided = pictures(*renderer_, withSquareFacingAway(base, false));
    EXPECT_EQ(greenAround(oneSided.with), 0u);  // its back face is culled
    const Pictures twoSided = pictures(*renderer_, withSquareFacingAway(base, true));
    EXPECT_EQ(greenAround(twoSided.with), 121u);
    // Its back face lit with its normal turned round: as the same square turned to face the
    // camera is.
    Avatar facing = withSquareFacingAway(base, false);
    AvatarPrimitive& square = facing.primitives.back();
    square.indices = {0, 1, 2, 0, 2, 3};
    for (AvatarVertex& v : square.vertices) v.normal = glm::vec3(0.0f, 0.0f, 1.0f);
    const Pictures front = pictures(*renderer_, facing);
    const std::uint8_t* back = twoSided.with.at(int(middle.x), int(middle.y));
    const std::uint8_t* ahead = front.with.at(int(middle.x), int(middle.y));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], ahead[c], 1) << "channel " << c;
}

TEST_F(RenderMaterial, ABlendedSurfaceListedFirstIsStillDrawnOverWhatIsBehindIt) {
    const Avatar base = resolveAvatar("SA_male");
    // The square turned to face the camera, before the chest, its material the file's first.
    auto withSquare = [&](AlphaMode mode) {
        Avatar a = withSquareFacingAway(base, false);
        AvatarPrimitive square = a.primitives.back();
        a.primitives.pop_back();
        square.indices = {0, 1, 2, 0, 2, 3};
        for (AvatarVertex& v : square.vertices) v.normal = glm::vec3(0.0f, 0.0f, 1.0f);
        a.materials.back().alphaMode = mode;
        a.materials.back().baseColor.a = 0.5f;
        a.primitives.insert(a.primitives.begin(), square);
        return a;
    };
    const glm::dvec3 middle = projectToPixel(frontCamera(), Vec3(0.0, 0.95, 0.5), kW, kH);
    const int x = int(middle.x), y = int(middle.y);
    const RgbaImage body = pictures(*renderer_, base).with;
    const RgbaImage square = pictures(*renderer_, withSquare(AlphaMode::Opaque)).with;
    const RgbaImage blended = pictures(*renderer_, withSquare(AlphaMode::Blend)).with;
    ASSERT_NE(hueOf(square.at(x, y)), hueOf(body.at(x, y)));  // green over the shirt
    for (int c = 0; c < 3; ++c) {
        const double want = 0.5 * linear(square.at(x, y)[c]) + 0.5 * linear(body.at(x, y)[c]);
        EXPECT_NEAR(linear(blended.at(x, y)[c]), want, 0.02) << "channel " << c;
    }
}

TEST_F(RenderMaterial, AnUnlitMaterialShowsItsColourExactly) {
    Avatar a = withMaterial(resolveAvatar("SA_male"), glm::vec4(0.6f, 0.3f, 0.1f, 1.0f), -1);
    // The colour in sRGB: 0.6, 0.3, 0.1 linear.
    const int want[3] = {203, 149, 89};
    auto exactShare = [&](const Pictures& p) {
        size_t avatar = 0, exact = 0;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x) {
                if (difference(p.with, p.without, x, y) <= kDiffers) continue;
                ++avatar;
                const std::uint8_t* c = p.with.at(x, y);
                exact += std::abs(c[0] - want[0]) <= 1 && std::abs(c[1] - want[1]) <= 1 && std::abs(c[2] - want[2]) <= 1;
            }
        return avatar ? double(exact) / double(avatar) : 0.0;
    };
    const double lit = exactShare(pictures(*renderer_, a));
    a.materials[0].unlit = true;
    const double unlit = exactShare(pictures(*renderer_, a));
    // All but the silhouette's edge, blended with the wall by the multisampling.
    EXPECT_GT(unlit, 0.85);
    EXPECT_LT(lit, 0.2);  // lit, it is shaded
}

// twoColoured, its -X side's vertices at u 1.25 and +X's at 1.75, beyond the texture's edge.
Avatar beyondTheEdge(AvatarSampler sampler) {
    Avatar a = twoColoured(resolveAvatar("SA_male"));
    for (AvatarPrimitive& p : a.primitives)
        for (AvatarVertex& v : p.vertices) v.uv.x += 1.0f;
    a.materials[0].baseColorSampler = sampler;
    return a;
}

TEST_F(RenderMaterial, TheTexturesWrapIsTheFilesSamplers) {
    auto sides = [&](int wrap) {
        std::map<Hue, size_t> minusX, plusX;
        armHues(beyondTheEdge(AvatarSampler{-1, -1, wrap, 10497}), minusX, plusX);
        return std::pair<double, double>(share(minusX, Hue::Red), share(plusX, Hue::Red));
    };
    // Repeat: 1.25 is 0.25, the red texel; 1.75 the blue.
    const auto repeat = sides(10497);
    EXPECT_GT(repeat.first, 0.98);
    EXPECT_LT(repeat.second, 0.02);
    // Clamped to the edge: both the blue texel at the right edge.
    const auto clamped = sides(33071);
    EXPECT_LT(clamped.first, 0.02);
    EXPECT_LT(clamped.second, 0.02);
    // Mirrored: 1.25 is 0.75, blue; 1.75 is 0.25, red.
    const auto mirrored = sides(33648);
    EXPECT_LT(mirrored.first, 0.02);
    EXPECT_GT(mirrored.second, 0.98);
}

// A 256x256 checkerboard of single black and white texels, repeated 50 times a metre across
// the avatar: seen from the camera, about 60 texels fall in each pixel of its arms.
Avatar finelyChequered(AvatarSampler sampler) {
    Avatar a = withMaterial(resolveAvatar("SA_male"), glm::vec4(1.0f), 0);
    AvatarTexture t{256, 256, std::vector<std::uint8_t>(256 * 256 * 4, 255)};
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            if ((x + y) % 2)
                for (int c = 0; c < 3; ++c) t.rgba[size_t(y * 256 + x) * 4 + size_t(c)] = 0;
    a.textures = {t};
    for (AvatarPrimitive& p : a.primitives)
        for (AvatarVertex& v : p.vertices) v.uv = glm::vec2(v.position.x, v.position.y) * 50.0f;
    a.materials[0].baseColorSampler = sampler;
    return a;
}

// The spread of the avatar's pixels' brightness (green channel, 0 to 255) about its mean.
double spread(const Pictures& p) {
    std::vector<double> values;
    for (int y = 0; y < int(kH); ++y)
        for (int x = 0; x < int(kW); ++x)
            if (difference(p.with, p.without, x, y) > kDiffers) values.push_back(p.with.at(x, y)[1]);
    double mean = 0, square = 0;
    for (double v : values) mean += v;
    mean /= double(values.size());
    for (double v : values) square += (v - mean) * (v - mean);
    return std::sqrt(square / double(values.size()));
}

TEST_F(RenderMaterial, MipmapsKeepAFineTextureFromShimmeringAndTheFilesFilterIsKept) {
    ASSERT_GT(renderer_->avatarTextureMipLevels(256, 256), 1u) << "lavapipe blits sRGB images with linear filtering";
    // No sampler in the file: trilinear, the checkerboard averaged to an even grey, shaded.
    const double mipmapped = spread(pictures(*renderer_, finelyChequered(AvatarSampler{})));
    // The file's NEAREST minification without mipmaps: each pixel takes one texel, black or white.
    const double nearest = spread(pictures(*renderer_, finelyChequered(AvatarSampler{9728, 9728, 10497, 10497})));
    EXPECT_LT(mipmapped, 30.0);
    EXPECT_GT(nearest, 60.0);
}

}  // namespace
}  // namespace fa::render
