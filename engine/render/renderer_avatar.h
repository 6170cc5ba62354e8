#pragma once
// The renderer's avatar on the GPU (Renderer::setAvatar): its mesh at every level of detail, its
// draws and its textures, in an arena of its own. Shared by the renderers that draw it
// (Renderer::shareAvatar: the views of one device upload it once) and freed with the last of
// them. Private to the renderer: renderer.cpp and renderer_avatar.cpp.
#include <array>
#include <memory>
#include <vector>

#include "renderer.h"

namespace fa::render {

// The avatar's vertices and indices, every level's after the full mesh's in the same buffers,
// and each level's draws.
struct Renderer::AvatarMesh {
    std::vector<AvatarVertex> vertices;
    std::vector<uint32_t> indices;
    std::array<std::vector<AvatarDraw>, kAvatarLevels> levels;
};

struct Renderer::AvatarOnGpu {
    // Throws GpuError. textureSetLayout: Pipelines::textureSetLayout() (every renderer's is
    // defined the same, so the sets suit each one's pipelines).
    AvatarOnGpu(const GpuContext& context, VkDescriptorSetLayout textureSetLayout);
    // Waits for the device: a picture in flight may still draw it.
    ~AvatarOnGpu();
    AvatarOnGpu(const AvatarOnGpu&) = delete;
    AvatarOnGpu& operator=(const AvatarOnGpu&) = delete;

    const GpuContext& context;
    std::unique_ptr<GpuArena> arena;
    std::unique_ptr<AvatarTextures> textures;  // in `arena`, the white fallback too
    GpuBuffer vertices, indices;
    std::array<std::vector<AvatarDraw>, kAvatarLevels> levels;
    // Per joint, the sphere (centre, radius; radius -1: none) of the vertices that follow it
    // most, rest model space: where the avatar comes nearest a camera.
    std::vector<glm::vec4> jointBounds;
    size_t jointCount = 0;
};

}  // namespace fa::render
