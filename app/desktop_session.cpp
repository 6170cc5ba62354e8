#include "desktop_session.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "avatar_coupling.h"
#include "calibration_flow.h"
#include "desktop_panel.h"
#include "error.h"
#include "plausibility.h"
#include "pose_solver.h"
#include "profile_io.h"
#include "recording_io.h"
#include "recording_playback.h"
#include "role_samples.h"
#include "simulation.h"
#include "skinning.h"
#include "stage_scene.h"
#include "touch_prompts.h"
#include "vk_check.h"
#include "window_target.h"

namespace fa {
namespace {

constexpr double kFastSecondsPerFrame = 0.2;  // FITTED_AVATARS_SIM_PACE=fast
constexpr int kFramesAfterCalibration = 8;    // FITTED_AVATARS_DESKTOP_EXIT=calibrated

bool envIs(const char* name, const char* value) {
    const char* v = std::getenv(name);
    return v && std::strcmp(v, value) == 0;
}

VkExtent2D windowSize() {
    const char* v = std::getenv("FITTED_AVATARS_WINDOW");
    if (!v || !*v) return {1280, 720};
    unsigned w = 0, h = 0;
    char extra = 0;
    if (std::sscanf(v, "%ux%u%c", &w, &h, &extra) != 2 || w < 160 || h < 120 || w > 8192 || h > 8192)
        throw InputError(std::string("FITTED_AVATARS_WINDOW: '") + v + "' is not WxH (160x120 to 8192x8192)");
    return {w, h};
}

// Where a device is seen in the mirror: its reflection, when the line from the eye to that
// reflection passes through the glass. Returns false when it does not show there.
bool seenInMirror(const render::Camera& camera, const render::Mirror& m, const Vec3& point, const VkRect2D& area,
                  glm::vec2& out_pixel) {
    const Vec3 image = Vec3(render::reflectionAbout(m) * glm::dvec4(point, 1.0));
    const Vec3 ray = image - camera.eye;
    const double along = glm::dot(m.normal, ray);
    if (std::abs(along) < 1e-9) return false;
    const double t = glm::dot(m.normal, m.centre - camera.eye) / along;
    if (t <= 0 || t >= 1) return false;
    const Vec3 onGlass = camera.eye + t * ray - m.centre;
    if (std::abs(glm::dot(onGlass, m.right())) > 0.5 * m.width || std::abs(onGlass.y) > 0.5 * m.height) return false;
    const glm::dvec3 p = render::projectToPixel(camera, image, int(area.extent.width), int(area.extent.height));
    if (p.z < 0 || p.z > 1) return false;
    out_pixel = {float(p.x) + area.offset.x, float(p.y) + area.offset.y};
    return true;
}

const char* instructionFor(CalibrationStep step) {
    switch (step) {
    case CalibrationStep::TPose:
        return "Face the mirror and stand straight, arms out to the sides, feet a little apart: a T-pose. "
               "Then press a trigger.";
    case CalibrationStep::ArmCircles:
        return "Circle both arms, straight, in big circles: forward, then backward. Keep your body still.";
    case CalibrationStep::HeadRotations:
        return "Keep your body still and turn your head: left and right, up and down, then in circles.";
    case CalibrationStep::LegSwings:
        return "Stand on one leg and swing the other, straight: forward and back, out and in, in circles. "
               "Then the other leg.";
    case CalibrationStep::WalkIn:
        return "Your fitted avatar stands at the spot on the top-view screen. Walk into it, stand in its "
               "T-pose, and press a trigger.";
    case CalibrationStep::Done:
        return "Calibrated: this is your body. Move freely in front of the mirror and follow the prompts. "
               "Close the window to end.";
    }
    return "";
}

const char* titleFor(CalibrationStep step) {
    switch (step) {
    case CalibrationStep::TPose: return "Step 1 of 4: T-pose";
    case CalibrationStep::ArmCircles: return "Step 2 of 4: arm circles";
    case CalibrationStep::HeadRotations: return "Step 2 of 4: head rotations";
    case CalibrationStep::LegSwings: return "Step 2 of 4: leg swings";
    case CalibrationStep::WalkIn: return "Steps 3 and 4: the fitted avatar, walk in";
    case CalibrationStep::Done: return "Embodiment exercises";
    }
    return "";
}

GuideProgress progressOf(const std::string& label, const SphereCapture& c) {
    return {label, c.progress(), c.missing()};
}

// The fitted avatar standing in its T-pose at the walk-in spot, waiting for the user (§3.4).
std::vector<glm::mat4> waitingAtSpot(const FittedSkeleton& fitted, const Avatar& avatar, const WalkinSpot& spot) {
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), Vec3(spot.x, 0.0, spot.z)) *
                             glm::mat4_cast(glm::angleAxis(glm::radians(spot.yawDeg), Vec3(0, 1, 0)));
    std::vector<glm::dmat4> world = modelTransforms(fitted.skeleton);
    for (glm::dmat4& j : world) j = place * j;
    std::vector<glm::mat4> palette;
    for (const glm::dmat4& j : skinningPalette(world, fitted, avatar.inverseBind)) palette.emplace_back(j);
    return palette;
}

