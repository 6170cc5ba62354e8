#pragma once
// Draws a RenderScene from a Camera into the offscreen target and reads the picture back.
//
// The mirror (a planar reflection, drawn in one render pass with the stencil):
//  1. the glass is drawn into the stencil only, marking the pixels where the mirror is seen
//     (inside an upright rectangle within its outline, Prepared::glassInside, the stencil is
//     cleared to the mark instead, and the glass drawn only around it);
//  2. the whole scene (room, devices, avatar) is drawn again inside those pixels, through the
//     reflection about the glass's plane (camera.h), with front faces wound the other way (a
//     reflection turns every triangle over) and clipped to the user's side of the plane, so
//     nothing behind the mirror comes out of it;
//  3. the glass is drawn over it, a faint tint that also writes the glass's depth;
//  4. the scene itself is drawn, so whatever stands between the eye and the mirror covers it;
//     inside the glass's outline the room is clipped to the user's side of the plane, since
//     the glass's depth hides the rest (Prepared::glassInside).
// Steps 1 to 3 are scissored to the glass's bounding rectangle on screen (Prepared::glassOnScreen):
// the reflection shows nowhere else, and lavapipe then rasterises none of it elsewhere.
// What the user sees is then what a real mirror shows: their left hand on the left.
// Step 2's fitted spheres (scene.h) are translucent: in each of steps 2 and 4 their shells are
// blended last, over everything opaque (the top view's device markers excepted, which stay on
// top of everything).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "avatar.h"
#include "avatar_parts.h"
#include "avatar_textures.h"
#include "camera.h"
#include "gpu_context.h"
#include "gpu_memory.h"
#include "pipelines.h"
#include "render_target.h"
#include "scene.h"
#include "scene_geometry.h"

namespace fa::render {

// A clear colour close to the walls', for the sliver of sky a wide view might show.
constexpr VkClearColorValue kBackground = {{0.55f, 0.60f, 0.68f, 1.0f}};
// Behind a panel drawn over another view (the window's top-view screen): darker, so it reads
// as a screen standing apart from the room.
constexpr VkClearColorValue kPanelColour = {{0.12f, 0.13f, 0.16f, 1.0f}};

// Draws of another part's, with pipelines it made for the same render pass, recorded among the
// scene's (the headset's panel, scene_panel.h) under the renderer's viewport and scissor:
// `reflected` inside the mirror's step 2 (the glass marked in the stencil, the reflected avatar
// drawn, the glass's tint not yet), `direct` after step 4's opaque draws (the translucent shells
// blend over it after). Either may be empty. The renderer binds its own pipeline, buffers and push
// constants again after each.
struct SceneExtras {
    std::function<void(VkCommandBuffer)> reflected, direct;
};

class Renderer {
public:
    // Pictures of width x height pixels. Fails with the reason (a GpuError's text).
    static Built<std::unique_ptr<Renderer>> build(const GpuContext& context, uint32_t width, uint32_t height);
    // A view that draws only into other targets (record, recordArea, drawInto, with their
    // pipelines: the window's mirror and top view, the spectator's): its own picture is a pixel
    // and its own pipelines are made only if render() is ever called, so none is compiled in vain.
    static Built<std::unique_ptr<Renderer>> buildView(const GpuContext& context);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // The avatar whose mesh scenes' palettes skin, in its materials' base colours times their
    // base-colour textures (avatar_textures.h; a material without one draws in its colour).
    // Throws GpuError; std::invalid_argument, the renderer keeping the avatar it had (drawn as
    // before), for an avatar it cannot draw: no mesh, a vertex naming a joint it does not have,
    // more joints than maxAvatarJoints(), a texture the device cannot hold. The last avatar's
    // memory is freed once no renderer draws it (its own arena, gpu_memory.h).
    void setAvatar(const Avatar& avatar);
    // The avatar `other` (a renderer on the same GpuContext) draws, drawn from the same mesh and
    // textures on the GPU, uploaded once for every view of a device (the window's mirror and top
    // view, the spectator's): only the palette, which each view writes for its picture, is this
    // renderer's own. std::invalid_argument where `other` has no avatar or another context.
    void shareAvatar(const Renderer& other);
    size_t avatarJointCount() const;
    // The most joints an avatar may have here: the palette is one storage buffer of a float
    // mat4 per joint, so this device's maxStorageBufferRange / 64 bytes, and at most 65536,
    // since vertices name their joints in 16 bits (AvatarVertex::joints, glTF's JOINTS_0).
    size_t maxAvatarJoints() const;

