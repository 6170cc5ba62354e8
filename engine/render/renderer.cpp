#include "renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>

#include "avatar_coarse.h"
#include "avatar_parts.h"
#include "first_person.h"
#include "exercise_props.h"
#include "glass_on_screen.h"
#include "renderer_avatar.h"
#include "vk_builders.h"

namespace fa::render {
namespace {

// The room, mirror and devices are about a thousand vertices; step 2's clouds add 24 a point
// and about 3000 a sphere (scene_geometry.h): room for some 2500 captured points.
constexpr VkDeviceSize kSceneVertexCapacity = 65536;
constexpr size_t kDotVertices = 24;  // appendCapturedDot's octahedron
// Vertices name their joints in 16 bits (AvatarVertex::joints).
constexpr size_t kMaxJointIndex = 65536;
const glm::vec4 kNoClip(0.0f, 0.0f, 0.0f, 1.0f);  // dot with (p, 1) is 1: nothing is clipped
const std::vector<glm::vec4> kNoBounds;  // no avatar: nothing comes near the camera
// The avatar's coarser meshes (avatar_coarse.h), in cubes of these sizes, the full mesh first
// (0): each view draws the coarsest whose cube spans at most kCoarseCellPixels on screen where
// the avatar comes nearest the camera, so what the coarse meshes change is the outline, by a
// pixel or two (render_test's ...CoarseAvatar... test). The desktop window's 259-pixel top-view
// screen (2.8 m of floor: 2.3 pixels a 2.5 cm cube) draws the 2.5 cm mesh, SA_male's 26 000
// triangles as 7 461; the reflection in its 1280x720 mirror view (3.4 pixels a 1.25 cm cube
// where the reflection is nearest) the 1.25 cm one, 19 558 triangles, which changes 490 of the
// frame's 921 600 pixels by more than 6 levels, all on the reflection's outline; the avatar seen
// directly from the eyes, too near for either, the full mesh.
constexpr float kAvatarCellMetres[] = {0.0f, 0.0125f, 0.025f};
constexpr float kCoarseCellPixels = 4.0f;

// The fraction of the picture's height a metre spans where the avatar comes nearest the camera
// whose clip space viewProjection gives (perspective: at the smallest depth of a joint's
// vertices; orthographic: anywhere); 0 when the avatar reaches the eye (the full mesh). Each
// joint's vertices lie within its sphere (AvatarOnGpu::jointBounds) in the rest pose, which the
// palette moves there; a vertex bent between two joints lies near both, a bound good enough to
// choose a level of detail by.
float avatarScreenScale(const glm::dmat4& viewProjection, const Camera& camera, const std::vector<glm::mat4>& palette,
                        const std::vector<glm::vec4>& jointBounds) {
    const double focal = std::abs(camera.projection[1][1]) / 2.0;  // picture heights a metre at depth 1
    if (camera.orthographic) return float(focal);
    double nearest = 1e30;
    for (size_t j = 0; j < jointBounds.size() && j < palette.size(); ++j) {
        const glm::vec4& b = jointBounds[j];
        if (b.w < 0) continue;  // no vertex follows this joint
        const glm::dmat4 m(palette[j]);
        const double stretch = std::max({glm::length(Vec3(m[0])), glm::length(Vec3(m[1])), glm::length(Vec3(m[2]))});
        const double depth = (viewProjection * (m * glm::dvec4(Vec3(b), 1.0))).w;
        nearest = std::min(nearest, depth - stretch * b.w);
    }
    return nearest > 0.05 && nearest < 1e29 ? float(focal / nearest) : 0.0f;
}

}  // namespace

Built<std::unique_ptr<Renderer>> Renderer::build(const GpuContext& context, uint32_t width, uint32_t height) {
    return make(context, width, height, Pipelines::Make::Now);
}

Built<std::unique_ptr<Renderer>> Renderer::buildView(const GpuContext& context) {
    return make(context, 1, 1, Pipelines::Make::OnFirstUse);
}

Built<std::unique_ptr<Renderer>> Renderer::make(const GpuContext& context, uint32_t width, uint32_t height,
                                                Pipelines::Make pipelines) {
    using Result = Built<std::unique_ptr<Renderer>>;
    if (width == 0 || height == 0 || width > 8192 || height > 8192)
        return Result::fail("picture size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is not 1 to 8192 pixels a side");
    std::unique_ptr<Renderer> r(new Renderer(context));
    try {
        r->arena_ = std::make_unique<GpuArena>(context);
        r->target_ = std::make_unique<OffscreenTarget>(context, *r->arena_, width, height);
        r->pipelines_ =
            std::make_unique<Pipelines>(context, r->target_->renderPass(), context.pictureSamples(), pipelines);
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
    context_.waitIdle();
    if (descriptorPool_) vkDestroyDescriptorPool(d, descriptorPool_, nullptr);
    if (palette_.buffer) destroyBuffer(context_, palette_);
    destroyBuffer(context_, sceneVertices_);
    paletteArena_.reset();
    avatar_.reset();  // the last of its renderers frees it
    pipelines_.reset();
    target_.reset();
    arena_.reset();  // the memory last, once nothing is bound to it
}

size_t Renderer::maxAvatarJoints() const {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(context_.physicalDevice(), &properties);
    return std::min(kMaxJointIndex, size_t(properties.limits.maxStorageBufferRange) / sizeof(glm::mat4));
}


// Each primitive's material as a draw (colour, alpha, sides, texture), in the primitives' order;
// out_bindings: each image with each sampler it is seen through.
std::vector<Renderer::AvatarDraw> Renderer::materialDraws(const Avatar& avatar,
                                                          std::vector<TextureBinding>& out_bindings) {
    std::vector<TextureBinding>& bindings = out_bindings;
    std::vector<AvatarDraw> draws;
    for (const AvatarPrimitive& p : avatar.primitives) {
        if (p.indices.empty()) continue;
        AvatarDraw d;  // placed in the buffers at each level (avatarMesh)
        if (p.material >= 0 && p.material < static_cast<int>(avatar.materials.size())) {
            const AvatarMaterial& m = avatar.materials[p.material];
            d.colour = m.baseColor;
            d.look.doubleSided = m.doubleSided;
            d.look.alpha = m.alphaMode;
            d.material = glm::vec4(m.alphaCutoff, m.unlit ? 1.0f : 0.0f, 0.0f, 0.0f);
            if (m.baseColorTexture >= 0 && m.baseColorTexture < static_cast<int>(avatar.textures.size())) {
                const TextureBinding b{m.baseColorTexture, m.baseColorSampler};
                auto at = std::find(bindings.begin(), bindings.end(), b);
                d.texture = static_cast<int>(at - bindings.begin());
                if (at == bindings.end()) bindings.push_back(b);
            }
            // A surface its alpha hides everywhere (no texture to change it) is not drawn.
            d.hidden = d.texture < 0 && ((m.alphaMode == AlphaMode::Mask && m.baseColor.a < m.alphaCutoff) ||
                                         (m.alphaMode == AlphaMode::Blend && m.baseColor.a <= 0.0f));
        } else
            d.colour = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
        draws.push_back(d);
    }
    return draws;
}

Renderer::AvatarMesh Renderer::avatarMesh(const Avatar& avatar, const std::vector<AvatarDraw>& draws) {
    AvatarMesh mesh;
    // Each primitive at each level (the coarser copies after all the full ones, in the same
    // buffers), a draw for each of its body parts (avatar_parts.h).
    // Each body part's run split again by the views that show it (first_person.h).
    const std::vector<int> parts = jointParts(avatar.skeleton);
    const std::vector<bool> head = firstPersonHeadJoints(avatar);
    auto append = [&](int level, const AvatarDraw& material, FirstPersonUse use, const std::vector<AvatarVertex>& v,
                      const std::vector<uint32_t>& all) {
        const int32_t offset = static_cast<int32_t>(mesh.vertices.size());
        FirstPersonSplit split = splitForFirstPerson(use, v, all, head);
        for (auto [seen, triangles] : {std::pair{FirstPersonUse::Both, &split.both},
                                       std::pair{FirstPersonUse::ThirdPersonOnly, &split.thirdPersonOnly},
                                       std::pair{FirstPersonUse::FirstPersonOnly, &split.firstPersonOnly}}) {
            const uint32_t first = static_cast<uint32_t>(mesh.indices.size());
            for (AvatarPart& part : splitIntoParts(*triangles, v, parts)) {
                AvatarDraw d = material;
                d.firstIndex = first + part.firstIndex;
                d.indexCount = part.indexCount;
                d.vertexOffset = offset;
                d.part = std::move(part);
                d.seenBy = seen;
                mesh.levels[size_t(level)].push_back(std::move(d));
            }
            mesh.indices.insert(mesh.indices.end(), triangles->begin(), triangles->end());
        }
        mesh.vertices.insert(mesh.vertices.end(), v.begin(), v.end());
    };
    for (int level = 0; level < kAvatarLevels; ++level)
        for (size_t i = 0, d = 0; i < avatar.primitives.size(); ++i) {
            const AvatarPrimitive& p = avatar.primitives[i];
            if (p.indices.empty()) continue;
            if (level == 0) {
                append(level, draws[d++], p.firstPerson, p.vertices, p.indices);
                continue;
            }
            AvatarPrimitive coarse;
            try {
                coarse = coarsePrimitive(p, kAvatarCellMetres[level]);
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument("avatar '" + avatar.name + "': " + e.what());
            }
            append(level, draws[d++], p.firstPerson, coarse.vertices, coarse.indices);
        }
    // Blended surfaces after the opaque and masked ones (recordAvatar draws them after all else
    // opaque in the view), so that what lies behind them is there to blend over; each kind in
    // the file's order. They write no depth, so none hides
    // another, but where two overlap on screen they blend in the file's order, not back to
    // front (no sorting: hair over a face is the usual case, and draws right).
    for (std::vector<AvatarDraw>& level : mesh.levels) {
        level.erase(std::remove_if(level.begin(), level.end(), [](const AvatarDraw& d) { return d.hidden; }),
                    level.end());
        std::stable_partition(level.begin(), level.end(),
                              [](const AvatarDraw& d) { return d.look.alpha != AlphaMode::Blend; });
    }
    return mesh;
}

// What the renderer can draw: a mesh, a skeleton whose palette fits one storage buffer, and
// vertices that name its joints.
void Renderer::checkMesh(const Avatar& avatar, const AvatarMesh& mesh, size_t joints) const {
    if (mesh.vertices.empty() || joints == 0) throw std::invalid_argument("avatar '" + avatar.name + "' has no mesh");
    if (joints > maxAvatarJoints())
        throw std::invalid_argument("avatar '" + avatar.name + "' has " + std::to_string(joints) +
                                    " joints; the renderer draws at most " + std::to_string(maxAvatarJoints()) +
                                    " (one palette matrix a joint, 16-bit joint indices)");
    for (const AvatarVertex& v : mesh.vertices)
        for (int k = 0; k < 4; ++k)
            if (v.weights[k] > 0 && v.joints[k] >= joints)
                throw std::invalid_argument("avatar '" + avatar.name + "': a vertex names joint " +
                                            std::to_string(v.joints[k]) + " of " + std::to_string(joints));
}

void Renderer::recordAvatar(VkCommandBuffer cmd, const Pipelines& pipelines, bool mirrored, bool blended,
                            bool fromTheEyes, const PushConstants& base, float screenScale, VkRect2D area,
                            const std::vector<glm::mat4>& palette) const {
    // The eyes' own view leaves out what is for the third person only; every other view
    // (the reflection too) what is for the first person only.
    const FirstPersonUse unseen = fromTheEyes ? FirstPersonUse::ThirdPersonOnly : FirstPersonUse::FirstPersonOnly;
    // The coarsest mesh whose cube spans at most kCoarseCellPixels where the avatar is nearest.
    int level = 0;
    if (screenScale > 0)
        for (int l = 1; l < kAvatarLevels; ++l)
            if (kAvatarCellMetres[l] * screenScale * float(area.extent.height) <= kCoarseCellPixels) level = l;
    // The blended surfaces (setAvatar put them last) or the others.
    const std::vector<AvatarDraw>& all = avatar_->levels[level];
    const auto firstBlended = std::find_if(all.begin(), all.end(), [](const AvatarDraw& d) {
        return d.look.alpha == AlphaMode::Blend;
    });
    const auto begin = blended ? firstBlended : all.begin(), end = blended ? all.end() : firstBlended;
    if (begin == end) return;
    // The descriptor sets are bound once a pipeline of the layout is: the first draw's.
    AvatarLook look = begin->look;
    look.mirrored = mirrored;
    look.textured = begin->texture >= 0;
    VkPipeline bound = pipelines.avatar(look);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 0, 1, &paletteSet_, 0, nullptr);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &avatar_->vertices.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, avatar_->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (auto at = begin; at != end; ++at) {
        const AvatarDraw& d = *at;
        if (d.seenBy == unseen) continue;
        if (cullParts_ && !partMayBeSeen(d.part, palette, base.viewProjection)) continue;
        // A material without a texture is drawn without sampling the white fallback (the
        // picture is the same, lavapipe's fragments cheaper).
        look = d.look;
        look.mirrored = mirrored;
        look.textured = d.texture >= 0;
        const VkPipeline pipeline = pipelines.avatar(look);
        if (pipeline != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = pipeline);
        const VkDescriptorSet texture = avatar_->textures->set(d.texture);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 1, 1, &texture, 0, nullptr);
        PushConstants push = base;
        push.colour = d.colour;
        push.material = d.material;
        vkCmdPushConstants(cmd, pipelines.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
    }
}

Renderer::Prepared Renderer::prepare(const RenderScene& scene, const Camera& camera) {
    Prepared p;
    p.avatar = !scene.palette.empty();
    if (p.avatar && scene.palette.size() != avatarJointCount())
        throw std::invalid_argument("scene palette has " + std::to_string(scene.palette.size()) +
                                    " joints, the avatar " + std::to_string(avatarJointCount()));
    size_t points = 0;
    for (const CapturedPoints& c : scene.capturedPoints) points += c.points.size();
    auto overCapacity = [&](size_t vertices) {
        return std::invalid_argument("the scene is " + std::to_string(vertices) + " vertices or more (" +
                                     std::to_string(points) + " captured points, " +
                                     std::to_string(scene.fittedSpheres.size()) + " spheres), over the renderer's " +
                                     std::to_string(kSceneVertexCapacity));
    };
    // Refused before building anything: the dots alone would not fit.
    if (points > kSceneVertexCapacity / kDotVertices) throw overCapacity(points * kDotVertices);
    std::vector<SceneVertex> v;
    if (scene.mirror) v = mirrorGlass(*scene.mirror);
    p.roomBegin = static_cast<uint32_t>(v.size());
    appendRoom(v, scene.room);
    if (scene.mirror) appendMirrorBody(v, *scene.mirror);
    // Step 2's dots and sphere centres (opaque, drawn with the room), the headset's apart.
    auto appendMarks = [&](bool withHeadset) {
        for (const CapturedPoints& c : scene.capturedPoints)
            if (c.withHeadset == withHeadset)
                for (const Vec3& point : c.points) appendCapturedDot(v, point, c.colour);
        for (const FittedSphere& s : scene.fittedSpheres)
            if (s.withHeadset == withHeadset) appendSphereCentre(v, s);
    };
    for (const FittedSphere& s : scene.fittedSpheres)
        if (!(s.radius > 0) || !std::isfinite(s.radius) || !std::isfinite(glm::length(s.centre)))
            throw std::invalid_argument("a fitted sphere of radius " + std::to_string(s.radius) +
                                        " (a sphere needs a finite centre and a radius over 0)");
    appendMarks(false);
    // The exercises' props: opaque, drawn with the room (and so in the mirror and the top view).
    if (scene.spheres.size() + scene.rings.size() > kSceneVertexCapacity / kPropVertices)
        throw overCapacity((scene.spheres.size() + scene.rings.size()) * kPropVertices);
    for (const ColouredSphere& s : scene.spheres) appendColouredSphere(v, s);
    for (const Ring& r : scene.rings) appendRing(v, r);
    p.devicesBegin = static_cast<uint32_t>(v.size());
    for (const DeviceModel& d : scene.devices)
        if (d.role != BodyPart::Head) appendDevice(v, d);
    p.hmdBegin = static_cast<uint32_t>(v.size());
    for (const DeviceModel& d : scene.devices)
        if (d.role == BodyPart::Head) appendDevice(v, d);
    p.end = static_cast<uint32_t>(v.size());
    appendMarks(true);
    p.headsetMarksEnd = p.shellsBegin = static_cast<uint32_t>(v.size());
    for (const FittedSphere& s : scene.fittedSpheres)
        if (!s.withHeadset) appendSphereShell(v, s);
    p.headsetShellsBegin = static_cast<uint32_t>(v.size());
    for (const FittedSphere& s : scene.fittedSpheres)
        if (s.withHeadset) appendSphereShell(v, s);
    p.shellsEnd = static_cast<uint32_t>(v.size());
    if (v.size() > kSceneVertexCapacity) throw overCapacity(v.size());
    std::memcpy(sceneVertices_.memory.mapped, v.data(), v.size() * sizeof(SceneVertex));
    if (p.avatar) std::memcpy(palette_.memory.mapped, scene.palette.data(), scene.palette.size() * sizeof(glm::mat4));
    p.palette = scene.palette;

    p.mirror = scene.mirror.has_value();
    p.hideHmd = scene.hideHmd;
    p.devicesOnTop = scene.devicesOnTop;
    aim(p, scene, camera);
    return p;
}

void Renderer::record(VkCommandBuffer cmd, const Pipelines& pipelines, const Prepared& p, VkExtent2D extent,
                      const SceneExtras* extras) const {
    recordArea(cmd, pipelines, p, VkRect2D{{0, 0}, extent}, extras);
}

void Renderer::recordArea(VkCommandBuffer cmd, const Pipelines& pipelines, const Prepared& p, VkRect2D area,
                          const SceneExtras* extras) const {
    const VkViewport viewport{float(area.offset.x), float(area.offset.y), float(area.extent.width),
                              float(area.extent.height), 0.0f, 1.0f};
    const VkRect2D scissor = area;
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
    // An upright rectangle inside the glass's outline (glassInsideOnScreen), whole pixels, two in
    // from its edges; empty where there is none.
    const int32_t ix0 = area.offset.x + int32_t(std::ceil(p.glassInside.x * float(area.extent.width))) + 2;
    const int32_t iy0 = area.offset.y + int32_t(std::ceil(p.glassInside.y * float(area.extent.height))) + 2;
    const int32_t ix1 = area.offset.x + int32_t(std::floor(p.glassInside.z * float(area.extent.width))) - 2;
    const int32_t iy1 = area.offset.y + int32_t(std::floor(p.glassInside.w * float(area.extent.height))) - 2;
    const bool inside = p.mirror && ix1 > ix0 && iy1 > iy0;
    const VkRect2D insideRect{{ix0, iy0}, {uint32_t(std::max(0, ix1 - ix0)), uint32_t(std::max(0, iy1 - iy0))}};
    // `draw` scissored to each of the (up to four) bands of `whole` around the inside rectangle.
    auto aroundInside = [&](const VkRect2D& whole, const std::function<void()>& draw) {
        const int32_t x0 = whole.offset.x, y0 = whole.offset.y;
        const int32_t x1 = x0 + int32_t(whole.extent.width), y1 = y0 + int32_t(whole.extent.height);
        const int32_t bands[4][4] = {{x0, y0, x1, std::min(y1, iy0)},   // above it,
                                     {x0, std::max(y0, iy1), x1, y1},   // below it,
                                     {x0, std::max(y0, iy0), std::min(x1, ix0), std::min(y1, iy1)},  // left and
                                     {std::max(x0, ix1), std::max(y0, iy0), x1, std::min(y1, iy1)}};  // right
        for (const auto& b : bands) {
            if (b[2] <= b[0] || b[3] <= b[1]) continue;
            const VkRect2D part{{b[0], b[1]}, {uint32_t(b[2] - b[0]), uint32_t(b[3] - b[1])}};
            vkCmdSetScissor(cmd, 0, 1, &part);
            draw();
        }
    };
    // The mirror's steps (renderer.h), scissored to the glass's rectangle on screen (a pixel
    // wider each way than its projection, whole pixels).
    if (p.mirror) {
        const float w = float(area.extent.width), h = float(area.extent.height);
        const int32_t x0 = int32_t(std::max(0.0f, std::floor(p.glassOnScreen.x * w) - 1.0f));
        const int32_t y0 = int32_t(std::max(0.0f, std::floor(p.glassOnScreen.y * h) - 1.0f));
        const int32_t x1 = int32_t(std::min(w, std::ceil(p.glassOnScreen.z * w) + 1.0f));
        const int32_t y1 = int32_t(std::min(h, std::ceil(p.glassOnScreen.w * h) + 1.0f));
        if (x1 > x0 && y1 > y0) {
            const VkRect2D glass{{area.offset.x + x0, area.offset.y + y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
            if (inside) {
                // 1, inside the glass's outline a clear of the stencil to 1 (as the mask would
                // leave it: nothing is drawn in this area before it), the glass's mask around it.
                VkClearAttachment mark{};
                mark.aspectMask = VK_IMAGE_ASPECT_STENCIL_BIT;
                mark.clearValue.depthStencil = {1.0f, 1};
                const VkClearRect rect{insideRect, 0, 1};
                vkCmdClearAttachments(cmd, 1, &mark, 1, &rect);
                aroundInside(glass, [&] { drawRange(Pass::MirrorMask, p.direct, 0, p.roomBegin); });
            }
            vkCmdSetScissor(cmd, 0, 1, &glass);
            if (!inside) drawRange(Pass::MirrorMask, p.direct, 0, p.roomBegin);                 // 1
            drawRange(Pass::SceneMirrored, p.mirrored, p.roomBegin, p.headsetMarksEnd);         // 2, the HMD too
            if (p.avatar) recordAvatar(cmd, pipelines, true, false, false, p.mirrored, p.mirroredAvatarScale, area, p.palette);
            if (extras && extras->reflected) extras->reflected(cmd);
            // The avatar's blended surfaces after everything opaque, the shells last.
            if (p.avatar) recordAvatar(cmd, pipelines, true, true, false, p.mirrored, p.mirroredAvatarScale, area, p.palette);
            drawRange(Pass::TranslucentMirrored, p.mirrored, p.shellsBegin, p.shellsEnd);       //   shells last
            drawRange(Pass::MirrorGlass, p.direct, 0, p.roomBegin);                             // 3
            vkCmdSetScissor(cmd, 0, 1, &scissor);
        }
    }
    // 4, the room: inside the glass's outline only its part on the user's side of the glass's
    // plane, the mirror's frame and the floor before it; around it, all of it.
    if (inside) {
        aroundInside(area, [&] { drawRange(Pass::Scene, p.direct, p.roomBegin, p.devicesBegin); });
        PushConstants userSide = p.direct;
        userSide.clipPlane = p.mirrored.clipPlane;
        vkCmdSetScissor(cmd, 0, 1, &insideRect);
        drawRange(Pass::Scene, userSide, p.roomBegin, p.devicesBegin);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
    } else {
        drawRange(Pass::Scene, p.direct, p.roomBegin, p.devicesBegin);
    }
    if (p.avatar) recordAvatar(cmd, pipelines, false, false, p.hideHmd, p.direct, p.directAvatarScale, area, p.palette);
    if (!p.hideHmd) drawRange(Pass::Scene, p.direct, p.end, p.headsetMarksEnd);
    // Devices as markers on top of everything (the top view) come after the shells, so the
    // shells do not tint them; depth-tested devices come before, since the shells blend over
    // whatever opaque lies behind them.
    auto devices = [&](Pass pass) {
        drawRange(pass, p.direct, p.devicesBegin, p.hmdBegin);
        if (!p.hideHmd) drawRange(pass, p.direct, p.hmdBegin, p.end);
    };
    if (!p.devicesOnTop) devices(Pass::Scene);
    if (extras && extras->direct) extras->direct(cmd);
    if (p.avatar) recordAvatar(cmd, pipelines, false, true, p.hideHmd, p.direct, p.directAvatarScale, area, p.palette);
    drawRange(Pass::Translucent, p.direct, p.shellsBegin, p.hideHmd ? p.headsetShellsBegin : p.shellsEnd);
    if (p.devicesOnTop) devices(Pass::SceneOnTop);
}

RgbaImage Renderer::render(const RenderScene& scene, const Camera& camera, const SceneExtras* extras) {
    const Prepared prepared = prepare(scene, camera);
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        beginScenePass(cmd, target_->renderPass(), target_->framebuffer(), {target_->width(), target_->height()},
                       kBackground);
        record(cmd, *pipelines_, prepared, {target_->width(), target_->height()}, extras);
        vkCmdEndRenderPass(cmd);
        target_->recordReadback(cmd);
    });
    return target_->read();
}

Renderer::Prepared Renderer::aimed(Prepared p, const RenderScene& scene, const Camera& camera) const {
    aim(p, scene, camera);
    return p;
}

void Renderer::aim(Prepared& p, const RenderScene& scene, const Camera& camera) const {
    p.direct = {glm::mat4(camera.viewProjection()), kNoClip, glm::vec4(1.0f)};
    p.mirrored = p.direct;
    p.directAvatarScale = avatarScreenScale(camera.viewProjection(), camera, scene.palette, avatar_ ? avatar_->jointBounds : kNoBounds);
    if (scene.mirror) {
        const glm::dmat4 reflected = reflectedCamera(camera, *scene.mirror).viewProjection();
        p.mirroredAvatarScale = avatarScreenScale(reflected, camera, scene.palette, avatar_ ? avatar_->jointBounds : kNoBounds);
        p.mirrored.viewProjection = glm::mat4(reflected);
        p.mirrored.clipPlane = glm::vec4(mirrorPlane(*scene.mirror));
        p.glassOnScreen = glassOnScreen(camera, *scene.mirror);
        if (mirrorShortcuts_) p.glassInside = glassInsideOnScreen(camera, *scene.mirror);
    }
}

void Renderer::drawInto(VkCommandBuffer cmd, const ImageTarget& target, VkFramebuffer framebuffer,
                        const Pipelines& pipelines, const Prepared& prepared, const SceneExtras* extras) const {
    beginScenePass(cmd, target.renderPass(), framebuffer, {target.width(), target.height()}, kBackground);
    record(cmd, pipelines, prepared, {target.width(), target.height()}, extras);
    vkCmdEndRenderPass(cmd);
}

}  // namespace fa::render
