// The window target on a real X server (ctest runs this under xvfb-run): frames drawn with
// Dear ImGui on top, the swapchain made again when the window is resized, nothing drawn while
// it is minimised (a framebuffer of zero size), a window closed in the middle of a frame, a
// lost device, all with the validation layer on and silent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "avatar_source.h"
#include "window_rig.h"
#include "window_target.h"

namespace fa::render {
namespace {

TEST(Window, DrawsResizesAndWaitsWhileMinimised) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    ASSERT_EQ(glfwInit(), GLFW_TRUE);
    ASSERT_EQ(glfwVulkanSupported(), GLFW_TRUE);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(320, 240, "fitted-avatars window test", nullptr, nullptr);
    ASSERT_NE(window, nullptr);
    {
        auto c = GpuContextBuilder().requestValidation(true).presentTo(windowInstanceExtensions(), glfwPresentSupport()).build();
        ASSERT_TRUE(c) << c.error();
        const GpuContext& ctx = *c.value();
        auto r = Renderer::build(ctx, 64, 64);
        ASSERT_TRUE(r) << r.error();
        const Avatar avatar = resolveAvatar("SA_male");
        r.value()->setAvatar(avatar);
        auto t = WindowTarget::build(ctx, window, true);
        ASSERT_TRUE(t) << t.error();
        WindowTarget& target = *t.value();

        const Pose hmd{{0, 1.6, 0}, {1, 0, 0, 0}};
        RenderScene scene;
        scene.mirror = mirrorInFront(hmd);
        scene.room.centre = {0, 0, -0.5};
        auto frame = [&](VkExtent2D size) {
            target.beginUi();
            ImGui::Begin("fitted-avatars");
            ImGui::Text("%u x %u", size.width, size.height);
            ImGui::End();
            const Camera camera = lookAtCamera(hmd.position, {0, 1.2, -1.5}, 0.9, double(size.width) / std::max(1u, size.height));
            return target.drawFrame(*r.value(), scene, camera, size);
        };
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(frame(framebufferOf(window)));
        EXPECT_EQ(target.extent().width, 320u);
        EXPECT_EQ(target.extent().height, 240u);
        EXPECT_EQ(target.swapchainsMade(), 1);

        // Resized: the next frames come from a new swapchain of the new size.
        glfwSetWindowSize(window, 400, 300);
        for (int i = 0; i < 200 && framebufferOf(window).width != 400; ++i) glfwWaitEventsTimeout(0.01);
        ASSERT_EQ(framebufferOf(window).width, 400u);
        bool drawn = false;
        for (int i = 0; i < 3; ++i) drawn = frame(framebufferOf(window)) || drawn;
        EXPECT_TRUE(drawn);
        EXPECT_EQ(target.extent().width, 400u);
        EXPECT_EQ(target.extent().height, 300u);
        EXPECT_GE(target.swapchainsMade(), 2);

        // Minimised, as GLFW reports it (Xvfb has no window manager to minimise a window): a
        // framebuffer of zero size draws nothing, and drawing resumes when it comes back.
        const int made = target.swapchainsMade();
        EXPECT_FALSE(frame({0, 0}));
        EXPECT_EQ(target.swapchainsMade(), made);
        EXPECT_TRUE(frame(framebufferOf(window)));

        EXPECT_EQ(ctx.validation().warningsAndErrors(), 0);
        for (const std::string& m : ctx.validation().messages()) ADD_FAILURE() << m;
        t.value().reset();
        r.value().reset();
        EXPECT_EQ(ctx.validation().warningsAndErrors(), 0);
    }
    glfwDestroyWindow(window);
}

TEST(Window, MultisampledFramesAndResizes) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    WindowRig rig;
    rig.open();
    rig.target.reset();
    rig.makeTarget(VK_SAMPLE_COUNT_4_BIT);  // Vulkan guarantees 4 for colour and depth-stencil
    ASSERT_EQ(rig.target->samples(), VK_SAMPLE_COUNT_4_BIT);
    for (int i = 0; i < 2; ++i) {
        rig.target->beginUi();
        ImGui::Begin("fitted-avatars");
        ImGui::Text("4x");
        ImGui::End();
        EXPECT_TRUE(rig.frame());
    }
    // A resize makes the multisampled colour and depth again, at the new size.
    glfwSetWindowSize(rig.window, 260, 180);
    for (int i = 0; i < 200 && framebufferOf(rig.window).width != 260; ++i) glfwWaitEventsTimeout(0.01);
    ASSERT_EQ(framebufferOf(rig.window).width, 260u);
    bool drawn = false;
    for (int i = 0; i < 3; ++i) drawn = rig.frame() || drawn;
    EXPECT_TRUE(drawn);
    EXPECT_EQ(rig.target->extent().width, 260u);
    EXPECT_GE(rig.target->swapchainsMade(), 2);
    // A sample count the device does not offer is refused with the reason, not a crash.
    rig.target.reset();
    auto refused = WindowTarget::build(*rig.context, rig.window, false, VK_SAMPLE_COUNT_64_BIT);
    if (!refused) {
        EXPECT_NE(refused.error().find("64 samples"), std::string::npos) << refused.error();
    }
    rig.close();
}

TEST(Window, ClosedInTheMiddleOfAFrame) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    WindowRig rig;
    rig.open();
    ASSERT_TRUE(rig.frame());
    // The user closes the window between the UI's widgets and the frame's drawing: the program
    // stops its loop there, the UI's frame still open, and takes the target down.
    rig.target->beginUi();
    ImGui::Begin("fitted-avatars");
    ImGui::Text("closing");
    ImGui::End();
    glfwSetWindowShouldClose(rig.window, GLFW_TRUE);
    glfwPollEvents();
    ASSERT_TRUE(glfwWindowShouldClose(rig.window));
    rig.target.reset();
    EXPECT_EQ(rig.context->validation().warningsAndErrors(), 0);
    // Nothing of it is left behind: a new target on the same window (ImGui too) draws.
    rig.makeTarget();
    rig.target->beginUi();
    EXPECT_TRUE(rig.frame());
    rig.close();
}

TEST(Window, ALostDeviceIsAnErrorSayingSoNeverAHang) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    WindowRig rig;
    rig.open();
    ASSERT_TRUE(rig.frame());
    rig.context->simulateDeviceLoss();
    for (int attempt = 0; attempt < 2; ++attempt) {
        try {
            rig.target->beginUi();
            rig.frame();
            ADD_FAILURE() << "a frame on a lost device";
        } catch (const GpuError& e) {
            EXPECT_NE(std::string(e.what()).find("the GPU was lost"), std::string::npos) << e.what();
        }
    }
    rig.close();  // and everything still goes, without waiting on the lost device
}

}  // namespace
}  // namespace fa::render
