#pragma once
// An avatar as the engine holds it, whatever file it came from: the humanoid skeleton
// (calibration/humanoid.h, in its normalised model space), the skinned meshes bound to it, and
// what the renderer needs of materials and textures. Loaded by avatar_gltf.h from .gltf, .glb
// and .vrm; made by procedural_avatar.h for the presets.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "humanoid.h"
#include "spring_bones.h"

namespace fa {

struct AvatarVertex {
    glm::vec3 position{0.0f};  // model space (humanoid.h's convention), rest pose
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};
    glm::u16vec4 joints{0};    // indices into Skeleton::joints
    glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};  // sum to 1
};

// Which views show a primitive, VRM's first-person annotation (VRM 0.x firstPersonFlag, VRM
// 1.0 firstPerson.meshAnnotations' type). The eye views (the headset's eyes, the window's and
// `render`'s views from the eyes) are first person; the reflection, the top view and the
// spectator are third person. Auto, the default for a glTF or Mixamo avatar with no
// annotation: the renderer hides from the eye views the triangles skinned to the head
// (engine/render/README.md, "First person").
enum class FirstPersonUse { Auto, Both, ThirdPersonOnly, FirstPersonOnly };

struct AvatarPrimitive {
    std::vector<AvatarVertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
    int material = -1;                   // index into Avatar::materials, -1 for the default
    FirstPersonUse firstPerson = FirstPersonUse::Auto;
};

// How a material's alpha (its base colour's, times its texture's) is used: glTF's alphaMode.
enum class AlphaMode { Opaque, Mask, Blend };

// The base-colour texture's sampler, in glTF's numbers (its samplers' magFilter, minFilter,
// wrapS, wrapT; -1: the file sets none, which the renderer takes as linear, mipmapped).
struct AvatarSampler {
    int magFilter = -1, minFilter = -1;
    int wrapS = 10497, wrapT = 10497;  // REPEAT, glTF's default
    bool operator==(const AvatarSampler&) const = default;
};

struct AvatarMaterial {
    std::string name;
    glm::vec4 baseColor{1.0f};  // linear RGBA
    int baseColorTexture = -1;  // index into Avatar::textures
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;   // Mask: drawn where alpha >= this
    bool doubleSided = false;   // both faces drawn, the back one lit as facing the other way
    bool unlit = false;         // KHR_materials_unlit: the base colour as it is, no light
    AvatarSampler baseColorSampler;
};

struct AvatarTexture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, sRGB
};

struct Avatar {
    std::string name;                     // preset name or the file's path
    Skeleton skeleton;
    // Per skeleton joint: model space to the joint's rest frame (the glTF inverse bind
    // matrix, brought into the normalised model space), so joint * inverseBind is identity at
    // rest.
    std::vector<glm::dmat4> inverseBind;
    std::vector<AvatarPrimitive> primitives;
    // The joint whose subtree Auto hides from the eyes: VRM 0.x's firstPersonBone, else the
    // head's joint; -1: the head's.
    int firstPersonJoint = -1;
    std::vector<AvatarMaterial> materials;
    std::vector<AvatarTexture> textures;
    // VRM's spring bones (hair, skirts), empty for a file without them and for the presets.
    SpringBones springBones;
};

}  // namespace fa
