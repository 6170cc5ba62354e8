#include "renderer_avatar.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "avatar_coarse.h"
#include "vk_builders.h"

namespace fa::render {
namespace {

// Each joint's sphere round the full mesh's vertices that follow it most, rest pose.
std::vector<glm::vec4> jointBoundsOf(const Avatar& avatar, size_t joints) {
    // Its box's centre and the farthest of them from it (avatarScreenScale).
    auto leading = [](const AvatarVertex& v) { return size_t(leadingJoint(v)); };
    std::vector<glm::vec3> low(joints, glm::vec3(1e30f)), high(joints, glm::vec3(-1e30f));
    for (const AvatarPrimitive& p : avatar.primitives)
        for (const AvatarVertex& v : p.vertices)
            if (const size_t j = leading(v); j < joints)
                low[j] = glm::min(low[j], v.position), high[j] = glm::max(high[j], v.position);
    std::vector<glm::vec4> bounds(joints, glm::vec4(0.0f, 0.0f, 0.0f, -1.0f));
    for (size_t j = 0; j < joints; ++j)
        if (low[j].x <= high[j].x) bounds[j] = glm::vec4(0.5f * (low[j] + high[j]), 0.0f);
    for (const AvatarPrimitive& p : avatar.primitives)
        for (const AvatarVertex& v : p.vertices)
            if (const size_t j = leading(v); j < joints)
                bounds[j].w = std::max(bounds[j].w, glm::distance(glm::vec3(bounds[j]), v.position));
    return bounds;
}

}  // namespace

Renderer::AvatarOnGpu::AvatarOnGpu(const GpuContext& c, VkDescriptorSetLayout textureSetLayout)
    : context(c), arena(std::make_unique<GpuArena>(c)) {
    textures = std::make_unique<AvatarTextures>(context, *arena, textureSetLayout);
}

Renderer::AvatarOnGpu::~AvatarOnGpu() {
    context.waitIdle();
    for (GpuBuffer* b : {&vertices, &indices})
        if (b->buffer) destroyBuffer(context, *b);
    textures.reset();
    arena.reset();  // the memory last, once nothing is bound to it
}

size_t Renderer::avatarJointCount() const { return avatar_ ? avatar_->jointCount : 0; }

size_t Renderer::avatarMemoryBlocks() const {
    return avatar_ ? avatar_->arena->blockCount() + (paletteArena_ ? paletteArena_->blockCount() : 0) : 0;
}

void Renderer::setAvatar(const Avatar& avatar) {
    std::vector<TextureBinding> bindings;  // each image with each sampler it is seen through
    AvatarMesh mesh = avatarMesh(avatar, materialDraws(avatar, bindings));
    const size_t joints = avatar.skeleton.joints.size();
    checkMesh(avatar, mesh, joints);
    // Made anew, so that nothing of the avatar drawn now changes before all of this is done: an
    // avatar refused or an upload that fails leaves it in place, textures and all.
    auto made = std::make_shared<AvatarOnGpu>(context_, pipelines_->textureSetLayout());
    made->textures->check(avatar.textures, bindings, avatar.name);
    auto upload = [&](const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage, GpuBuffer& into) {
        into = createBuffer(context_, *made->arena, bytes, usage, MemoryUse::HostVisible);
        std::memcpy(into.memory.mapped, data, bytes);
    };
    upload(mesh.vertices.data(), mesh.vertices.size() * sizeof(AvatarVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
           made->vertices);
    upload(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
           made->indices);
    made->textures->replace(avatar.textures, bindings, avatar.name, *made->arena);
    made->levels = std::move(mesh.levels);
    made->jointBounds = jointBoundsOf(avatar, joints);
    made->jointCount = joints;
    makePalette(joints);
    avatar_ = std::move(made);  // the last avatar freed, unless another view still draws it
}

void Renderer::shareAvatar(const Renderer& other) {
    if (&other.context_ != &context_)
        throw std::invalid_argument("shareAvatar: the other renderer draws on another Vulkan device");
    if (!other.avatar_) throw std::invalid_argument("shareAvatar: the other renderer has no avatar");
    if (other.avatar_ == avatar_) return;
    makePalette(other.avatar_->jointCount);
    avatar_ = other.avatar_;
}

void Renderer::makePalette(size_t joints) {
    auto arena = std::make_unique<GpuArena>(context_);
    GpuBuffer made = createBuffer(context_, *arena, joints * sizeof(glm::mat4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  MemoryUse::HostVisible);
    // The palette's set, and the last palette, may be in use by a picture still in flight.
    context_.waitIdle();
    if (palette_.buffer) destroyBuffer(context_, palette_);
    palette_ = made;
    paletteArena_ = std::move(arena);
    writeStorageDescriptor(context_.device(), paletteSet_, {palette_.buffer, 0, VK_WHOLE_SIZE});
}

}  // namespace fa::render
