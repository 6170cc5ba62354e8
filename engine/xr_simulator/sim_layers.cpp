// What xrEndFrame does with the layers (spec §10.5): checks them as a runtime must, then, when
// FITTED_AVATARS_SIM_FRAMES=DIR is set, copies the eye images of every
// FITTED_AVATARS_SIM_FRAMES_EVERY-th playback frame to DIR/frame_NNNNNN_left.png and _right.png,
// read back from the swapchain image on the application's device and queue. Nothing is
// composited: a layer is only looked at to be checked and, when asked, written.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "png_file.h"
#include "sim_functions.h"

namespace fa::xrsim {
namespace {

constexpr uint32_t kMaxLayers = 16;  // xrGetSystemProperties' maxLayerCount

// The pixels of `rect` of the swapchain's last released image, as RGBA8 rows from the top.
XrResult readBack(Swapchain& s, const XrRect2Di& rect, render::RgbaImage& out) {
    Session& session = *s.session;
    const VkDevice d = session.graphics.device;
    const VkDeviceSize bytes = VkDeviceSize(rect.extent.width) * rect.extent.height * 4;
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = bytes;
    bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    struct Free {
        VkDevice d;
        VkBuffer& b;
        VkDeviceMemory& m;
        ~Free() {
            if (b) vkDestroyBuffer(d, b, nullptr);
            if (m) vkFreeMemory(d, m, nullptr);
        }
    } free{d, buffer, memory};
    if (VkResult r = vkCreateBuffer(d, &bufferInfo, nullptr, &buffer); r != VK_SUCCESS)
        return vulkanFailure(r, "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(d, buffer, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = memoryType(session.graphics.physicalDevice, req.memoryTypeBits,
                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (alloc.memoryTypeIndex == UINT32_MAX) return vulkanFailure(VK_ERROR_FEATURE_NOT_PRESENT, "host-visible memory");
    if (VkResult r = vkAllocateMemory(d, &alloc, nullptr, &memory); r != VK_SUCCESS)
        return vulkanFailure(r, "vkAllocateMemory");
    if (VkResult r = vkBindBufferMemory(d, buffer, memory, 0); r != VK_SUCCESS)
        return vulkanFailure(r, "vkBindBufferMemory");
    const VkImage image = s.images[s.lastReleased];
    const XrResult copied = submitAndWait(session, [&](VkCommandBuffer cmd) {
        // The application's writes (earlier on this queue) before the copy; its next writes after.
        VkImageMemoryBarrier toCopy =
            imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                             nullptr, 0, nullptr, 1, &toCopy);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageOffset = {rect.offset.x, rect.offset.y, 0};
        region.imageExtent = {static_cast<uint32_t>(rect.extent.width), static_cast<uint32_t>(rect.extent.height), 1};
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
        VkImageMemoryBarrier back =
            imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_TRANSFER_READ_BIT,
                         VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
        VkBufferMemoryBarrier toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
        toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost.buffer = buffer;
        toHost.size = VK_WHOLE_SIZE;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &toHost,
                             0, nullptr);
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0, 0,
                             nullptr, 0, nullptr, 1, &back);
    });
    if (XR_FAILED(copied)) return copied;
    void* mapped = nullptr;
    if (VkResult r = vkMapMemory(d, memory, 0, VK_WHOLE_SIZE, 0, &mapped); r != VK_SUCCESS)
        return vulkanFailure(r, "vkMapMemory");
    out.width = rect.extent.width;
    out.height = rect.extent.height;
    out.pixels.assign(static_cast<const std::uint8_t*>(mapped), static_cast<const std::uint8_t*>(mapped) + bytes);
    vkUnmapMemory(d, memory);
    const VkFormat f = static_cast<VkFormat>(s.info.format);
    if (f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM)
        for (size_t i = 0; i < out.pixels.size(); i += 4) std::swap(out.pixels[i], out.pixels[i + 2]);
    return XR_SUCCESS;
}

bool unitQuaternion(const XrQuaternionf& q) {
    return std::abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0f) < 1e-2f;
}

// The part of a swapchain image a layer's view shows (XrSwapchainSubImage, §10.5.3): a
// rectangle of positive size inside the image, and one of its array layers.
XrResult checkImageRegion(const Swapchain& chain, const XrSwapchainSubImage& sub) {
    const XrRect2Di& r = sub.imageRect;
    if (r.offset.x < 0 || r.offset.y < 0 || r.extent.width <= 0 || r.extent.height <= 0 ||
        static_cast<int64_t>(r.offset.x) + r.extent.width > chain.info.width ||
        static_cast<int64_t>(r.offset.y) + r.extent.height > chain.info.height)
        return XR_ERROR_SWAPCHAIN_RECT_INVALID;
    if (sub.imageArrayIndex >= chain.info.arraySize) return XR_ERROR_VALIDATION_FAILURE;
    return XR_SUCCESS;
}

