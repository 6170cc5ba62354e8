// libFuzzer target for the glTF avatar loader: the same bytes as glTF binary (.glb, .vrm) and
// as glTF JSON (.gltf), with no folder, so nothing outside the input is read. InputError is
// the normal answer to bad bytes; any other exception, a crash, a sanitizer report, or an
// accepted avatar that breaks avatar_gltf.h's promises is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "avatar_gltf.h"
#include "error.h"

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "accepted avatar breaks its promise: %s\n", what);
    std::abort();
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void checkPromises(const fa::Avatar& a) {
    const fa::Skeleton& s = a.skeleton;
    for (int b = 0; b < fa::kHumanBoneCount; ++b) {
        if (fa::isRequiredBone(static_cast<fa::HumanBone>(b)) && s.bone[b] < 0) broken("a required bone is missing");
        if (s.bone[b] >= static_cast<int>(s.joints.size())) broken("a bone beyond the joints");
    }
    for (size_t j = 0; j < s.joints.size(); ++j)
        if (s.joints[j].parent >= static_cast<int>(j)) broken("a parent after its child");
    if (a.inverseBind.size() != s.joints.size()) broken("one inverse bind matrix per joint");
    const std::vector<glm::dmat4> joints = fa::modelTransforms(s);
    for (size_t j = 0; j < joints.size(); ++j) {
        const glm::dmat4 product = joints[j] * a.inverseBind[j];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!(std::abs(product[c][r] - (c == r ? 1.0 : 0.0)) < 1e-6))
                    broken("joint * inverseBind is not identity");
    }
    const fa::Vec3 hips = fa::restPosition(s, fa::HumanBone::Hips);
    if (!(std::abs(hips.x) < 1e-6 && std::abs(hips.z) < 1e-6)) broken("hips off x = z = 0");
    float low = INFINITY, high = -INFINITY;
    for (const fa::AvatarPrimitive& p : a.primitives) {
        for (const fa::AvatarVertex& v : p.vertices) {
            if (!finite(v.position) || !finite(v.normal)) broken("a non-finite vertex");
            for (int k = 0; k < 4; ++k)
                if (v.joints[k] >= s.joints.size()) broken("a vertex joint beyond the skeleton");
            if (!(std::abs(v.weights.x + v.weights.y + v.weights.z + v.weights.w - 1.0f) < 1e-4f))
                broken("weights do not sum to 1");
            low = std::min(low, v.position.y), high = std::max(high, v.position.y);
        }
        if (p.indices.size() % 3 != 0) broken("not whole triangles");
        for (std::uint32_t i : p.indices)
            if (i >= p.vertices.size()) broken("an index beyond the vertices");
        if (p.material >= static_cast<int>(a.materials.size())) broken("a material beyond the materials");
    }
    if (!(std::abs(low) < 1e-4f)) broken("the floor is not at y = 0");
    if (!(high - low >= 0.3f && high - low <= 4.0f)) broken("an absurd height");
    if (!(s.eyeHeight > 0 && s.eyeHeight <= high)) broken("the eye height is outside the avatar");
    for (const fa::AvatarMaterial& m : a.materials)
        if (m.baseColorTexture >= static_cast<int>(a.textures.size())) broken("a texture beyond the textures");
    for (const fa::AvatarTexture& t : a.textures)
        if (t.rgba.size() != static_cast<size_t>(t.width) * t.height * 4) broken("texture size");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    for (bool binary : {true, false}) {
        try {
            checkPromises(fa::parseAvatar(bytes, binary ? "input.glb" : "input.gltf", {}, binary));
        } catch (const fa::InputError&) {
            // refused: the expected outcome for most inputs
        }
    }
    return 0;
}