class DesktopSession {
public:
    DesktopSession(const DesktopSessionOptions& o, const Simulation& calibration, const Simulation& exercise)
        : o_(o), calibration_(calibration), exercise_(exercise),
          flow_(calibration.recording.devices, calibration.recording.wristOffset, {},
                [this](const std::string& line) { say(line); }),
          playback_(calibration.recording, flow_), latest_(calibration.recording.devices.size()),
          touches_(1) {}

    // Plays the simulated user up to `time` (seconds) and returns the guide for the panel.
    void advanceTo(double time);
    bool calibrated() const { return fitted_.has_value(); }
    int exitStatus() const { return saved_ ? 0 : 1; }

    // The devices by role and the avatar's palette now; false before the roles are known.
    bool poseNow(PerBodyPart<Pose>& out_devices, std::vector<glm::mat4>& out_palette);
    const Pose& facing() const { return facing_; }
    GuideState guide() const;
    // Step 2 as Fig. 5 shows it: the points captured so far and the sphere fitted through them,
    // growing as they arrive (the hips' captures are in the root tracker's frame: not drawn).
    void addCaptures(render::RenderScene& scene) const;

private:
    void say(const std::string& line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);  // a window is watched live: each step's line as it passes
        log_.push_back(line);
        if (log_.size() > 5) log_.pop_front();
    }
    void finishCalibration();

    const DesktopSessionOptions& o_;
    const Simulation& calibration_;
    const Simulation& exercise_;
    CalibrationFlow flow_;
    RecordingPlayback playback_;
    std::vector<std::optional<Pose>> latest_;  // by recording device: its last pose
    std::deque<std::string> log_;
    Pose facing_{};
    bool haveFacing_ = false, tposeFacing_ = false, saved_ = false;
    double time_ = 0, calibratedAt_ = 0;
    std::optional<FittedSkeleton> waiting_;  // step 3's avatar, before the walk-in
    std::optional<FittedSkeleton> fitted_;   // coupled at the walk-in
    std::optional<PoseSolver> solver_;
    std::optional<RoleSamples> exercise_samples_;
    std::vector<glm::dmat4> world_;
    TouchPromptSequence touches_;
};

