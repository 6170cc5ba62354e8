#include "scene_panel.h"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <array>
#include <cstdint>

#include "panel_imgui.h"
#include "vk_builders.h"
#include "vk_check.h"

// SPIR-V made from shaders/panel.{vert,frag} at build time (engine/render/CMakeLists.txt).
#include "shaders/panel_frag.h"
#include "shaders/panel_vert.h"

namespace fa::render {
namespace {

// The panel's own board colour behind ImGui's windows, sRGB-encoded as ImGui's are.
constexpr VkClearColorValue kBoard = {{0.07f, 0.08f, 0.10f, 1.0f}};
// A pointing ray's ribbon: wide enough to see at arm's length, thin enough to aim by.
constexpr double kRayWidthMetres = 0.004;

struct QuadPush {
    glm::mat4 viewProjection;
    glm::vec4 corner, across, down, colour;
};
static_assert(sizeof(QuadPush) == 128, "panel.vert's push block; 128 bytes is every device's minimum");

// ImGui's backend reports its VkResults here; a failure is kept and thrown after the call.
VkResult gUiResult = VK_SUCCESS;
void onUiResult(VkResult r) {
    if (r != VK_SUCCESS) gUiResult = r;
}
void checkUi(const char* origin) {
    const VkResult r = gUiResult;
    gUiResult = VK_SUCCESS;
    vkCheck(r, origin);
}

// The picture's pass: cleared to the board, left ready to sample. The previous frame's
// sampling must be done before it is drawn over (a write after read: execution only).
VkRenderPass makePicturePass(VkDevice device) {
    const VkAttachmentDescription a =
        clearedColourAttachment(VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription sub{};
    sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    sub.colorAttachmentCount = 1;
    sub.pColorAttachments = &ref;
    std::array<VkSubpassDependency, 2> deps{};
    deps[0] = {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
               0, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, 0};
    deps[1] = {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
               VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, 0};
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &a;
    info.subpassCount = 1;
    info.pSubpasses = &sub;
    info.dependencyCount = uint32_t(deps.size());
    info.pDependencies = deps.data();
    VkRenderPass pass = VK_NULL_HANDLE;
    vkCheck(vkCreateRenderPass(device, &info, nullptr, &pass), "vkCreateRenderPass (panel picture)");
    return pass;
}

// The quad's pipeline in `pass`: depth tested and writing depth as any object in the room.
// Reflected: only inside the glass the stencil marks (pipelines.cpp's Stencil::EqualOne); the
// clip distance the push constants give keeps the user's side of the glass's plane.
VkPipeline makeQuadPipeline(VkDevice device, VkPipelineLayout layout, VkRenderPass pass, VkSampleCountFlagBits samples,
                            bool reflected) {
    const VkShaderModule vert = makeShaderModule(device, fa_spv_panel_vert, sizeof(fa_spv_panel_vert), "panel.vert");
    VkShaderModule frag = VK_NULL_HANDLE;
    try {
        frag = makeShaderModule(device, fa_spv_panel_frag, sizeof(fa_spv_panel_frag), "panel.frag");
    } catch (...) {
        vkDestroyShaderModule(device, vert, nullptr);
        throw;
    }
    PipelineState state;
    state.stages[0] = shaderStage(VK_SHADER_STAGE_VERTEX_BIT, vert);
    state.stages[1] = shaderStage(VK_SHADER_STAGE_FRAGMENT_BIT, frag);
    // Both faces: a board is seen from behind too, and a ribbon has no front (so the
    // reflection's turned winding needs nothing either).
    state.cullMode = VK_CULL_MODE_NONE;
    state.samples = samples;
    VkPipelineDepthStencilStateCreateInfo& depth = state.depthStencil;
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    if (reflected) {
        depth.stencilTestEnable = VK_TRUE;
        VkStencilOpState inside{};
        inside.failOp = inside.passOp = inside.depthFailOp = VK_STENCIL_OP_KEEP;
        inside.compareOp = VK_COMPARE_OP_EQUAL;
        inside.compareMask = 0xff;
        inside.writeMask = 0;
        inside.reference = 1;
        depth.front = depth.back = inside;
    }
    state.blend.colorWriteMask = kAllColourComponents;
    VkPipeline pipeline = VK_NULL_HANDLE;
    try {
        pipeline = makeGraphicsPipeline(device, layout, pass, state, reflected ? "panel, reflected" : "panel");
    } catch (...) {
        vkDestroyShaderModule(device, vert, nullptr);
        vkDestroyShaderModule(device, frag, nullptr);
        throw;
    }
    vkDestroyShaderModule(device, vert, nullptr);
    vkDestroyShaderModule(device, frag, nullptr);
    return pipeline;
}

glm::vec4 point(const Vec3& v, float w) { return glm::vec4(glm::vec3(v), w); }

// FNV-1a over what ImGui would draw: its vertices, indices and draw commands. Two frames with
// the same hash draw the same picture, so the second need not be drawn (a 640x720 picture costs
// lavapipe more than both eyes at the test's view size).
std::uint64_t hashOf(const ImDrawData& data) {
    std::uint64_t h = 1469598103934665603ull;
    auto add = [&h](const void* bytes, size_t n) {
        const auto* b = static_cast<const unsigned char*>(bytes);
        for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList& list = *data.CmdLists[l];
        add(list.VtxBuffer.Data, size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        add(list.IdxBuffer.Data, size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& c : list.CmdBuffer) {
            add(&c.ClipRect, sizeof c.ClipRect);
            add(&c.TextureId, sizeof c.TextureId);
            add(&c.VtxOffset, sizeof c.VtxOffset);
            add(&c.IdxOffset, sizeof c.IdxOffset);
            add(&c.ElemCount, sizeof c.ElemCount);
        }
        add(&l, sizeof l);  // where one list ends
    }
    return h;
}

}  // namespace

PanelPipelines::~PanelPipelines() {
    // A frame still in flight may draw with them (a window's); what the wait returns does not
    // change what is to be done, and a destructor cannot throw it.
    (void)vkDeviceWaitIdle(device_);
    if (direct_) vkDestroyPipeline(device_, direct_, nullptr);
    if (reflected_) vkDestroyPipeline(device_, reflected_, nullptr);
}

Built<std::unique_ptr<ScenePanel>> ScenePanel::build(const GpuContext& context, uint32_t width, uint32_t height) {
    using Result = Built<std::unique_ptr<ScenePanel>>;
    std::unique_ptr<ScenePanel> p(new ScenePanel(context));
    const VkDevice d = context.device();
    try {
        p->width_ = width;
        p->height_ = height;
        p->arena_ = std::make_unique<GpuArena>(context, VkDeviceSize(4) << 20);
        p->picture_ = createImage(context, *p->arena_, width, height, VK_FORMAT_R8G8B8A8_UNORM,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT);
        p->picturePass_ = makePicturePass(d);
        VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fb.renderPass = p->picturePass_;
        fb.attachmentCount = 1;
        fb.pAttachments = &p->picture_.view;
        fb.width = width;
        fb.height = height;
        fb.layers = 1;
        vkCheck(vkCreateFramebuffer(d, &fb, nullptr, &p->pictureFramebuffer_), "vkCreateFramebuffer (panel)");

        VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        s.magFilter = VK_FILTER_LINEAR;
        s.minFilter = VK_FILTER_LINEAR;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        s.maxLod = 0.0f;
        vkCheck(vkCreateSampler(d, &s, nullptr, &p->sampler_), "vkCreateSampler (panel)");
        // ImGui's font set and the picture's own.
        p->pool_ = makeSamplerPool(d, 4, "panel");
        VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                             nullptr};
        VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        setInfo.bindingCount = 1;
        setInfo.pBindings = &binding;
        vkCheck(vkCreateDescriptorSetLayout(d, &setInfo, nullptr, &p->setLayout_), "vkCreateDescriptorSetLayout (panel)");
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = p->pool_;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &p->setLayout_;
        vkCheck(vkAllocateDescriptorSets(d, &alloc, &p->pictureSet_), "vkAllocateDescriptorSets (panel)");
        writeSamplerDescriptor(d, p->pictureSet_,
                               {p->sampler_, p->picture_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(QuadPush)};
        VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layout.setLayoutCount = 1;
        layout.pSetLayouts = &p->setLayout_;
        layout.pushConstantRangeCount = 1;
        layout.pPushConstantRanges = &push;
        vkCheck(vkCreatePipelineLayout(d, &layout, nullptr, &p->layout_), "vkCreatePipelineLayout (panel)");

        // ImGui: a context of the panel's own, so a window's ImGui (if any) is left alone.
        ImGuiContext* before = ImGui::GetCurrentContext();
        p->ui_ = createPanelContext(int(width), int(height));
        ImGui::SetCurrentContext(p->ui_);
        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = context.instance();
        info.PhysicalDevice = context.physicalDevice();
        info.Device = d;
        info.QueueFamily = context.queueFamily();
        info.Queue = context.queue();
        info.DescriptorPool = p->pool_;
        info.Subpass = 0;
        // The picture is drawn and waited for every frame: the backend's per-frame buffers
        // need no more than its minimum.
        info.MinImageCount = 2;
        info.ImageCount = 2;
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.CheckVkResultFn = onUiResult;
        const bool initialised = ImGui_ImplVulkan_Init(&info, p->picturePass_);
        p->backend_ = initialised;
        if (initialised) {
            context.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
            ImGui_ImplVulkan_DestroyFontUploadObjects();
        }
        ImGui::SetCurrentContext(before);
        if (!initialised) throw GpuError("ImGui_ImplVulkan_Init failed for the headset panel");
        checkUi("ImGui_ImplVulkan_CreateFontsTexture (panel)");
    } catch (const GpuError& e) {
        return Result::fail(e.what());
    }
    return Result::ok(std::move(p));
}

ScenePanel::~ScenePanel() { destroy(); }

void ScenePanel::destroy() {
    const VkDevice d = context_.device();
    context_.waitIdle();
    if (ui_) {
        ImGuiContext* before = ImGui::GetCurrentContext();
        ImGui::SetCurrentContext(ui_);
        if (frameOpen_) ImGui::EndFrame();
        if (backend_) ImGui_ImplVulkan_Shutdown();
        ImGui::DestroyContext(ui_);
        ImGui::SetCurrentContext(before == ui_ ? nullptr : before);
        ui_ = nullptr;
    }
    if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
    if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
    if (pool_) vkDestroyDescriptorPool(d, pool_, nullptr);
    if (sampler_) vkDestroySampler(d, sampler_, nullptr);
    if (pictureFramebuffer_) vkDestroyFramebuffer(d, pictureFramebuffer_, nullptr);
    if (picturePass_) vkDestroyRenderPass(d, picturePass_, nullptr);
    if (picture_.image) destroyImage(context_, picture_);
    arena_.reset();
}

void ScenePanel::beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt) {
    previous_ = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(ui_);
    feedPanelInput(int(width_), int(height_), mouse, mouseDown, dt);
    ImGui_ImplVulkan_NewFrame();
    ImGui::NewFrame();
    frameOpen_ = true;
}

void ScenePanel::endUi() {
    ImGui::Render();
    frameOpen_ = false;
    const std::uint64_t h = hashOf(*ImGui::GetDrawData());
    frameEnded_ = !pictureDrawn_ || h != drawnHash_;
    pendingHash_ = h;
    ImGui::SetCurrentContext(previous_);
}

void ScenePanel::recordPicture(VkCommandBuffer cmd) {
    if (!frameEnded_) return;
    ImGuiContext* before = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(ui_);
    VkClearValue clear{};
    clear.color = kBoard;
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = picturePass_;
    begin.framebuffer = pictureFramebuffer_;
    begin.renderArea = {{0, 0}, {width_, height_}};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    if (ImDrawData* data = ImGui::GetDrawData()) ImGui_ImplVulkan_RenderDrawData(data, cmd);
    vkCmdEndRenderPass(cmd);
    ImGui::SetCurrentContext(before);
    checkUi("ImGui_ImplVulkan_RenderDrawData (panel)");
    frameEnded_ = false;
    pictureDrawn_ = true;
    drawnHash_ = pendingHash_;
    ++picturesDrawn_;
}

std::unique_ptr<PanelPipelines> ScenePanel::pipelinesFor(VkRenderPass renderPass, VkSampleCountFlagBits samples) const {
    const VkDevice d = context_.device();
    std::unique_ptr<PanelPipelines> p(new PanelPipelines(d));
    p->direct_ = makeQuadPipeline(d, layout_, renderPass, samples, false);
    p->reflected_ = makeQuadPipeline(d, layout_, renderPass, samples, true);
    return p;
}

SceneExtras ScenePanel::extras(const PanelPipelines& pipelines, const RenderScene& scene, const Camera& camera) const {
    if (!scene.panel || !pictureDrawn_) return {};
    const PanelQuad& q = *scene.panel;
    const Vec3 corner = q.centre - 0.5 * q.width * q.right + 0.5 * q.height * q.up;
    const Vec3 across = q.width * q.right, down = -q.height * q.up;
    // The picture's quad with the clip distance at its corner and its change along each edge
    // (the distance is linear over the quad): `plane` as mirrorPlane's, none keeps everything.
    auto quad = [=](const glm::dmat4& viewProjection, const glm::dvec4& plane) {
        QuadPush push{};
        push.viewProjection = glm::mat4(viewProjection);
        push.corner = point(corner, float(glm::dot(plane, glm::dvec4(corner, 1.0))));
        push.across = point(across, float(glm::dot(Vec3(plane), across)));
        push.down = point(down, float(glm::dot(Vec3(plane), down)));
        push.colour = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // w: textured
        return push;
    };
    const glm::dvec4 keepAll(0.0, 0.0, 0.0, 1.0);
    auto draw = [this](VkCommandBuffer cmd, VkPipeline pipeline, const QuadPush& push) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &pictureSet_, 0, nullptr);
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
        vkCmdDraw(cmd, 6, 1, 0, 0);
    };
    SceneExtras out;
    if (scene.mirror) {
        const QuadPush reflected =
            quad(reflectedCamera(camera, *scene.mirror).viewProjection(), mirrorPlane(*scene.mirror));
        out.reflected = [draw, reflected, &pipelines](VkCommandBuffer cmd) { draw(cmd, pipelines.reflected_, reflected); };
    }
    const QuadPush direct = quad(camera.viewProjection(), keepAll);
    out.direct = [this, draw, direct, &pipelines, &scene, &camera](VkCommandBuffer cmd) {
        draw(cmd, pipelines.direct_, direct);
        QuadPush push = direct;
        for (const PointerRay& r : scene.pointers) {
            const Vec3 along = r.to - r.from;
            Vec3 side = glm::cross(along, camera.eye - r.from);
            // Seen end on, a ribbon has no width to show.
            if (glm::length(side) < 1e-9) continue;
            side = kRayWidthMetres * glm::normalize(side);
            push.corner = point(r.from - 0.5 * side, 1.0f);  // w: kept
            push.across = point(side, 0.0f);
            push.down = point(along, 0.0f);
            push.colour = glm::vec4(r.colour, 0.0f);  // w: flat
            vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push,
                               &push);
            vkCmdDraw(cmd, 6, 1, 0, 0);
        }
    };
    return out;
}

}  // namespace fa::render
