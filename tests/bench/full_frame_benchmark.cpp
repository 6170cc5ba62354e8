// full-frame-benchmark [--frames N] [--width W --height H] [--readback] [--png FILE] [--validation]
//                      [--without top|ui|mirror|avatar]...
// Issue 5's frame-time goal: the *full* mirror scene, headless, laid out as the desktop
// session lays out its window (app/desktop_session.cpp): the mirror view from the user's eyes
// right of the guide panel, the top-view screen in the upper right corner (its rectangle
// cleared, then drawn by a second renderer), and the Dear ImGui guide panel with the devices'
// labels over it, drawn by ImGui's Vulkan backend into the same render pass. No window: the
// frame goes into an offscreen image (render_target.h) of W x H (1280x720 by default).
//
// What is timed, per frame: building both views' scenes' buffers (Renderer::prepare), the
// ImGui frame (panel, labels, ImGui::Render), recording, submitting and waiting on the fence
// until lavapipe has finished the picture. Not timed: presenting it, since there is no window;
// with --readback the picture is also copied to host memory each frame (about what a present
// to an X server copies), and the figure says so. Prints the device, the median and the mean of
// the frames' times, and the processor time a frame took in all of the process's threads
// (lavapipe's included), which other programs' load changes less, and the 10th percentile of
// the frames' times (on a machine others share, the frames that had the processors to
// themselves: the figure to compare two builds by); tests/bench/frame_vs_vkcube.sh runs it beside vkcube.
// The scene is one posed moment: a simulated user (seed 1) calibrated, SA_male fitted to
// them, posed at the end of the calibration recording (after the walk-in), as render-benchmark.
// --without leaves one part out (the top-view screen, the ImGui panel and labels, the mirror,
// the avatar in both views), to see what each part costs; the figure is then not the goal's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include "atomic_file.h"
#include "backdrop.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "desktop_panel.h"
#include "png_file.h"
#include "recorded_moment.h"
#include "renderer.h"
#include "simulation.h"
#include "stage_scene.h"
#include "ui_backend.h"

using namespace fa;

