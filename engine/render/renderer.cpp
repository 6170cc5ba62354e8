#include "renderer.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace fa::render {
namespace {

constexpr VkDeviceSize kSceneVertexCapacity = 32768;
const glm::vec4 kNoClip(0.0f, 0.0f, 0.0f, 1.0f);  // dot with (p, 1) is 1: nothing is clipped

}  // namespace

Built<std::unique_ptr<Renderer>> Renderer::build(const GpuContext& context, uint32_t width, uint32_t height) {
    using Result = Built<std::unique_ptr<Renderer>>;
    if (width == 0 || height == 0 || width > 8192 || height > 8192)
        return Result::fail("picture size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is not 1 to 8192 pixels a side");
    std::unique_ptr<Renderer> r(new Renderer(context));
    try {
        r->arena_ = std::make_unique<GpuArena>(context);
        r->target_ = std::make_unique<OffscreenTarget>(context, *r->arena_, width, height);
        r->pipelines_ = std::make_unique<Pipelines>(context, r->target_->renderPass(), context.pictureSamples());
        r->sceneVertices_ = createBuffer(context, *r->arena_, kSceneVertexCapacity * sizeof(SceneVertex),
                                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUse::HostVisible);
        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = 1;
        poolInfo.poolSizeCount = 1;
        poolInfo.pPoolSizes = &size;
        vkCheck(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &r->descriptorPool_),
                "vkCreateDescriptorPool");
        const VkDescriptorSetLayout setLayout = r->pipelines_->setLayout();
        VkDescriptorSetAllocateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        setInfo.descriptorPool = r->descriptorPool_;
        setInfo.descriptorSetCount = 1;
        setInfo.pSetLayouts = &setLayout;
        vkCheck(vkAllocateDescriptorSets(context.device(), &setInfo, &r->paletteSet_), "vkAllocateDescriptorSets");
    } catch (const GpuError& e) {
        return Result::fail(e.what());
    }
    return Result::ok(std::move(r));
}

Renderer::~Renderer() {
    const VkDevice d = context_.device();
    vkDeviceWaitIdle(d);
    if (descriptorPool_) vkDestroyDescriptorPool(d, descriptorPool_, nullptr);
    for (GpuBuffer& b : ownedBuffers_) destroyBuffer(context_, b);
    destroyBuffer(context_, sceneVertices_);
    pipelines_.reset();
    target_.reset();
    arena_.reset();  // the memory last, once nothing is bound to it
}

