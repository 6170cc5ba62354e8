#include "xr_vulkan_plugin.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "clip_planes.h"
#include "panel_layout.h"
#include "render_formats.h"
#include "xr_check.h"
#include "xr_swapchain_info.h"

namespace fa::render {
namespace {

using xr::check;

template <class F>
F extensionFunction(XrInstance instance, const char* name) {
    PFN_xrVoidFunction f = nullptr;
    check(xrGetInstanceProcAddr(instance, name, &f), (std::string("xrGetInstanceProcAddr(") + name + ")").c_str());
    return reinterpret_cast<F>(f);
}

Pose poseOf(const XrPosef& p) {
    return {Vec3(p.position.x, p.position.y, p.position.z),
            glm::normalize(Quat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z))};
}

XrSwapchain createSwapchain(XrSession session, int64_t format, XrSwapchainUsageFlags usage, uint32_t width,
                            uint32_t height, std::vector<VkImage>& out_images) {
    const XrSwapchainCreateInfo info = xr::swapchainCreateInfo(format, usage, width, height);
    XrSwapchain swapchain = XR_NULL_HANDLE;
    check(xrCreateSwapchain(session, &info, &swapchain), "xrCreateSwapchain");
    uint32_t n = 0;
    check(xrEnumerateSwapchainImages(swapchain, 0, &n, nullptr), "xrEnumerateSwapchainImages");
    std::vector<XrSwapchainImageVulkan2KHR> images(n, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR});
    check(xrEnumerateSwapchainImages(swapchain, n, &n, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
          "xrEnumerateSwapchainImages");
    out_images.clear();
    for (const auto& i : images) out_images.push_back(i.image);
    return swapchain;
}

uint32_t acquire(XrSwapchain swapchain) {
    uint32_t index = 0;
    XrSwapchainImageAcquireInfo acquireInfo{XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO};
    check(xrAcquireSwapchainImage(swapchain, &acquireInfo, &index), "xrAcquireSwapchainImage");
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    check(xrWaitSwapchainImage(swapchain, &wait), "xrWaitSwapchainImage");
    return index;
}

void release(XrSwapchain swapchain) {
    XrSwapchainImageReleaseInfo info{XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO};
    check(xrReleaseSwapchainImage(swapchain, &info), "xrReleaseSwapchainImage");
}

// The runtime must accept the Vulkan 1.1 the renderer asks for (gpu_context.cpp).
void requireVulkan11(XrInstance instance, XrSystemId system) {
    auto requirementsOf =
        extensionFunction<PFN_xrGetVulkanGraphicsRequirements2KHR>(instance, "xrGetVulkanGraphicsRequirements2KHR");
    XrGraphicsRequirementsVulkan2KHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
    check(requirementsOf(instance, system, &requirements), "xrGetVulkanGraphicsRequirements2KHR");
    const XrVersion ours = XR_MAKE_VERSION(1, 1, 0);
    if (XR_VERSION_MAJOR(requirements.minApiVersionSupported) > 1 ||
        requirements.minApiVersionSupported > ours || XR_MAKE_VERSION(XR_VERSION_MAJOR(requirements.maxApiVersionSupported),
                                                                      XR_VERSION_MINOR(requirements.maxApiVersionSupported), 0) < ours)
        throw std::runtime_error("the OpenXR runtime's Vulkan versions exclude the renderer's Vulkan 1.1");
}

// An XR_KHR_vulkan_enable2 creation call, which returns the Vulkan call's result beside its own.
template <typename Handle, typename Create, typename Info>
Handle createThroughRuntime(Create create, XrInstance instance, const Info& info, const char* xrCall,
                            const char* vkCall) {
    Handle out = VK_NULL_HANDLE;
    VkResult vkResult = VK_SUCCESS;
    check(create(instance, &info, &out, &vkResult), xrCall);
    vkCheck(vkResult, vkCall);
    return out;
}

// The renderer's Vulkan instance and device, made by the runtime on the physical device it names.
GpuContextBuilder::Creator runtimeCreator(XrInstance instance, XrSystemId system) {
    auto createInstance = extensionFunction<PFN_xrCreateVulkanInstanceKHR>(instance, "xrCreateVulkanInstanceKHR");
    auto physicalDevice = extensionFunction<PFN_xrGetVulkanGraphicsDevice2KHR>(instance, "xrGetVulkanGraphicsDevice2KHR");
    auto createDevice = extensionFunction<PFN_xrCreateVulkanDeviceKHR>(instance, "xrCreateVulkanDeviceKHR");
    GpuContextBuilder::Creator creator;
    creator.createInstance = [=](const VkInstanceCreateInfo& info) {
        XrVulkanInstanceCreateInfoKHR create{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
        create.systemId = system;
        create.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
        create.vulkanCreateInfo = &info;
        return createThroughRuntime<VkInstance>(createInstance, instance, create, "xrCreateVulkanInstanceKHR",
                                                "vkCreateInstance (through xrCreateVulkanInstanceKHR)");
    };
    creator.physicalDevice = [=](VkInstance vk) {
        XrVulkanGraphicsDeviceGetInfoKHR get{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
        get.systemId = system;
        get.vulkanInstance = vk;
        VkPhysicalDevice pd = VK_NULL_HANDLE;
        check(physicalDevice(instance, &get, &pd), "xrGetVulkanGraphicsDevice2KHR");
        return pd;
    };
    creator.createDevice = [=](VkPhysicalDevice pd, const VkDeviceCreateInfo& info) {
        XrVulkanDeviceCreateInfoKHR create{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
        create.systemId = system;
        create.vulkanPhysicalDevice = pd;
        create.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
        create.vulkanCreateInfo = &info;
        return createThroughRuntime<VkDevice>(createDevice, instance, create, "xrCreateVulkanDeviceKHR",
                                              "vkCreateDevice (through xrCreateVulkanDeviceKHR)");
    };
    return creator;
}

// The first view of the system's stereo configuration (the two must be two).
XrViewConfigurationView firstStereoView(XrInstance instance, XrSystemId system) {
    uint32_t n = 0;
    check(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &n, nullptr),
          "xrEnumerateViewConfigurationViews");
    std::vector<XrViewConfigurationView> views(n, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
    check(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, n, &n,
                                            views.data()),
          "xrEnumerateViewConfigurationViews");
    if (n != 2) throw std::runtime_error("the OpenXR system's stereo view configuration has " + std::to_string(n) + " views");
    return views[0];
}

}  // namespace

XrVulkanPlugin::XrVulkanPlugin(XrVulkanPluginOptions options) : options_(options) {}

XrVulkanPlugin::~XrVulkanPlugin() {
    // The renderer and its targets before the device they live on (the context, last).
    for (Eye& e : eyes_) e.target.reset();
    panelPipelines_.reset();
    panel_.reset();
    pipelines_.reset();
    renderer_.reset();
}

std::vector<std::string> XrVulkanPlugin::instanceExtensions() const { return {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME}; }

std::vector<std::string> XrVulkanPlugin::optionalInstanceExtensions() const {
    return {XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME};
}

void XrVulkanPlugin::instanceCreated(const std::set<std::string>& enabled) {
    depthLayer_ = enabled.count(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME) > 0;
}

const void* XrVulkanPlugin::sessionBinding(XrInstance instance, XrSystemId system) {
    instance_ = instance;
    system_ = system;
    requireVulkan11(instance, system);
    const GpuContextBuilder::Creator creator = runtimeCreator(instance, system);
    GpuContextBuilder builder;
    builder.requestValidation(options_.validation).createThrough(creator);
    if (options_.presentSupport) builder.presentTo(options_.windowExtensions, options_.presentSupport);
    auto context = builder.build();
    if (!context && options_.presentSupport) {
        // The runtime's device cannot present to the window, or the loader lacks the window's
        // extensions: the headset goes on without the window rather than not at all.
        windowRefusal_ = context.error();
        GpuContextBuilder plain;
        plain.requestValidation(options_.validation).createThrough(creator);
        context = plain.build();
    }
    if (!context) throw GpuError(context.error());
    context_ = std::move(context.value());

    // The offscreen target the renderer makes is not drawn into here; the eyes' size keeps it
    // small.
    const XrViewConfigurationView view = firstStereoView(instance, system);
    width_ = view.recommendedImageRectWidth;
    height_ = view.recommendedImageRectHeight;
    auto renderer = Renderer::build(*context_, width_, height_);
    if (!renderer) throw GpuError(renderer.error());
    renderer_ = std::move(renderer.value());
    if (options_.avatar) renderer_->setAvatar(*options_.avatar);
    auto panel = ScenePanel::build(*context_, kPanelPixelsWide, kPanelPixelsHigh);
    if (!panel) throw GpuError(panel.error());
    panel_ = std::move(panel.value());

    binding_.instance = context_->instance();
    binding_.physicalDevice = context_->physicalDevice();
    binding_.device = context_->device();
    binding_.queueFamilyIndex = context_->queueFamily();
    binding_.queueIndex = 0;
    return &binding_;
}

void XrVulkanPlugin::setAvatar(const Avatar& avatar) {
    if (!renderer_) throw std::logic_error("XrVulkanPlugin::setAvatar before the session's binding");
    renderer_->setAvatar(avatar);  // waits for the pictures in flight before it replaces the mesh
    options_.avatar = &avatar;
}

void XrVulkanPlugin::createSwapchains(XrSession session) {
    uint32_t n = 0;
    check(xrEnumerateSwapchainFormats(session, 0, &n, nullptr), "xrEnumerateSwapchainFormats");
    std::vector<int64_t> formats(n);
    check(xrEnumerateSwapchainFormats(session, n, &n, formats.data()), "xrEnumerateSwapchainFormats");
    auto offered = [&](VkFormat f) { return std::find(formats.begin(), formats.end(), int64_t(f)) != formats.end(); };
    // The renderer's own formats: sRGB colour (the shaders light in linear space) and the
    // depth-stencil format its device was checked for (the mirror needs the stencil).
    if (!offered(kColourFormat)) throw std::runtime_error("the OpenXR runtime offers no VK_FORMAT_R8G8B8A8_SRGB swapchain");
    if (!offered(context_->depthStencilFormat()))
        throw std::runtime_error("the OpenXR runtime offers no depth-stencil swapchain in format " +
                                 std::to_string(context_->depthStencilFormat()));
    colourFormat_ = kColourFormat;
    for (Eye& e : eyes_) {
        e.colour = createSwapchain(session, colourFormat_, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT, width_, height_,
                                   e.colourImages);
        e.depth = createSwapchain(session, context_->depthStencilFormat(), XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                  width_, height_, e.depthImages);
        e.target = std::make_unique<ImageTarget>(*context_, width_, height_, colourFormat_, e.colourImages,
                                                 context_->depthStencilFormat(), e.depthImages);
    }
    pipelines_ = std::make_unique<Pipelines>(*context_, eyes_[0].target->renderPass(), VK_SAMPLE_COUNT_1_BIT);
    panelPipelines_ = panel_->pipelinesFor(eyes_[0].target->renderPass(), VK_SAMPLE_COUNT_1_BIT);
}

std::vector<const XrCompositionLayerBaseHeader*> XrVulkanPlugin::renderFrame(XrSession session, const XrFrameState& frame,
                                                                             XrSpace stage) {
    if (!eyes_[0].target) createSwapchains(session);
    XrViewLocateInfo locate{XR_TYPE_VIEW_LOCATE_INFO};
    locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    locate.displayTime = frame.predictedDisplayTime;
    locate.space = stage;
    XrViewState state{XR_TYPE_VIEW_STATE};
    std::array<XrView, 2> views{{{XR_TYPE_VIEW}, {XR_TYPE_VIEW}}};
    uint32_t n = 0;
    check(xrLocateViews(session, &locate, &state, 2, &n, views.data()), "xrLocateViews");
    const XrViewStateFlags located = XR_VIEW_STATE_POSITION_VALID_BIT | XR_VIEW_STATE_ORIENTATION_VALID_BIT;
    if ((state.viewStateFlags & located) != located || n != 2) return {};
    // A runtime's fault must not become a camera: such views are passed over like unlocated ones.
    for (const XrView& v : views) {
        const float numbers[11] = {v.pose.position.x, v.pose.position.y, v.pose.position.z, v.pose.orientation.x,
                                   v.pose.orientation.y, v.pose.orientation.z, v.pose.orientation.w, v.fov.angleLeft,
                                   v.fov.angleRight, v.fov.angleUp, v.fov.angleDown};
        bool finite = true;
        for (float x : numbers) finite = finite && std::isfinite(x);
        const XrQuaternionf& q = v.pose.orientation;
        const XrVector3f& p = v.pose.position;
        if (!finite || std::abs(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w) - 1.0f) > 0.01f ||
            std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z) > 1000.0f) {  // as xr::Input takes device poses
            ++unusableViews_;
            return {};
        }
    }