    // Throws GpuError; std::invalid_argument when the scene's palette does not match the
    // avatar (a bug in the caller, not bad input).
    // extras: made for renderPass() with the context's pictureSamples().
    RgbaImage render(const RenderScene& scene, const Camera& camera, const SceneExtras* extras = nullptr);
    VkRenderPass renderPass() const { return target_->renderPass(); }

    // For another target (window_target.h): the scene's buffers written and its draws
    // recorded into a render pass already begun on `cmd`, with pipelines made for that pass.
    // The previous picture's commands must have completed (the buffers are rewritten).
    struct Prepared;
    Prepared prepare(const RenderScene& scene, const Camera& camera);
    void record(VkCommandBuffer cmd, const Pipelines& pipelines, const Prepared& prepared, VkExtent2D extent,
                const SceneExtras* extras = nullptr) const;
    // The same into one rectangle of the target (the window's top-view panel); what was drawn
    // there before must have been cleared by the caller.
    void recordArea(VkCommandBuffer cmd, const Pipelines& pipelines, const Prepared& prepared, VkRect2D area,
                    const SceneExtras* extras = nullptr) const;

    // The same prepared scene seen from another camera (the other eye): only the cameras'
    // push constants change; the buffers prepare() wrote are shared.
    Prepared aimed(Prepared prepared, const RenderScene& scene, const Camera& camera) const;
    // Into an image someone else owns (ImageTarget: the headset's swapchain images): the render
    // pass begun with the background and cleared depth, the prepared scene recorded, the pass
    // ended. `pipelines` made for the target's render pass with one sample.
    void drawInto(VkCommandBuffer cmd, const ImageTarget& target, VkFramebuffer framebuffer,
                  const Pipelines& pipelines, const Prepared& prepared, const SceneExtras* extras = nullptr) const;

    uint32_t width() const { return target_->width(); }
    uint32_t height() const { return target_->height(); }
    const GpuArena& arena() const { return *arena_; }
    // The current avatar's memory blocks, its mesh's and textures' and this renderer's palette
    // (none before setAvatar): the last avatar's are freed.
    size_t avatarMemoryBlocks() const;
    // Whether two renderers draw the same avatar's mesh and textures (shareAvatar).
    bool sharesAvatarWith(const Renderer& other) const { return avatar_ && avatar_ == other.avatar_; }
    // Whether each view leaves out the avatar's body parts it cannot see (avatar_parts.h); on
    // unless a test turns it off to compare the pictures.
    void setPartCulling(bool on) { cullParts_ = on; }
    // Likewise the mirror's shortcuts inside the glass's outline (Prepared::glassInside).
    void setMirrorShortcuts(bool on) { mirrorShortcuts_ = on; }
    // The mip levels an avatar's texture of that size is made with (avatar_textures.h).
    uint32_t avatarTextureMipLevels(uint32_t width, uint32_t height) const {
        return AvatarTextures::mipLevelsOn(context_, width, height);
    }