void DesktopSession::advanceTo(double time) {
    time_ = time;
    if (!flow_.done()) {
        const size_t before = playback_.framesFed();
        playback_.advanceTo(time);
        for (size_t k = before; k < playback_.framesFed(); ++k)
            for (const DeviceSample& s : calibration_.recording.frames[k].samples) latest_[s.device] = s.pose;
        if (playback_.atEnd()) playback_.finish();
        if (!haveFacing_) {
            for (size_t d = 0; d < latest_.size(); ++d)
                if (latest_[d] && calibration_.recording.devices[d].kind == DeviceKind::Hmd) {
                    facing_ = *latest_[d];
                    haveFacing_ = true;
                }
        }
        // From the T-pose on, the mirror stands where the user faced then (as in the step
        // pictures): the HMD as this frame's batch of samples left it, close to the press.
        if (!tposeFacing_ && flow_.identification()) {
            const std::optional<Pose>& hmd = latest_[flow_.identification()->device[index(BodyPart::Head)]];
            if (hmd) {
                facing_ = *hmd;
                tposeFacing_ = true;
            }
        }
        if (flow_.step() == CalibrationStep::WalkIn && !waiting_)
            waiting_ = fitSkeleton(o_.avatar->skeleton, flow_.profile(), ScalingMethod::Fitted);
        if (flow_.done()) finishCalibration();
        else if (playback_.atEnd())
            throw InputError("the simulated user's recording ended during " + flow_.status());
    }
}

void DesktopSession::finishCalibration() {
    Profile profile = flow_.profile();
    auto print = [this](const std::string& line) { say(line); };
    fitted_ = coupleAvatar(profile, o_.avatar->skeleton, o_.avatarName, ScalingMethod::Fitted, WalkinMode::Measured, print);
    writeProfile(o_.out / "profile.json", profile);  // saved the moment calibration ends
    saved_ = true;
    for (const PlausibilityWarning& w : checkPlausibility(profile))
        say("warning: " + w.message + "; repeat step " + w.repeatStep);
    say("profile saved: " + (o_.out / "profile.json").string());
    solver_.emplace(*fitted_, *profile.offsets, profile, calibration_.recording.wristOffset);
    exercise_samples_ = samplesByRole(exercise_.recording, profile, "the session's profile", "the free-movement script");
    // The free movement starts where that script puts the user: the mirror stands in front of
    // them there, as it stood in front of them for the calibration.
    facing_ = exercise_samples_->devices.front()[index(BodyPart::Head)];
    calibratedAt_ = time_;
}

bool DesktopSession::poseNow(PerBodyPart<Pose>& devices, std::vector<glm::mat4>& palette) {
    palette.clear();
    if (fitted_) {
        // The embodiment exercises: the simulated user's free movement, looped, drives the avatar.
        const RoleSamples& s = *exercise_samples_;
        const double span = s.times.back() - s.times.front();
        const double t = s.times.front() + std::fmod(std::max(0.0, time_ - calibratedAt_), std::max(span, 1e-3));
        size_t k = 0;
        while (k + 1 < s.times.size() && s.times[k + 1] <= t) ++k;
        devices = s.devices[k];
        solver_->solve(devices, world_);
        for (const glm::dmat4& j : skinningPalette(world_, *fitted_, o_.avatar->inverseBind)) palette.emplace_back(j);
        touches_.update(fitted_->skeleton, world_, time_);
        return true;
    }
    const auto& id = flow_.identification();
    if (!id) return false;
    for (int part = 0; part < kBodyPartCount; ++part) {
        const std::optional<Pose>& p = latest_[id->device[part]];
        if (!p) return false;
        devices[part] = *p;
    }
    if (waiting_) palette = waitingAtSpot(*waiting_, *o_.avatar, calibration_.recording.walkinSpot);
    return true;
}

void DesktopSession::addCaptures(render::RenderScene& scene) const {
    auto add = [&](const SphereCapture& c, BodyPart device) {
        const glm::vec3 colour = render::roleColour(device);
        const bool headset = device == BodyPart::Head;
        if (c.points() > 0) scene.capturedPoints.push_back({c.capturedPoints(), colour, headset});
        if (c.fit() && c.fit()->radius > 0) scene.fittedSpheres.push_back({c.fit()->centre, c.fit()->radius, colour, headset});
    };
    if (flow_.step() == CalibrationStep::ArmCircles) {
        add(flow_.shoulderCapture(true), BodyPart::LeftHand);
        add(flow_.shoulderCapture(false), BodyPart::RightHand);
    } else if (flow_.step() == CalibrationStep::HeadRotations) {
        add(flow_.neckCapture(), BodyPart::Head);
    }
}