// A projection view's depth image (XR_KHR_composition_layer_depth, §12.8): a released image of
// a depth swapchain of this session, within it, and a depth range a compositor can use to
// reproject (0 <= minDepth < maxDepth <= 1; nearZ and farZ positive and apart, farZ may be
// infinite; nearZ > farZ for reversed Z).
XrResult checkDepth(const Session& s, const XrCompositionLayerDepthInfoKHR& depth) {
    if (!s.instance->depthEnabled) return XR_ERROR_VALIDATION_FAILURE;  // the extension was not enabled
    const Swapchain* chain = findSwapchain(depth.subImage.swapchain);
    if (!chain || chain->session != &s) return XR_ERROR_HANDLE_INVALID;
    if (!(chain->info.usageFlags & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)) return XR_ERROR_LAYER_INVALID;
    if (chain->lastReleased < 0) return XR_ERROR_LAYER_INVALID;
    if (const XrResult r = checkImageRegion(*chain, depth.subImage); XR_FAILED(r)) return r;
    if (!(depth.minDepth >= 0.0f && depth.minDepth < depth.maxDepth && depth.maxDepth <= 1.0f))
        return XR_ERROR_VALIDATION_FAILURE;
    const bool nearOk = std::isfinite(depth.nearZ) && depth.nearZ > 0.0f;
    const bool farOk = !std::isnan(depth.farZ) && depth.farZ > 0.0f;
    if (!nearOk || !farOk || depth.nearZ == depth.farZ) return XR_ERROR_VALIDATION_FAILURE;
    return XR_SUCCESS;
}

// One projection layer, by the spec's rules for it (§10.5.2).
XrResult checkProjection(Session& s, const XrCompositionLayerProjection& layer) {
    const Space* space = runtime().spaces.find(layer.space);
    if (!space || space->session != &s) return XR_ERROR_HANDLE_INVALID;
    if (layer.viewCount != 2 || !layer.views) return XR_ERROR_VALIDATION_FAILURE;  // stereo: one per view
    for (uint32_t v = 0; v < layer.viewCount; ++v) {
        const XrCompositionLayerProjectionView& view = layer.views[v];
        if (view.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
        const Swapchain* chain = findSwapchain(view.subImage.swapchain);
        if (!chain || chain->session != &s) return XR_ERROR_HANDLE_INVALID;
        if (!chain->colour()) return XR_ERROR_LAYER_INVALID;
        // The image shown is the last released one; the application must have released one.
        if (chain->lastReleased < 0) return XR_ERROR_LAYER_INVALID;
        if (const XrResult r = checkImageRegion(*chain, view.subImage); XR_FAILED(r)) return r;
        if (!unitQuaternion(view.pose.orientation)) return XR_ERROR_POSE_INVALID;
        const XrFovf& f = view.fov;
        if (!(f.angleLeft < f.angleRight && f.angleDown < f.angleUp)) return XR_ERROR_VALIDATION_FAILURE;
        ++s.projectionViews;
        for (auto* n = static_cast<const XrBaseInStructure*>(view.next); n; n = n->next)
            if (n->type == XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR) {
                const auto& depth = *reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(n);
                if (const XrResult r = checkDepth(s, depth); XR_FAILED(r)) return r;
                // As big as the colour image, so that each pixel has its depth (a compositor that
                // reprojects needs that; this one insists).
                const XrExtent2Di& colour = view.subImage.imageRect.extent;
                if (depth.subImage.imageRect.extent.width != colour.width ||
                    depth.subImage.imageRect.extent.height != colour.height)
                    return XR_ERROR_SWAPCHAIN_RECT_INVALID;
                ++s.depthViews;
            }
    }
    return XR_SUCCESS;
}

XrResult capture(Session& s, const XrCompositionLayerProjection& layer, int frame) {
    const std::filesystem::path dir = s.instance->framesDir;
    for (uint32_t v = 0; v < 2; ++v) {
        const XrCompositionLayerProjectionView& view = layer.views[v];
        Swapchain& chain = *findSwapchain(view.subImage.swapchain);
        render::RgbaImage image;
        if (const XrResult r = readBack(chain, view.subImage.imageRect, image); XR_FAILED(r)) return r;
        char name[64];
        std::snprintf(name, sizeof name, "frame_%06d_%s.png", frame, v == 0 ? "left" : "right");
        try {
            std::filesystem::create_directories(dir);
            writeFileAtomically(dir / name, render::encodePng(image));
        } catch (const std::exception& e) {
            logLine(std::string("FITTED_AVATARS_SIM_FRAMES: ") + e.what());
            return XR_ERROR_RUNTIME_FAILURE;
        }
    }
    return XR_SUCCESS;
}

}  // namespace

XrResult submitLayers(Session& s, const XrFrameEndInfo& info) {
    if (info.layerCount > kMaxLayers) return XR_ERROR_LAYER_LIMIT_EXCEEDED;
    if (info.layerCount > 0 && !info.layers) return XR_ERROR_VALIDATION_FAILURE;
    // Headless: there are no swapchains, so no layer can name one.
    if (info.layerCount > 0 && s.headless()) return XR_ERROR_LAYER_INVALID;
    const XrCompositionLayerProjection* shown = nullptr;
    for (uint32_t i = 0; i < info.layerCount; ++i) {
        const XrCompositionLayerBaseHeader* layer = info.layers[i];
        if (!layer) return XR_ERROR_LAYER_INVALID;
        // Projection layers only: no quad, cylinder or cube layer extension is offered.
        if (layer->type != XR_TYPE_COMPOSITION_LAYER_PROJECTION) return XR_ERROR_LAYER_INVALID;
        const auto& projection = *reinterpret_cast<const XrCompositionLayerProjection*>(layer);
        if (const XrResult r = checkProjection(s, projection); XR_FAILED(r)) return r;
        if (!shown) shown = &projection;
    }
    const Instance& instance = *s.instance;
    const int frame = s.frameAt(info.displayTime);
    if (shown && !instance.framesDir.empty() && frame >= 0 && frame % instance.framesEvery == 0 &&
        frame != s.lastCapturedFrame) {
        s.lastCapturedFrame = frame;
        return capture(s, *shown, frame);
    }
    return XR_SUCCESS;
}

}  // namespace fa::xrsim