    struct Prepared {
        bool mirror = false, avatar = false, hideHmd = false, devicesOnTop = false;
        // Ranges of the scene's vertex buffer: the glass; the room, the mirror's body and step
        // 2's dots and centres but the headset's; the devices but the HMD; the HMD; the
        // headset's dots and centre; the fitted spheres' shells, the headset's last.
        uint32_t roomBegin = 0, devicesBegin = 0, hmdBegin = 0, end = 0;
        uint32_t headsetMarksEnd = 0, shellsBegin = 0, headsetShellsBegin = 0, shellsEnd = 0;
        PushConstants direct{}, mirrored{};
        // The glass's bounding rectangle in the picture, fractions of its width and height
        // from the top-left (x0, y0, x1, y1): the mirror's steps are scissored to it.
        glm::vec4 glassOnScreen{0.0f, 0.0f, 1.0f, 1.0f};
        // An upright rectangle inside the glass's outline, the same way (empty where none is
        // sure): step 4 draws the room there clipped to the user's side of the glass's plane.
        glm::vec4 glassInside{0.0f};
        // The fraction of the picture's height a metre spans where the avatar comes nearest the
        // camera, seen directly and in the mirror: recordArea draws the coarsest of the avatar's
        // meshes (avatar_coarse.h) whose cube spans at most 4 pixels there; 0 draws the full mesh.
        float directAvatarScale = 0.0f, mirroredAvatarScale = 0.0f;
        // The avatar's pose: which of its parts each view may see (avatar_parts.h).
        std::vector<glm::mat4> palette;
    };

private:
    struct AvatarDraw {
        uint32_t firstIndex = 0, indexCount = 0;
        int32_t vertexOffset = 0;
        glm::vec4 colour{1.0f};
        glm::vec4 material{0.5f, 0.0f, 0.0f, 0.0f};  // PushConstants::material
        int texture = -1;  // a TextureBinding of AvatarTextures, -1: none (the colour alone)
        AvatarLook look;   // its alpha mode and sides; recordAvatar fills in the rest
        bool hidden = false;  // its alpha hides it everywhere: not drawn
        AvatarPart part;      // the body part's bound; its index range is firstIndex's
        FirstPersonUse seenBy = FirstPersonUse::Both;  // Both, or the one view that shows it (first_person.h)
    };
    explicit Renderer(const GpuContext& context) : context_(context) {}
    static Built<std::unique_ptr<Renderer>> make(const GpuContext& context, uint32_t width, uint32_t height,
                                                 Pipelines::Make pipelines);
    // The avatar's draws: the full mesh's first, then avatar_coarse.h's (renderer.cpp's
    // kAvatarCellMetres), the same materials.
    static constexpr int kAvatarLevels = 3;
    // What setAvatar uploads, shared by the renderers that draw it (renderer_avatar.cpp).
    struct AvatarOnGpu;
    // setAvatar's steps before the upload (renderer.cpp).
    struct AvatarMesh;
    static std::vector<AvatarDraw> materialDraws(const Avatar& avatar, std::vector<TextureBinding>& out_bindings);
    static AvatarMesh avatarMesh(const Avatar& avatar, const std::vector<AvatarDraw>& draws);
    void checkMesh(const Avatar& avatar, const AvatarMesh& mesh, size_t joints) const;
    // This renderer's palette for `joints` joints, in place of the last one's.
    void makePalette(size_t joints);
    // The avatar's blended surfaces (drawn after everything opaque in the view) or the others;
    // fromTheEyes: the direct view of a camera at the eyes (the scene's hideHmd).
    void recordAvatar(VkCommandBuffer cmd, const Pipelines& pipelines, bool mirrored, bool blended, bool fromTheEyes,
                      const PushConstants& push, float screenScale, VkRect2D area,
                      const std::vector<glm::mat4>& palette) const;
    // The cameras' push constants, the glass's rectangle and the avatar's scales for `camera`.
    void aim(Prepared& prepared, const RenderScene& scene, const Camera& camera) const;

    bool cullParts_ = true, mirrorShortcuts_ = true;
    const GpuContext& context_;
    std::unique_ptr<GpuArena> arena_;
    std::unique_ptr<OffscreenTarget> target_;
    std::unique_ptr<Pipelines> pipelines_;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    VkDescriptorSet paletteSet_ = VK_NULL_HANDLE;
    GpuBuffer sceneVertices_;  // host-visible, rewritten for every picture
    // The avatar's mesh, draws and textures, in an arena of their own, shared with the other
    // views that draw it and freed with the last of them, so that switching avatars (the
    // choosers, the study's conditions) frees the last one's memory.
    std::shared_ptr<const AvatarOnGpu> avatar_;
    // This view's palette, written by prepare(), in an arena of its own, made again with the avatar.
    std::unique_ptr<GpuArena> paletteArena_;
    GpuBuffer palette_;
};

}  // namespace fa::render
