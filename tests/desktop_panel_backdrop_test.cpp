// The desktop window's side panel drawn without ImGui's background, over the backdrop the frame
// clears (sidePanelBackdrop, backdrop.h), gives the very pixels ImGui's own blended background
// and border give: offscreen on lavapipe, through ImGui's Vulkan backend, validation on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include "backdrop.h"
#include "desktop_panel.h"
#include "gpu_context.h"
#include "panel_window.h"
#include "render_target.h"
#include "renderer.h"
#include "ui_backend.h"

namespace fa {
namespace {

constexpr uint32_t kWidth = 480, kHeight = 360;
constexpr float kPanel = 200;

TEST(SidePanelBackdrop, GivesThePixelsOfImGuisOwnBackgroundAndBorder) {
    auto context = render::GpuContextBuilder().requestValidation(true).multisampling(false).build();
    ASSERT_TRUE(context) << context.error();
    const render::GpuContext& gpu = *context.value();
    {
        render::GpuArena arena(gpu);
        render::OffscreenTarget target(gpu, arena, kWidth, kHeight);
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
        io.DeltaTime = 1.0f / 60.0f;
        ImGui::StyleColorsDark();  // as WindowTarget's
        auto ui = render::UiBackend::start(gpu, {target.renderPass(), VK_SAMPLE_COUNT_1_BIT, 2, 2});

        // The panel with some text, ImGui's background blended (`backdrop` false) or not.
        auto picture = [&](bool backdrop) {
            ImGui_ImplVulkan_NewFrame();
            ImGui::NewFrame();
            beginFixedPanel("panel", ImVec2(0, 0), ImVec2(kPanel, float(kHeight)), kSidePanelAlpha, 1.6f, backdrop);
            ImGui::TextWrapped("Step 2 of 4: arm circles");
            ImGui::Separator();
            ImGui::TextWrapped("Draw big circles with your left arm, slowly.");
            ImGui::End();
            const std::vector<render::Backdrop> backdrops = {sidePanelBackdrop(kPanel, float(kHeight))};
            ImGui::Render();
            gpu.submitAndWait([&](VkCommandBuffer cmd) {
                render::beginScenePass(cmd, target.renderPass(), target.framebuffer(), {kWidth, kHeight},
                                       render::kBackground);
                if (backdrop) render::recordBackdrops(cmd, backdrops, {kWidth, kHeight});
                ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
                vkCmdEndRenderPass(cmd);
                target.recordReadback(cmd);
            });
            return target.read();
        };
        const render::RgbaImage blended = picture(false), cleared = picture(true);
        render::checkUiResult("ImGui_ImplVulkan_RenderDrawData");
        ASSERT_EQ(blended.pixels.size(), cleared.pixels.size());
        size_t differing = 0, panelPixels = 0;
        const std::uint8_t* window = blended.at(int(kWidth) - 1, int(kHeight) - 1);  // no panel there
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x) {
                const std::uint8_t *a = blended.at(int(x), int(y)), *b = cleared.at(int(x), int(y));
                differing += std::abs(a[0] - b[0]) > 1 || std::abs(a[1] - b[1]) > 1 || std::abs(a[2] - b[2]) > 1;
                panelPixels += x < uint32_t(kPanel) && std::abs(a[0] - window[0]) > 30;
            }
        EXPECT_EQ(differing, 0u);
        // The panel is there (darker than the window's background), not both pictures empty.
        EXPECT_GT(panelPixels, size_t(kPanel) * kHeight * 9 / 10);
        gpu.waitIdle();
        ui.reset();
        ImGui::DestroyContext();
    }
    EXPECT_EQ(gpu.validation().warningsAndErrors(), 0);
    for (const std::string& m : gpu.validation().messages()) ADD_FAILURE() << m;
}

}  // namespace
}  // namespace fa