GuideState DesktopSession::guide() const {
    GuideState g;
    const CalibrationStep step = flow_.step();
    g.title = titleFor(step);
    g.instruction = instructionFor(step);
    g.sessionSeconds = time_;
    if (!flow_.done()) g.status = flow_.status();
    if (step == CalibrationStep::ArmCircles) {
        g.progress.push_back(progressOf("left shoulder", flow_.shoulderCapture(true)));
        g.progress.push_back(progressOf("right shoulder", flow_.shoulderCapture(false)));
    } else if (step == CalibrationStep::HeadRotations) {
        g.progress.push_back(progressOf("neck", flow_.neckCapture()));
    } else if (step == CalibrationStep::LegSwings) {
        g.progress.push_back(progressOf("left hip", flow_.hipCapture(true)));
        g.progress.push_back(progressOf("right hip", flow_.hipCapture(false)));
    }
    if (const auto& id = flow_.identification())
        for (int part = 0; part < kBodyPartCount; ++part)
            g.roles.push_back(std::string(bodyPartName(BodyPart(part))) + ": '" +
                              calibration_.recording.devices[id->device[part]].id + "'");
    const FittedSkeleton* shown = fitted_ ? &*fitted_ : waiting_ ? &*waiting_ : nullptr;
    if (shown)
        for (const ChainReport& c : shown->chains) g.measurements.push_back({c.chain, c.fitted, c.original});
    if (fitted_) {
        g.touchPrompt = touches_.current().text;
        g.touchesDone = touches_.completed();
    }
    g.log.assign(log_.begin(), log_.end());
    return g;
}

struct GlfwSession {
    GLFWwindow* window = nullptr;
    ~GlfwSession() {
        if (window) glfwDestroyWindow(window);
        glfwTerminate();
    }
};

}  // namespace