void Renderer::setAvatar(const Avatar& avatar) {
    std::vector<AvatarVertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<AvatarDraw> draws;
    for (const AvatarPrimitive& p : avatar.primitives) {
        if (p.indices.empty()) continue;
        AvatarDraw d;
        d.firstIndex = static_cast<uint32_t>(indices.size());
        d.indexCount = static_cast<uint32_t>(p.indices.size());
        d.vertexOffset = static_cast<int32_t>(vertices.size());
        if (p.material >= 0 && p.material < static_cast<int>(avatar.materials.size()))
            d.colour = avatar.materials[p.material].baseColor;
        else
            d.colour = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
        vertices.insert(vertices.end(), p.vertices.begin(), p.vertices.end());
        indices.insert(indices.end(), p.indices.begin(), p.indices.end());
        draws.push_back(d);
    }
    const size_t joints = avatar.skeleton.joints.size();
    if (vertices.empty() || joints == 0) throw std::invalid_argument("avatar '" + avatar.name + "' has no mesh");
    for (const AvatarVertex& v : vertices)
        for (int k = 0; k < 4; ++k)
            if (v.weights[k] > 0 && v.joints[k] >= joints)
                throw std::invalid_argument("avatar '" + avatar.name + "': a vertex names joint " +
                                            std::to_string(v.joints[k]) + " of " + std::to_string(joints));

    auto upload = [&](const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage) {
        GpuBuffer b = createBuffer(context_, *arena_, bytes, usage, MemoryUse::HostVisible);
        ownedBuffers_.push_back(b);
        if (data) std::memcpy(b.memory.mapped, data, bytes);
        return b;
    };
    avatarVertices_ = upload(vertices.data(), vertices.size() * sizeof(AvatarVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    avatarIndices_ = upload(indices.data(), indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    palette_ = upload(nullptr, joints * sizeof(glm::mat4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    avatarDraws_ = std::move(draws);
    jointCount_ = joints;

    vkDeviceWaitIdle(context_.device());  // the set may be in use by a picture still in flight
    VkDescriptorBufferInfo info{palette_.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = paletteSet_;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    write.pBufferInfo = &info;
    vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
}

void Renderer::recordAvatar(VkCommandBuffer cmd, const Pipelines& pipelines, Pass pass,
                            const PushConstants& base) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.get(pass));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 0, 1, &paletteSet_, 0, nullptr);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &avatarVertices_.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, avatarIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (const AvatarDraw& d : avatarDraws_) {
        PushConstants push = base;
        push.colour = d.colour;
        vkCmdPushConstants(cmd, pipelines.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
    }
}

Renderer::Prepared Renderer::prepare(const RenderScene& scene, const Camera& camera) {
    Prepared p;
    p.avatar = !scene.palette.empty();
    if (p.avatar && scene.palette.size() != jointCount_)
        throw std::invalid_argument("scene palette has " + std::to_string(scene.palette.size()) +
                                    " joints, the avatar " + std::to_string(jointCount_));
    std::vector<SceneVertex> v;
    if (scene.mirror) v = mirrorGlass(*scene.mirror);
    p.roomBegin = static_cast<uint32_t>(v.size());
    appendRoom(v, scene.room);
    if (scene.mirror) appendMirrorBody(v, *scene.mirror);
    p.devicesBegin = static_cast<uint32_t>(v.size());
    for (const DeviceModel& d : scene.devices)
        if (d.role != BodyPart::Head) appendDevice(v, d);
    p.hmdBegin = static_cast<uint32_t>(v.size());
    for (const DeviceModel& d : scene.devices)
        if (d.role == BodyPart::Head) appendDevice(v, d);
    p.end = static_cast<uint32_t>(v.size());
    if (v.size() > kSceneVertexCapacity) throw std::logic_error("scene geometry over the vertex buffer's capacity");
    std::memcpy(sceneVertices_.memory.mapped, v.data(), v.size() * sizeof(SceneVertex));
    if (p.avatar) std::memcpy(palette_.memory.mapped, scene.palette.data(), scene.palette.size() * sizeof(glm::mat4));

    p.mirror = scene.mirror.has_value();
    p.hideHmd = scene.hideHmd;
    p.devicesOnTop = scene.devicesOnTop;
    p.direct = {glm::mat4(camera.viewProjection()), kNoClip, glm::vec4(1.0f)};
    p.mirrored = p.direct;
    if (scene.mirror) {
        p.mirrored.viewProjection = glm::mat4(reflectedCamera(camera, *scene.mirror).viewProjection());
        p.mirrored.clipPlane = glm::vec4(mirrorPlane(*scene.mirror));
    }
    return p;
}

void Renderer::record(VkCommandBuffer cmd, const Pipelines& pipelines, const Prepared& p, VkExtent2D extent) const {
    const VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    auto drawRange = [&](Pass pass, const PushConstants& push, uint32_t first, uint32_t last) {
        if (last <= first) return;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.get(pass));
        const VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &sceneVertices_.buffer, &zero);
        vkCmdPushConstants(cmd, pipelines.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
        vkCmdDraw(cmd, last - first, 1, first, 0);
    };
    // The mirror's steps (renderer.h).
    if (p.mirror) {
        drawRange(Pass::MirrorMask, p.direct, 0, p.roomBegin);                                  // 1
        drawRange(Pass::SceneMirrored, p.mirrored, p.roomBegin, p.end);                         // 2, the HMD too
        if (p.avatar) recordAvatar(cmd, pipelines, Pass::AvatarMirrored, p.mirrored);
        drawRange(Pass::MirrorGlass, p.direct, 0, p.roomBegin);                                 // 3
    }
    drawRange(Pass::Scene, p.direct, p.roomBegin, p.devicesBegin);                              // 4
    if (p.avatar) recordAvatar(cmd, pipelines, Pass::Avatar, p.direct);
    const Pass devicePass = p.devicesOnTop ? Pass::SceneOnTop : Pass::Scene;
    drawRange(devicePass, p.direct, p.devicesBegin, p.hmdBegin);
    if (!p.hideHmd) drawRange(devicePass, p.direct, p.hmdBegin, p.end);
}

RgbaImage Renderer::render(const RenderScene& scene, const Camera& camera) {
    const Prepared prepared = prepare(scene, camera);
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        VkClearValue clears[2];
        clears[0].color = kBackground;
        clears[1].depthStencil = {1.0f, 0};
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = target_->renderPass();
        begin.framebuffer = target_->framebuffer();
        begin.renderArea = {{0, 0}, {target_->width(), target_->height()}};
        begin.clearValueCount = 2;
        begin.pClearValues = clears;
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        record(cmd, *pipelines_, prepared, {target_->width(), target_->height()});
        vkCmdEndRenderPass(cmd);
        target_->recordReadback(cmd);
    });
    return target_->read();
}

Renderer::Prepared Renderer::aimed(Prepared p, const RenderScene& scene, const Camera& camera) const {
    // As prepare() aims its camera.
    p.direct = {glm::mat4(camera.viewProjection()), kNoClip, glm::vec4(1.0f)};
    p.mirrored = p.direct;
    if (scene.mirror) {
        p.mirrored.viewProjection = glm::mat4(reflectedCamera(camera, *scene.mirror).viewProjection());
        p.mirrored.clipPlane = glm::vec4(mirrorPlane(*scene.mirror));
    }
    return p;
}

void Renderer::drawInto(VkCommandBuffer cmd, const ImageTarget& target, VkFramebuffer framebuffer,
                        const Pipelines& pipelines, const Prepared& prepared) const {
    VkClearValue clears[2];
    clears[0].color = kBackground;
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = target.renderPass();
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {target.width(), target.height()}};
    begin.clearValueCount = 2;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    record(cmd, pipelines, prepared, {target.width(), target.height()});
    vkCmdEndRenderPass(cmd);
}

}  // namespace fa::render