namespace {

// Processor time this process has used, all its threads (lavapipe's rasteriser threads too).
double cpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// A guide panel as full as the session's during step 2 (arm circles), so ImGui draws about as
// many glyphs and widgets as it does there.
GuideState stepTwoGuide() {
    GuideState s;
    s.title = "Step 2 of 4: arm circles";
    s.prompt = "draw big circles with your left arm, slowly";
    s.instruction = "Keep your elbow straight and your shoulder still; the dots show where the controller has "
                    "been, the sphere the fit through them.";
    s.status = "capturing the left shoulder's sphere";
    s.progress = {{"left shoulder", 0.62, "more points above the shoulder"},
                  {"right shoulder", 0.0, "not started"},
                  {"neck", 1.0, ""}};
    s.roles = {"head: HMD", "left hand: controller 'LHR-1D'", "right hand: controller 'LHR-2A'",
               "root: tracker 'LHR-3F'", "left foot: tracker 'LHR-41'", "right foot: tracker 'LHR-5C'"};
    s.log = {"step 1: the devices' roles identified", "neck: sphere fitted, radius 0.112 m",
             "left shoulder: 212 points"};
    s.sessionSeconds = 41.3;
    return s;
}

// Where each device's reflection appears in the mirror view, as the desktop session places
// its labels (its seenInMirror, without the check that the reflection falls on the glass), and
// none under the top-view screen.
std::vector<DeviceLabel> deviceLabels(const render::Shot& shot, const VkRect2D& area, const VkRect2D& top) {
    std::vector<DeviceLabel> labels;
    for (const render::DeviceModel& d : shot.scene.devices) {
        const Vec3 image = Vec3(render::reflectionAbout(*shot.scene.mirror) * glm::dvec4(d.pose.position, 1.0));
        const glm::dvec3 p =
            render::projectToPixel(shot.camera, image, int(area.extent.width), int(area.extent.height));
        if (p.z < 0 || p.z > 1) continue;
        if (p.x + area.offset.x >= top.offset.x - 90 && p.y + area.offset.y <= top.offset.y + top.extent.height + 10)
            continue;
        labels.push_back({{float(p.x) + area.offset.x, float(p.y) + area.offset.y}, d.role});
    }
    return labels;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 200;
    unsigned width = 1280, height = 720;
    bool validation = false, readback = false;
    std::string png;
    bool withTop = true, withUi = true, withMirror = true, withAvatar = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
        else if (a == "--width" && i + 1 < argc) width = unsigned(std::atoi(argv[++i]));
        else if (a == "--height" && i + 1 < argc) height = unsigned(std::atoi(argv[++i]));
        else if (a == "--readback") readback = true;
        else if (a == "--png" && i + 1 < argc) png = argv[++i];
        else if (a == "--validation") validation = true;
        else if (a == "--without" && i + 1 < argc) {
            const std::string part = argv[++i];
            if (part == "top") withTop = false;
            else if (part == "ui") withUi = false;
            else if (part == "mirror") withMirror = false;
            else if (part == "avatar") withAvatar = false;
            else {
                std::fprintf(stderr, "full-frame-benchmark: --without '%s' is not top, ui, mirror or avatar\n", part.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr, "usage: full-frame-benchmark [--frames N] [--width W --height H] [--readback] "
                                 "[--png FILE] [--validation] [--without top|ui|mirror|avatar]...\n");
            return 2;
        }
    }
    if (frames < 1 || width < 320 || height < 240 || width > 8192 || height > 8192) {
        std::fprintf(stderr, "full-frame-benchmark: --frames must be 1 or more and the size 320x240 to 8192x8192\n");
        return 2;
    }

    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    const Profile profile = calibrateRecording(sim.recording, {});
    const Avatar avatar = resolveAvatar("SA_male");
    const double time = sim.recording.frames.back().time;
    const RecordedMoment moment =
        recordedMoment(sim.recording, "simulation", profile, "profile", avatar, "SA_male", time);

    // The desktop session's layout (desktop_session.cpp): the panel on the left, the mirror
    // view beside it, the top-view screen square in the upper right corner.
    const uint32_t panel = uint32_t(std::min(0.34f * float(width), 460.0f));
    const VkRect2D mainArea{{int32_t(panel), 0}, {width - panel, height}};
    const uint32_t side = uint32_t(0.36 * std::min(mainArea.extent.width, mainArea.extent.height));
    const VkRect2D topArea{{int32_t(width - side - 12), 12}, {side, side}};
    render::Shot mirrorShot = render::stageShot(moment.devices, moment.facing, moment.palette, render::View::Mirror,
                                                      double(mainArea.extent.width) / mainArea.extent.height);
    render::Shot topShot =
        render::stageShot(moment.devices, moment.facing, moment.palette, render::View::Top, 1.0);
    const std::vector<DeviceLabel> labels = deviceLabels(mirrorShot, mainArea, topArea);
    const GuideState guide = stepTwoGuide();
    if (!withMirror) mirrorShot.scene.mirror.reset();
    if (!withAvatar) mirrorShot.scene.palette.clear(), topShot.scene.palette.clear();

    auto context = render::GpuContextBuilder().requestValidation(validation).multisampling(false).build();
    if (!context) {
        std::fprintf(stderr, "full-frame-benchmark: %s\n", context.error().c_str());
        return 1;
    }
    const render::GpuContext& gpu = *context.value();
    int status = 0;
    {
        // One renderer per view, as the session (a renderer holds one scene at a time); their
        // own pictures are never drawn, so they are tiny. The frame is this target's.
        auto mirror = render::Renderer::build(gpu, 16, 16);
        auto top = mirror ? render::Renderer::build(gpu, 16, 16) : std::move(mirror);
        if (!top) {
            std::fprintf(stderr, "full-frame-benchmark: %s\n", top.error().c_str());
            return 1;
        }
        mirror.value()->setAvatar(avatar);
        top.value()->setAvatar(avatar);
        render::GpuArena arena(gpu);
        render::OffscreenTarget target(gpu, arena, width, height);
        render::Pipelines pipelines(gpu, target.renderPass(), VK_SAMPLE_COUNT_1_BIT);

        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DeltaTime = 1.0f / 60.0f;  // no platform backend: the size and clock are ours to give
        ImGui::StyleColorsDark();
        // Every frame is waited for: two images for its vertex buffers to cycle over are plenty.
        auto uiBackend = render::UiBackend::start(gpu, {target.renderPass(), VK_SAMPLE_COUNT_1_BIT, 2, 2});

        auto drawFrame = [&] {
            ImGui_ImplVulkan_NewFrame();
            ImGui::NewFrame();
            if (withUi) {
                drawGuidePanel(guide, float(panel), float(height));
                drawDeviceLabels(labels);
            }
            // The panel's background as the session clears it (WindowTarget's backdrops).
            const std::vector<render::Backdrop> backdrops = {sidePanelBackdrop(float(panel), float(height))};
            ImGui::Render();
            const render::Renderer::Prepared mirrorView = mirror.value()->prepare(mirrorShot.scene, mirrorShot.camera);
            const render::Renderer::Prepared topView =
                withTop ? top.value()->prepare(topShot.scene, topShot.camera) : render::Renderer::Prepared{};
            gpu.submitAndWait([&](VkCommandBuffer cmd) {
                render::beginScenePass(cmd, target.renderPass(), target.framebuffer(), {width, height},
                                       render::kBackground);
                if (withUi) render::recordBackdrops(cmd, backdrops, {width, height});
                mirror.value()->recordArea(cmd, pipelines, mirrorView, mainArea);
                // The top-view screen over the mirror view, as WindowTarget::drawFrame draws a
                // later view: its rectangle cleared first.
                if (withTop) {
                    VkClearAttachment clear[2]{};
                    clear[0].aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
                    clear[0].colorAttachment = 0;
                    clear[0].clearValue.color = render::kPanelColour;
                    clear[1].aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
                    clear[1].clearValue.depthStencil = {1.0f, 0};
                    const VkClearRect rect{topArea, 0, 1};
                    vkCmdClearAttachments(cmd, 2, clear, 1, &rect);
                    top.value()->recordArea(cmd, pipelines, topView, topArea);
                }
                ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
                vkCmdEndRenderPass(cmd);
                if (readback) target.recordReadback(cmd);
            });
        };
        try {
            drawFrame();  // warm: pipelines compiled, memory touched
            render::checkUiResult("ImGui_ImplVulkan");
            std::vector<double> ms;
            const double cpuFirst = cpuMs();
            const auto first = std::chrono::steady_clock::now();
            for (int i = 0; i < frames; ++i) {
                const auto start = std::chrono::steady_clock::now();
                drawFrame();
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            }
            const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - first).count();
            const double cpu = cpuMs() - cpuFirst;
            render::checkUiResult("ImGui_ImplVulkan_RenderDrawData");
            std::sort(ms.begin(), ms.end());
            std::printf("full-frame-benchmark: %s, %ux%u, single-sampled, %d frames: mirror view, top-view screen "
                        "%ux%u, ImGui panel %u px; timed to the fence%s, not presented\n",
                        gpu.deviceName().c_str(), width, height, frames, side, side, panel,
                        readback ? ", picture read back to the host" : ", no readback");
            if (!withTop || !withUi || !withMirror || !withAvatar)
                std::printf("  without:%s%s%s%s (not the goal's frame)\n", withTop ? "" : " top-view screen",
                            withUi ? "" : " UI", withMirror ? "" : " mirror", withAvatar ? "" : " avatar");
            std::printf("  median %.2f ms, mean %.2f ms a frame; processor time %.2f ms a frame, all threads; "
                        "fastest tenth under %.2f ms\n",
                        ms[ms.size() / 2], total / frames, cpu / frames, ms[ms.size() / 10]);
            if (!png.empty()) {  // one more frame, read back, to see what was timed
                readback = true;
                drawFrame();
                writeFileAtomically(png, render::encodePng(target.read()));
                std::printf("  the frame: %s\n", png.c_str());
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "full-frame-benchmark: %s\n", e.what());
            status = 1;
        }
        gpu.waitIdle();
        uiBackend.reset();
        ImGui::DestroyContext();
    }
    const int problems = gpu.validation().warningsAndErrors();
    if (problems) {
        std::fprintf(stderr, "full-frame-benchmark: %d validation warnings or errors\n", problems);
        for (const std::string& m : gpu.validation().messages()) std::fprintf(stderr, "  %s\n", m.c_str());
        return 1;
    }
    return status;
}