    std::array<Camera, 2> cameras;
    for (int e = 0; e < 2; ++e) {
        const XrFovf& f = views[e].fov;
        cameras[e] = frustumCamera(poseOf(views[e].pose), std::tan(f.angleLeft), std::tan(f.angleRight),
                                   std::tan(f.angleUp), std::tan(f.angleDown));
    }
    std::array<uint32_t, 2> colourIndex{}, depthIndex{};
    for (int e = 0; e < 2; ++e) {
        colourIndex[e] = acquire(eyes_[e].colour);
        depthIndex[e] = acquire(eyes_[e].depth);
    }
    // One prepared scene for both eyes; the previous frame's commands have completed (each
    // frame waits for its own), so prepare may rewrite the buffers.
    const Renderer::Prepared left = renderer_->prepare(scene_, cameras[0]);
    const Renderer::Prepared right = renderer_->aimed(left, scene_, cameras[1]);
    context_->submitAndWait([&](VkCommandBuffer cmd) {
        // The panel's picture first (its last ImGui frame), then each eye: the scene with the
        // panel, its reflection and the pointers.
        if (scene_.panel) panel_->recordPicture(cmd);
        for (int e = 0; e < 2; ++e) {
            const ImageTarget& t = *eyes_[e].target;
            const VkFramebuffer framebuffer = t.framebuffer(colourIndex[e], depthIndex[e]);
            const SceneExtras panelDraws = panel_->extras(*panelPipelines_, scene_, cameras[e]);
            renderer_->drawInto(cmd, t, framebuffer, *pipelines_, e == 0 ? left : right, &panelDraws);
        }
    });
    for (Eye& e : eyes_) {
        release(e.colour);
        release(e.depth);
    }
    for (int e = 0; e < 2; ++e) {
        views_[e] = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
        views_[e].pose = views[e].pose;
        views_[e].fov = views[e].fov;
        views_[e].subImage.swapchain = eyes_[e].colour;
        views_[e].subImage.imageRect = {{0, 0}, {static_cast<int32_t>(width_), static_cast<int32_t>(height_)}};
        views_[e].subImage.imageArrayIndex = 0;
        if (depthLayer_) {
            // The depth the eye's pass stored (render_target.cpp keeps it): 0 at the camera's
            // near plane, 1 at its far plane, as camera.h's projections map it.
            depthInfo_[e] = {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR};
            depthInfo_[e].subImage.swapchain = eyes_[e].depth;
            depthInfo_[e].subImage.imageRect = views_[e].subImage.imageRect;
            depthInfo_[e].subImage.imageArrayIndex = 0;
            depthInfo_[e].minDepth = 0.0f;
            depthInfo_[e].maxDepth = 1.0f;
            depthInfo_[e].nearZ = static_cast<float>(kPerspectiveNear);
            depthInfo_[e].farZ = static_cast<float>(kPerspectiveFar);
            views_[e].next = &depthInfo_[e];
        }
    }
    layer_ = {XR_TYPE_COMPOSITION_LAYER_PROJECTION};
    layer_.space = stage;
    layer_.viewCount = 2;
    layer_.views = views_.data();
    ++framesRendered_;
    return {reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer_)};
}

void XrVulkanPlugin::releaseSession() {
    if (context_) vkCheck(vkDeviceWaitIdle(context_->device()), "vkDeviceWaitIdle");
    for (Eye& e : eyes_) {
        e.target.reset();  // its views of the images first
        if (e.colour) check(xrDestroySwapchain(e.colour), "xrDestroySwapchain");
        if (e.depth) check(xrDestroySwapchain(e.depth), "xrDestroySwapchain");
        e = Eye{};
    }
}

}  // namespace fa::render
