#include "desktop_session.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <optional>
#include <string>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "avatar_coupling.h"
#include "recorded_moment.h"
#include "session_pictures.h"
#include "stage_scene.h"
#include "vk_check.h"
#include "window_target.h"

namespace fa {
namespace {

bool fastPace() {
    const char* v = std::getenv("FITTED_AVATARS_SIM_PACE");
    return v && std::strcmp(v, "fast") == 0;
}

// What the window shows of the avatar: nothing while calibrating, the fitted avatar waiting
// at the walk-in spot once step 2 has ended, the avatar on the user after the walk-in.
struct AvatarShown {
    std::optional<Profile> fitted;    // steps 1-2's profile with step 3 and 4 (after the walk-in)
    std::vector<glm::mat4> waiting;   // the waiting avatar's palette
    bool haveWaiting = false;
};

}  // namespace

int runDesktopSession(const GuidedSessionOptions& options, const CalibrationLog& print,
                      const std::function<int(const GuidedSessionResult&)>& save, const std::function<int()>& headless,
                      const Avatar& avatar, const std::string& avatarName) {
    if (!glfwInit()) {
        std::printf("fitted-avatars: no display for the window (glfwInit failed); running headless instead\n");
        return headless();
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(1280, 720, "fitted-avatars: guided calibration", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        std::printf("fitted-avatars: no window could be opened; running headless instead\n");
        return headless();
    }
    int status = 0;
    bool finished = false;
    std::optional<GuidedSessionResult> result;
    {
        auto context = render::GpuContextBuilder()
                           .presentTo(render::windowInstanceExtensions(), render::glfwPresentSupport())
                           .build();
        auto renderer = context ? render::Renderer::build(*context.value(), 64, 64)
                                : render::Built<std::unique_ptr<render::Renderer>>::fail(context.error());
        auto target = renderer ? render::WindowTarget::build(*context.value(), window, true)
                               : render::Built<std::unique_ptr<render::WindowTarget>>::fail(renderer.error());
        if (!target) {
            std::fprintf(stderr, "fitted-avatars session: no Vulkan device for the window: %s\n", target.error().c_str());
            status = -1;
        } else {
            renderer.value()->setAvatar(avatar);
            std::deque<std::string> lines;
            GuidedSession session(options, [&](const std::string& line) {
                if (print) print(line);
                lines.push_back(line);
                if (lines.size() > 8) lines.pop_front();
            });
            std::printf("fitted-avatars: the guided session in a desktop window, with the simulated user\n");
            AvatarShown shown;
            int view = int(render::View::Mirror);
            std::optional<Pose> facing;
            const auto start = std::chrono::steady_clock::now();
            bool running = true;
            while (!glfwWindowShouldClose(window) && !finished) {
                glfwPollEvents();
                // The simulated user, in real time (or 20 samples a frame).
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                for (int k = 0; running && (fastPace() ? k < 20 : session.time() < wall); ++k) running = session.advance();
                if (!facing && !session.recording().frames.empty())
                    facing = session.devicesNow()[index(BodyPart::Head)];
                const CalibrationFlow& flow = session.flow();
                if (!shown.haveWaiting && flow.step() >= CalibrationStep::WalkIn) {
                    shown.waiting = waitingAtSpot(avatar, flow.profile(), session.recording().walkinSpot);
                    shown.haveWaiting = true;
                }
                if (!shown.fitted && flow.done()) {
                    Profile p = flow.profile();
                    coupleAvatar(p, avatar.skeleton, avatarName, ScalingMethod::Fitted, WalkinMode::Measured);
                    shown.fitted = std::move(p);
                }
                PerBodyPart<Pose> devices = session.devicesNow();
                std::vector<glm::mat4> palette;
                if (shown.fitted) {
                    render::RecordedMoment m = render::recordedMoment(session.recording(), "the session's recording",
                                                                      *shown.fitted, "the session's profile", avatar,
                                                                      avatarName, session.time());
                    palette = std::move(m.palette);
                    devices = m.devices;
                } else if (shown.haveWaiting) {
                    palette = shown.waiting;
                }
                int w = 0, h = 0;
                glfwGetFramebufferSize(window, &w, &h);
                const render::Shot shot = render::stageShot(devices, facing.value_or(devices[index(BodyPart::Head)]),
                                                            std::move(palette), render::View(view),
                                                            double(std::max(w, 1)) / std::max(h, 1));
                target.value()->beginUi();
                ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
                ImGui::SetNextWindowSize(ImVec2(560, 300), ImGuiCond_FirstUseEver);
                ImGui::Begin("calibration");
                ImGui::TextWrapped("%s", sessionPromptText(session.prompt()));
                if (session.paused())
                    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "paused: %s not tracked", session.pausedFor().c_str());
                ImGui::Text("%.1f s   %s", session.time(), flow.status().c_str());
                ImGui::RadioButton("mirror", &view, int(render::View::Mirror));
                ImGui::SameLine();
                ImGui::RadioButton("top", &view, int(render::View::Top));
                ImGui::Separator();
                for (const std::string& l : lines) ImGui::TextWrapped("%s", l.c_str());
                ImGui::End();
                if (!target.value()->drawFrame(*renderer.value(), shot.scene, shot.camera, {uint32_t(w), uint32_t(h)}))
                    glfwWaitEventsTimeout(0.05);  // minimised
                if (!running) {
                    result = session.finish();
                    finished = true;
                }
            }
            if (!finished) std::printf("fitted-avatars: the window was closed before calibration ended; nothing saved\n");
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    if (status == -1) {
        std::printf("fitted-avatars: running headless instead\n");
        return headless();
    }
    if (!result) return 1;
    return save(*result);
}

}  // namespace fa
