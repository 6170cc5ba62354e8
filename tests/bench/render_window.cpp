// render-window [--frames N] [--width W --height H] [--view mirror|top|first-person] [--samples 1|4]
//               [--start T] [--validation]
// The renderer in a window with Dear ImGui on top: a simulated user (seed 1) calibrated and
// replayed from its calibration recording in a loop, SA_male fitted to them; the panel picks
// the view and shows the frame time. With --frames N it closes after N frames and prints the
// median frame time: run under `xvfb-run -a -s "-screen 0 1920x1080x24"` at 1280x720 that is
// the figure to set beside ENVIRONMENT.md's vkcube (about 17 ms a frame, 2 cores).
// While the replay is in step 2, the calibration flow runs alongside it and the window shows
// its captured points and the spheres fitted so far (Fig. 5), growing as points arrive;
// --start 0 replays from the beginning (the default starts a few seconds before the walk-in).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "avatar_source.h"
#include "calibration_flow.h"
#include "recorded_moment.h"
#include "simulation.h"
#include "stage_scene.h"
#include "window_target.h"

using namespace fa;

int main(int argc, char** argv) {
    int frames = 0, width = 1280, height = 720;
    int view = 0;  // render::View
    bool validation = false;
    int samples = 1;  // the window's multisampling (WindowTarget::build)
    double startAt = -1;  // seconds into the recording; < 0: a few seconds before the walk-in
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
        else if (a == "--width" && i + 1 < argc) width = std::atoi(argv[++i]);
        else if (a == "--height" && i + 1 < argc) height = std::atoi(argv[++i]);
        else if (a == "--view" && i + 1 < argc) {
            const std::string v = argv[++i];
            view = v == "top" ? int(render::View::Top) : v == "first-person" ? int(render::View::FirstPerson) : 0;
        } else if (a == "--samples" && i + 1 < argc) samples = std::atoi(argv[++i]);
        else if (a == "--start" && i + 1 < argc) startAt = std::atof(argv[++i]);
        else if (a == "--validation") validation = true;
        else {
            std::fprintf(stderr, "usage: render-window [--frames N] [--width W --height H] "
                                 "[--view mirror|top|first-person] [--samples 1|4] [--start T] [--validation]\n");
            return 2;
        }
    }
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    const Profile profile = calibrateRecording(sim.recording, {});
    const Avatar avatar = resolveAvatar("SA_male");
    const double duration = sim.recording.frames.back().time;

    if (!glfwInit()) {
        std::fprintf(stderr, "render-window: no window system (glfwInit failed; no DISPLAY?)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(width, height, "fitted-avatars", nullptr, nullptr);
    int status = 0;
    if (!window) {
        std::fprintf(stderr, "render-window: glfwCreateWindow failed\n");
        glfwTerminate();
        return 1;
    }
    {
        auto context = render::GpuContextBuilder()
                           .requestValidation(validation)
                           .presentTo(render::windowInstanceExtensions(), render::glfwPresentSupport())
                           .build();
        if (!context) {
            std::fprintf(stderr, "render-window: %s\n", context.error().c_str());
            return 1;
        }
        auto renderer = render::Renderer::build(*context.value(), 64, 64);
        auto target = renderer ? render::WindowTarget::build(*context.value(), window, true,
                                                               VkSampleCountFlagBits(samples))
                               : render::Built<std::unique_ptr<render::WindowTarget>>::fail(renderer.error());
        if (!target) {
            std::fprintf(stderr, "render-window: %s\n", target.error().c_str());
            return 1;
        }
        renderer.value()->setAvatar(avatar);
        std::vector<double> ms;
        const auto start = std::chrono::steady_clock::now();
        auto last = start;
        float averageMs = 0;
        // The walk-in is near the end: start a few seconds before it.
        const double offset = startAt >= 0 ? startAt : std::max(0.0, duration - 6.0);
        // The flow, fed the recording's frames up to the replay's time, made again when the
        // replay loops: what it has captured is what the user would see during step 2.
        std::unique_ptr<CalibrationFlow> flow;
        size_t fed = 0, events = 0;
        double lastT = 1e300;
        while (!glfwWindowShouldClose(window) && (frames <= 0 || int(ms.size()) < frames)) {
            glfwPollEvents();
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const double t = std::fmod(offset + elapsed, duration);
            RecordedMoment moment =
                recordedMoment(sim.recording, "simulation", profile, "profile", avatar, "SA_male", t);
            int w = 0, h = 0;
            glfwGetFramebufferSize(window, &w, &h);
            if (t < lastT) {
                flow = std::make_unique<CalibrationFlow>(sim.recording.devices, sim.recording.wristOffset,
                                                         CalibrationOptions{});
                fed = events = 0;
            }
            lastT = t;
            // In calibrateRecording's order: the events before a frame, then the frame.
            const std::vector<RecordingEvent>& ev = sim.recording.events;
            for (; fed < sim.recording.frames.size() && sim.recording.frames[fed].time <= t; ++fed) {
                for (; events < ev.size() && ev[events].time < sim.recording.frames[fed].time; ++events)
                    flow->addEvent(ev[events]);
                if (!flow->done()) flow->addFrame(sim.recording.frames[fed]);
            }
            render::Shot shot = render::stageShot(moment.devices, moment.facing, std::move(moment.palette),
                                                  render::View(view), double(std::max(w, 1)) / std::max(h, 1));
            auto show = [&](const SphereCapture& c, BodyPart device) {
                const glm::vec3 colour = render::roleColour(device);
                const bool headset = device == BodyPart::Head;
                shot.scene.capturedPoints.push_back({c.capturedPoints(), colour, headset});
                if (c.fit() && c.fit()->radius > 0) shot.scene.fittedSpheres.push_back({c.fit()->centre, c.fit()->radius, colour, headset});
            };
            if (flow->step() == CalibrationStep::ArmCircles) {
                show(flow->shoulderCapture(true), BodyPart::LeftHand);
                show(flow->shoulderCapture(false), BodyPart::RightHand);
            } else if (flow->step() == CalibrationStep::HeadRotations) {
                show(flow->neckCapture(), BodyPart::Head);
            }
            target.value()->beginUi();
            ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
            ImGui::Begin("fitted-avatars");
            ImGui::Text("%s", context.value()->deviceName().c_str());
            ImGui::Text("t = %.2f s, %.2f ms a frame", t, averageMs);
            ImGui::Text("%s", flow->status().c_str());
            ImGui::RadioButton("mirror", &view, int(render::View::Mirror));
            ImGui::SameLine();
            ImGui::RadioButton("first person", &view, int(render::View::FirstPerson));
            ImGui::SameLine();
            ImGui::RadioButton("top", &view, int(render::View::Top));
            ImGui::End();
            if (!target.value()->drawFrame(*renderer.value(), shot.scene, shot.camera, {uint32_t(w), uint32_t(h)})) {
                glfwWaitEventsTimeout(0.05);  // minimised: wait rather than spin
                continue;
            }
            const auto now = std::chrono::steady_clock::now();
            ms.push_back(std::chrono::duration<double, std::milli>(now - last).count());
            last = now;
            averageMs = 0.9f * averageMs + 0.1f * float(ms.back());
        }
        if (frames > 0 && ms.size() > 1) {
            std::vector<double> sorted(ms.begin() + 1, ms.end());  // the first includes setting up
            std::sort(sorted.begin(), sorted.end());
            std::printf("render-window: %s, %dx%d, %zu frames, median %.2f ms a frame (scene posed, drawn, UI, presented)\n",
                        context.value()->deviceName().c_str(), width, height, sorted.size(), sorted[sorted.size() / 2]);
        }
        if (context.value()->validation().warningsAndErrors() > 0) {
            for (const std::string& m : context.value()->validation().messages()) std::fprintf(stderr, "%s\n", m.c_str());
            status = 1;
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}
