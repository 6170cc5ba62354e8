#pragma once
// Pictures of an avatar in its rest pose, for the texture and material tests: the palette at
// its own size, a camera before it, one material for all of it, and the hue of a pixel.
#include <algorithm>
#include <map>
#include <cstdint>
#include <utility>
#include <vector>

#include "avatar.h"
#include "camera.h"
#include "render_fixture.h"
#include "skinning.h"
#include "test_support.h"

namespace fa::render::gpu_test {

// The avatar in its rest T-pose at the origin: the palette and every joint in stage space.
struct Rest {
    std::vector<glm::dmat4> world;
    std::vector<glm::mat4> palette;
};
inline Rest rest(const Avatar& a) {
    Rest r;
    r.world = modelTransforms(a.skeleton);
    FittedSkeleton unfitted;  // at its own size: the palette is world * inverse bind
    unfitted.skeleton = a.skeleton;
    for (const glm::dmat4& m : skinningPalette(r.world, unfitted, a.inverseBind)) r.palette.emplace_back(m);
    return r;
}

inline Camera frontCamera() {
    return lookAtCamera({0.0, 1.0, 3.4}, {0, 0.95, 0}, 50.0 * testing_support::kRadians, double(kW) / kH);
}

// One material for every primitive: `colour` times texture `texture` (-1: none).
inline Avatar withMaterial(Avatar a, glm::vec4 colour, int texture) {
    AvatarMaterial m;
    m.name = "test";
    m.baseColor = colour;
    m.baseColorTexture = texture;
    a.materials = {m};
    for (AvatarPrimitive& p : a.primitives) p.material = 0;
    return a;
}

// A 2x1 texture: its left texel (u < 0.5) red, its right blue. Every vertex on the avatar's
// -X side (its left arm's side) maps to the red texel's middle, on +X to the blue one's.
inline Avatar twoColoured(Avatar a) {
    a.textures = {{2, 1, {255, 0, 0, 255, 0, 0, 255, 255}}};
    for (AvatarPrimitive& p : a.primitives)
        for (AvatarVertex& v : p.vertices) v.uv = {v.position.x < 0 ? 0.25f : 0.75f, 0.5f};
    return withMaterial(std::move(a), glm::vec4(1.0f), 0);
}

enum class Hue { Red, Green, Blue, Grey };
inline Hue hueOf(const std::uint8_t* rgb) {
    const int r = rgb[0], g = rgb[1], b = rgb[2];
    const int top = std::max({r, g, b}), low = std::min({r, g, b});
    if (top - low < 30) return Hue::Grey;
    return top == r ? Hue::Red : top == g ? Hue::Green : Hue::Blue;
}

// The avatar drawn before the camera, and its pixels counted by hue.
class AvatarPictureSuite : public GpuSuite {
protected:
    // The avatar's pixels (where it differs from the empty room) beyond its shoulders, by side
    // of the picture: out_left and out_right count each hue.
    // set: give the renderer the avatar first; else it must already be drawing it.
    void armHues(const Avatar& avatar, std::map<Hue, size_t>& out_left, std::map<Hue, size_t>& out_right,
                 bool set = true) {
        if (set) renderer_->setAvatar(avatar);
        const Rest r = rest(avatar);
        RenderScene scene;
        scene.palette = r.palette;
        const Camera camera = frontCamera();
        const RgbaImage with = renderer_->render(scene, camera);
        scene.palette.clear();
        const RgbaImage without = renderer_->render(scene, camera);
        const Skeleton& s = avatar.skeleton;
        const double leftShoulder = projectToPixel(camera, Vec3(r.world[s.bone[index(HumanBone::LeftUpperArm)]][3]), kW, kH).x;
        const double rightShoulder = projectToPixel(camera, Vec3(r.world[s.bone[index(HumanBone::RightUpperArm)]][3]), kW, kH).x;
        // The camera looks at the avatar's front... or its back: whichever side its -X arm is on.
        const double lo = std::min(leftShoulder, rightShoulder) - 5, hi = std::max(leftShoulder, rightShoulder) + 5;
        const bool minusXOnTheLeft = leftShoulder < rightShoulder;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x) {
                if (difference(with, without, x, y) <= kDiffers || (x > lo && x < hi)) continue;
                const bool minusX = (x <= lo) == minusXOnTheLeft;
                ++(minusX ? out_left : out_right)[hueOf(with.at(x, y))];
            }
    }
    // Of the coloured pixels: grey ones are the silhouette's edge, blended with the grey wall,
    // or the deepest shade.
    static double share(std::map<Hue, size_t>& counts, Hue hue) {
        size_t all = 0;
        for (const auto& [h, n] : counts) all += h == Hue::Grey ? 0 : n;
        return all ? double(counts[hue]) / double(all) : 0.0;
    }
};

}  // namespace fa::render::gpu_test
