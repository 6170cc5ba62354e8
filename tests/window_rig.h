#pragma once
// What the tests of a real window share (window_test, desktop_chooser_test; ctest runs them
// under xvfb-run): GLFW kept initialised for the whole program, and a window with its Vulkan
// context (validation on), a renderer and a window target, every validation message a failure
// when it closes.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "window_target.h"

namespace fa::render {

// GLFW stays initialised from the first test to the end of the program: Xvfb resets itself
// when its last client disconnects (glfwTerminate), and a connection made during that reset
// fails ("X11: Failed to open display"). glfwInit is a no-op once initialised.
struct GlfwForTheProgram : ::testing::Environment {
    void TearDown() override { glfwTerminate(); }
};
inline const auto* const kGlfwForTheProgram = ::testing::AddGlobalTestEnvironment(new GlfwForTheProgram);

inline VkExtent2D framebufferOf(GLFWwindow* w) {
    int x = 0, y = 0;
    glfwGetFramebufferSize(w, &x, &y);
    return {uint32_t(x), uint32_t(y)};
}

// A window for one test, with its context, renderer and target, validation on.
struct WindowRig {
    GLFWwindow* window = nullptr;
    std::unique_ptr<GpuContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<WindowTarget> target;
    RenderScene scene;

    void open(int width = 200, int height = 150) {
        glfwSetErrorCallback([](int code, const char* text) { ADD_FAILURE() << "GLFW error " << code << ": " << text; });
        ASSERT_EQ(glfwInit(), GLFW_TRUE);
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window = glfwCreateWindow(width, height, "fitted-avatars window test", nullptr, nullptr);
        ASSERT_NE(window, nullptr);
        auto c = GpuContextBuilder().requestValidation(true).presentTo(windowInstanceExtensions(), glfwPresentSupport()).build();
        ASSERT_TRUE(c) << c.error();
        context = std::move(c.value());
        auto r = Renderer::build(*context, 64, 64);
        ASSERT_TRUE(r) << r.error();
        renderer = std::move(r.value());
        makeTarget();
        scene.mirror = mirrorInFront(Pose{{0, 1.6, 0}, {1, 0, 0, 0}});
    }
    void makeTarget(VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT) {
        auto t = WindowTarget::build(*context, window, true, samples);
        ASSERT_TRUE(t) << t.error();
        target = std::move(t.value());
    }
    bool frame() {
        const VkExtent2D size = framebufferOf(window);
        const Camera camera = lookAtCamera({0, 1.6, 0}, {0, 1.2, -1.5}, 0.9, double(size.width) / std::max(1u, size.height));
        return target->drawFrame(*renderer, scene, camera, size);
    }
    void close() {
        target.reset();
        renderer.reset();
        if (context) {
            EXPECT_EQ(context->validation().warningsAndErrors(), 0);
            for (const std::string& m : context->validation().messages()) ADD_FAILURE() << m;
        }
        context.reset();
        if (window) glfwDestroyWindow(window);
    }
};

}  // namespace fa::render
