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

namespace fa {

struct AvatarVertex {
    glm::vec3 position{0.0f};  // model space (humanoid.h's convention), rest pose
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};
    glm::u16vec4 joints{0};    // indices into Skeleton::joints
    glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};  // sum to 1
};

struct AvatarPrimitive {
    std::vector<AvatarVertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
    int material = -1;                   // index into Avatar::materials, -1 for the default
};

struct AvatarMaterial {
    std::string name;
    glm::vec4 baseColor{1.0f};  // linear RGBA
    int baseColorTexture = -1;  // index into Avatar::textures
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
    std::vector<AvatarMaterial> materials;
    std::vector<AvatarTexture> textures;
};

}  // namespace fa