std::optional<int> runDesktopSession(const DesktopSessionOptions& o) {
    if (!o.avatar) throw std::invalid_argument("runDesktopSession: no avatar");
    const VkExtent2D size = windowSize();
    const bool fast = envIs("FITTED_AVATARS_SIM_PACE", "fast");
    const bool exitWhenCalibrated = envIs("FITTED_AVATARS_DESKTOP_EXIT", "calibrated");
    const char* v = std::getenv("FA_VULKAN_VALIDATION");
    const bool validation = v && *v && std::strcmp(v, "0") != 0;

    if ((!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) || !glfwInit()) return std::nullopt;
    GlfwSession glfw;
    if (!glfwVulkanSupported()) return std::nullopt;
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfw.window = glfwCreateWindow(int(size.width), int(size.height), "fitted-avatars: guided calibration", nullptr, nullptr);
    if (!glfw.window) return std::nullopt;

    // The simulated user: the calibration script, then free movement for the exercises (the
    // same seed gives the same devices, so the profile's roles name them in both).
    const Simulation calibration = simulate(SimScript::Calibration, o.body, 1);
    const Simulation exercise = simulate(SimScript::Free, o.body, 1);
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) throw InputError("cannot create '" + o.out.string() + "': " + ec.message());
    writeRecording(o.out / "recording.csv", calibration.recording);

    auto context = render::GpuContextBuilder()
                       .requestValidation(validation)
                       .presentTo(render::windowInstanceExtensions(), render::glfwPresentSupport())
                       .build();
    if (!context) throw render::GpuError(context.error());
    int status = 1;
    {
        // One renderer per view (a renderer holds one scene at a time): the mirror and the
        // top-view screen. Their own pictures are never drawn, so they are tiny.
        auto mirror = render::Renderer::build(*context.value(), 16, 16);
        if (!mirror) throw render::GpuError(mirror.error());
        auto top = render::Renderer::build(*context.value(), 16, 16);
        if (!top) throw render::GpuError(top.error());
        mirror.value()->setAvatar(*o.avatar);
        top.value()->setAvatar(*o.avatar);
        auto target = render::WindowTarget::build(*context.value(), glfw.window, true);
        if (!target) throw render::GpuError(target.error());

        std::printf("fitted-avatars: the guided session in a window, with the simulated user%s\n",
                    fast ? " (fast pace)" : "");
        DesktopSession session(o, calibration, exercise);
        const auto start = std::chrono::steady_clock::now();
        long frame = 0;
        int afterCalibration = 0;
        while (!glfwWindowShouldClose(glfw.window)) {
            glfwPollEvents();
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            session.advanceTo(fast ? kFastSecondsPerFrame * double(frame) : wall);
            int w = 0, h = 0;
            glfwGetFramebufferSize(glfw.window, &w, &h);
            const VkExtent2D fb{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
            const float panel = std::min(0.34f * float(fb.width), 460.0f);

            PerBodyPart<Pose> devices;
            std::vector<glm::mat4> palette;
            const bool posed = session.poseNow(devices, palette);
            if (!posed) {  // before the T-pose press: the room and the mirror, from the HMD
                for (Pose& d : devices) d = session.facing();
            }
            const VkRect2D main{{int32_t(panel), 0}, {uint32_t(std::max(1.0f, float(fb.width) - panel)), std::max(fb.height, 1u)}};
            render::Shot mirrorShot = render::stageShot(devices, session.facing(), palette, render::View::Mirror,
                                                        double(main.extent.width) / main.extent.height);
            if (!posed) mirrorShot.scene.devices.clear();
            session.addCaptures(mirrorShot.scene);
            std::vector<render::WindowTarget::View> views = {{mirror.value().get(), &mirrorShot.scene, mirrorShot.camera, main}};
            render::Shot topShot;
            const uint32_t side = uint32_t(0.36 * std::min(main.extent.width, main.extent.height));
            const VkRect2D topArea{{int32_t(fb.width) - int32_t(side) - 12, 12}, {side, side}};
            if (posed && fb.width > side + 24) {
                topShot = render::stageShot(devices, session.facing(), std::move(palette), render::View::Top, 1.0);
                session.addCaptures(topShot.scene);
                views.push_back({top.value().get(), &topShot.scene, topShot.camera, topArea});
            }

            target.value()->beginUi();
            drawGuidePanel(session.guide(), panel, float(fb.height));
            if (posed) {
                std::vector<DeviceLabel> labels;
                for (int part = 0; part < kBodyPartCount; ++part) {
                    glm::vec2 pixel;
                    if (seenInMirror(mirrorShot.camera, *mirrorShot.scene.mirror, devices[part].position, main, pixel) &&
                        !(views.size() > 1 && pixel.x >= float(topArea.offset.x) - 90 &&
                          pixel.y <= float(topArea.offset.y + int32_t(topArea.extent.height)) + 10))
                        labels.push_back({pixel, BodyPart(part)});  // not under the top-view screen
                }
                drawDeviceLabels(labels);
            }
            if (!target.value()->drawFrame(views, fb)) glfwWaitEventsTimeout(0.05);  // minimised
            ++frame;
            if (session.calibrated() && exitWhenCalibrated && ++afterCalibration >= kFramesAfterCalibration) break;
        }
        if (!session.calibrated())
            std::fprintf(stderr, "fitted-avatars session: the window was closed before calibration ended; no profile "
                                 "was written (the recording is %s)\n", (o.out / "recording.csv").c_str());
        status = session.exitStatus();
        vkDeviceWaitIdle(context.value()->device());
    }
    if (context.value()->validation().warningsAndErrors() > 0) {
        for (const std::string& m : context.value()->validation().messages()) std::fprintf(stderr, "%s\n", m.c_str());
        std::fprintf(stderr, "fitted-avatars session: %d Vulkan validation warnings or errors\n",
                     int(context.value()->validation().warningsAndErrors()));
        status = 1;
    }
    return status;
}

}  // namespace fa
