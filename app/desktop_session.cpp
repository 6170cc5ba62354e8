#include "desktop_session.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app_environment.h"
#include "avatar_source.h"
#include "desktop_chooser.h"
#include "desktop_panel.h"
#include "desktop_session_state.h"
#include "desktop_window.h"
#include "error.h"
#include "profile_adjustment.h"
#include "profile_io.h"
#include "session_with_profile.h"
#include "stage_scene.h"
#include "text.h"

namespace fa {
namespace {

constexpr int kFramesAfterCalibration = 8;    // FITTED_AVATARS_DESKTOP_EXIT=calibrated, or =exercises after them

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

// A session begun from a saved profile: the profile, and the file Save rewrites.
struct FromProfile {
    const Profile* profile = nullptr;
    std::filesystem::path file;
};

// The test hooks the window reads before it opens (app/README.md, "The desktop session"), so
// that a bad one is named first.
struct WindowHooks {
    bool fast = false;                 // FITTED_AVATARS_SIM_PACE=fast
    bool exitWhenCalibrated = false;   // FITTED_AVATARS_DESKTOP_EXIT=calibrated
    bool exitAfterExercises = false;   // FITTED_AVATARS_DESKTOP_EXIT=exercises
    std::optional<std::string> redo;   // FITTED_AVATARS_DESKTOP_REDO=STEP: once calibrated, as if clicked
    bool adjust = false;               // FITTED_AVATARS_DESKTOP_ADJUST: once calibrated, moved and saved
};

WindowHooks readWindowHooks(const FromProfile* from) {
    WindowHooks h;
    h.fast = appHook(AppHook::SimPace) == "fast";
    h.exitWhenCalibrated = appHook(AppHook::DesktopExit) == "calibrated";
    h.exitAfterExercises = appHook(AppHook::DesktopExit) == "exercises";
    if (const std::string redo = appHook(AppHook::DesktopRedo); !redo.empty()) {
        const char* r = redo.c_str();
        if (!parseRedoStep(r))
            throw InputError(std::string("FITTED_AVATARS_DESKTOP_REDO: '") + r + "' is not a step (1, 2a, 2b, 2c or 4)");
        // The window redoes a step of the calibration it made and saved in DIR; a loaded
        // profile's step is redone by `session --profile P.json --redo STEP`.
        if (from)
            throw InputError(std::string("FITTED_AVATARS_DESKTOP_REDO: not with --profile (fitted-avatars session --profile ") +
                             from->file.string() + " --redo " + r + " redoes a step of it)");
        h.redo = r;
    }
    h.adjust = scriptedAdjustment().has_value();
    return h;
}

// The window's calls for both: save each calibration as it ends, or run headless instead.
struct WindowCalls {
    const std::function<int(const GuidedSessionResult&, const Avatar&, const std::string&)>& save;
    const std::function<int()>& headless;
};

// What one frame draws: the mirror filling the window right of the panel, the top-view screen
// in its corner once the roles are known.
struct WindowViews {
    float panel = 0;             // the side panel's width, pixels
    VkRect2D main{}, topArea{};  // the mirror's, right of the panel; the top-view screen's
    bool posed = false;          // the roles known: the devices and the avatar are drawn
    PerBodyPart<Pose> devices{};
    render::Shot mirrorShot, topShot;
    std::vector<render::WindowTarget::View> views;
};

// The window's loop for both: a calibration (from == null), or the exercises from a profile.
// One method a step of each frame; the state they share is the members.
class WindowRun {
public:
    WindowRun(DesktopWindow& desktop, const GuidedSessionOptions& options, const CalibrationLog& print,
              const WindowCalls& calls, const Avatar& avatar, const std::string& avatarName,
              const std::filesystem::path& out, const FromProfile* from, VmcSessionStream& vmc, WindowHooks hooks);
    // Until the window is closed (or a hook closes it); the session's status.
    int run();

private:
    void advance(double clock);
    void redoneAdjustment();
    void buildViews(const WindowLayout& layout, double clock, WindowViews& v);
    std::optional<std::string> sidePanel(double clock, const WindowViews& v, const VkExtent2D& fb);
    void deviceLabels(const WindowViews& v) const;
    void redo(const std::string& step, double clock);
    bool hookCloses();
    void report() const;

    DesktopWindow& desktop_;
    const GuidedSessionOptions& options_;
    const CalibrationLog& print_;
    const WindowCalls& calls_;
    const std::filesystem::path& out_;
    const FromProfile* from_;
    VmcSessionStream& vmc_;
    WindowHooks hooks_;
    // Where Save writes the fine adjustment: the profile this window saved, or the one loaded.
    const std::filesystem::path profileFile_;
    AvatarChooserPanel chooser_;
    bool chosen_ = false;
    // A step redone: the profile it is redone of, where the session's options point.
    std::unique_ptr<Profile> previous_;
    std::unique_ptr<DesktopSessionState> session_;
    std::optional<GuidedSessionResult> result_;
    int status_ = 1;
    double startedAt_ = 0;  // the simulated user's clock starts when the avatar is chosen
    int afterCalibration_ = 0, afterExercises_ = 0;
    std::vector<double> frameMs_;  // each presented frame, for the figure printed at the end
};

WindowRun::WindowRun(DesktopWindow& desktop, const GuidedSessionOptions& options, const CalibrationLog& print,
                     const WindowCalls& calls, const Avatar& avatar, const std::string& avatarName,
                     const std::filesystem::path& out, const FromProfile* from, VmcSessionStream& vmc, WindowHooks hooks)
    : desktop_(desktop), options_(options), print_(print), calls_(calls), out_(out), from_(from), vmc_(vmc),
      hooks_(std::move(hooks)), profileFile_(from ? from->file : out / "profile.json"),
      chooser_(avatarName, avatar, hooks_.fast ? 3 * kFastPaceSecondsPerFrame : 10.0) {
    const AvatarChoice& choice = chooser_.choice();
    session_ = from ? std::make_unique<DesktopSessionState>(options, *from->profile, choice.avatar(), choice.name(), print)
                    : std::make_unique<DesktopSessionState>(options, choice.avatar(), choice.name(), print);
}

// The simulated user up to the clock; the calibration's end saved the moment it comes, then
// the exercises.
void WindowRun::advance(double clock) {
    if (!chosen_) {
        session_->advanceTo(0.0);  // the first sample: where the user stands, for the mirror
        return;
    }
    if (session_->advanceTo(clock - startedAt_) || result_) return;
    const AvatarChoice& choice = chooser_.choice();
    result_ = session_->finish();
    status_ = calls_.save(*result_, choice.avatar(), choice.name());  // saved the moment calibration ends
    std::fflush(stdout);
    session_->startExercises(*result_);
    redoneAdjustment();
}

// A step redone: the profile's fine adjustment made again on what was measured anew, as
// `session --redo` makes it (carryAdjustment's rule).
void WindowRun::redoneAdjustment() {
    if (!previous_ || !previous_->adjustments || previous_->adjustments->change == AdjustmentChange{}) return;
    const AdjustmentChange& change = previous_->adjustments->change;
    if (const auto fault = findAdjustmentFault(change, result_->profile.measurements)) {
        std::printf("warning: the fine adjustment is not made again: adjustments.%s: %s; the profile is as measured\n",
                    fault->field.c_str(), fault->message.c_str());
    } else if (session_->adjust(change); !(session_->adjustment() == change)) {
        // The avatar could not be fitted so (adjust kept the note): as measured.
        std::printf("warning: the fine adjustment is not made again: %s; the profile is as measured\n",
                    session_->guide().adjustment ? session_->guide().adjustment->note.c_str() : "");
    } else {
        std::printf("fine adjustment made again on the new measurements: %s\n", describeChange(change).c_str());
        session_->saveAdjustment(out_ / "profile.json");
    }
    std::fflush(stdout);
}

void WindowRun::buildViews(const WindowLayout& layout, double clock, WindowViews& v) {
    const VkExtent2D& fb = layout.framebuffer;
    v.panel = layout.panel;
    std::vector<glm::mat4> palette;
    v.posed = session_->poseNow(v.devices, palette);
    if (chosen_) session_->streamTo(vmc_, clock);
    else vmc_.status(clock, VmcCalibrationState::Uncalibrated, true);  // the chooser, before step 1
    if (!v.posed)  // before the T-pose press: the room and the mirror, from the HMD
        for (Pose& d : v.devices) d = session_->facing();
    v.main = layout.main;
    v.mirrorShot = render::stageShot(v.devices, session_->facing(), palette, render::View::Mirror,
                                     double(v.main.extent.width) / v.main.extent.height);
    if (!v.posed) v.mirrorShot.scene.devices.clear();
    session_->addCaptures(v.mirrorShot.scene);
    session_->addProps(v.mirrorShot.scene);
    v.views = {{&desktop_.renderer(0), &v.mirrorShot.scene, v.mirrorShot.camera, v.main}};
    const uint32_t side = uint32_t(0.36 * std::min(v.main.extent.width, v.main.extent.height));
    v.topArea = {{int32_t(fb.width) - int32_t(side) - 12, 12}, {side, side}};
    if (v.posed && fb.width > side + 24) {
        v.topShot = render::stageShot(v.devices, session_->facing(), std::move(palette), render::View::Top, 1.0);
        session_->addCaptures(v.topShot.scene);
        session_->addProps(v.topShot.scene);
        v.views.push_back({&desktop_.renderer(1), &v.topShot.scene, v.topShot.camera, v.topArea});
    }
}

// The side panel: the avatar chooser before step 1, then the guide (and its redo and fine
// adjustment); the scripted adjustment and redo once calibrated; the questionnaire over the
// mirror. Returns the step to redo, if one was asked for.
std::optional<std::string> WindowRun::sidePanel(double clock, const WindowViews& v, const VkExtent2D& fb) {
    std::optional<std::string> redo;
    if (!chosen_) {
        const AvatarChooserPanel::Outcome in = chooser_.frame(clock, v.panel, float(fb.height));
        const AvatarChoice& choice = chooser_.choice();
        if (in.avatarChanged) {
            desktop_.renderer(0).setAvatar(choice.avatar());
            desktop_.renderer(1).shareAvatar(desktop_.renderer(0));  // one upload for both views
            session_->setAvatar(choice.avatar(), choice.name());
        }
        if (in.started) {
            chosen_ = true;
            startedAt_ = clock;
            std::printf("avatar: %s\n", choice.name().c_str());
            std::fflush(stdout);
        }
    } else {
        const GuideInput in = drawGuidePanel(session_->guide(), v.panel, float(fb.height));
        redo = in.redo;
        if (in.adjustment.changed) session_->adjust(*in.adjustment.changed);  // the mirror's avatar refitted
        if (in.adjustment.save) session_->saveAdjustment(profileFile_);
    }
    if (session_->calibrated() && std::exchange(hooks_.adjust, false)) {
        session_->adjust(*scriptedAdjustment(session_->adjustment()));  // the others where they stand
        session_->saveAdjustment(profileFile_);
    }
    if (session_->calibrated() && hooks_.redo) redo = std::exchange(hooks_.redo, std::nullopt);
    const float margin = 0.04f * float(v.main.extent.width);
    session_->questionnaire(float(v.main.offset.x) + margin, margin, float(v.main.extent.width) - 2 * margin,
                            float(v.main.extent.height) - 2 * margin, out_ / "questionnaire.csv");
    return redo;
}

// Each device's role where the mirror shows it, not under the top-view screen (nor over the
// questionnaire's text).
void WindowRun::deviceLabels(const WindowViews& v) const {
    if (!v.posed || session_->questionnaireShown()) return;
    std::vector<DeviceLabel> labels;
    for (int part = 0; part < kBodyPartCount; ++part) {
        glm::vec2 pixel;
        if (seenInMirror(v.mirrorShot.camera, *v.mirrorShot.scene.mirror, v.devices[part].position, v.main, pixel) &&
            !(v.views.size() > 1 && pixel.x >= float(v.topArea.offset.x) - 90 &&
              pixel.y <= float(v.topArea.offset.y + int32_t(v.topArea.extent.height)) + 10))
            labels.push_back({pixel, BodyPart(part)});
    }
    drawDeviceLabels(labels);
}

// The step again, the others kept (session --redo): from the profile just saved. The new
// session is made before the old one goes: a profile that does not fit the redo
// (GuidedSession throws) leaves the window's session as it was.
void WindowRun::redo(const std::string& step, double clock) {
    try {
        auto saved = std::make_unique<Profile>(readProfile(out_ / "profile.json"));
        GuidedSessionOptions again = options_;
        again.previous = saved.get();
        again.redo = parseRedoStep(step);
        const AvatarChoice& choice = chooser_.choice();
        auto next = std::make_unique<DesktopSessionState>(again, choice.avatar(), choice.name(), print_);
        std::printf("fitted-avatars: redoing step %s in the window\n", step.c_str());
        session_ = std::move(next);
        previous_ = std::move(saved);  // the old session, which pointed at the old one, is gone
        result_.reset();
        startedAt_ = clock;
        afterCalibration_ = afterExercises_ = 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "fitted-avatars session: cannot redo step %s: %s\n", step.c_str(), e.what());
    }
}

// FITTED_AVATARS_DESKTOP_EXIT: a few frames after the profile is saved or the exercises end,
// once no scripted redo or adjustment is still to come.
bool WindowRun::hookCloses() {
    const bool pending = hooks_.redo.has_value() || hooks_.adjust;
    if (result_ && hooks_.exitWhenCalibrated && !pending && ++afterCalibration_ >= kFramesAfterCalibration) return true;
    return hooks_.exitAfterExercises && !pending && session_->exercisesDone() &&
           ++afterExercises_ >= kFramesAfterCalibration;
}

void WindowRun::report() const {
    if (!result_ && from_)
        std::fprintf(stderr, "fitted-avatars session: the window was closed before the exercises began\n");
    else if (!result_)
        std::fprintf(stderr, "fitted-avatars session: the window was closed before calibration ended; nothing was saved\n");
    vmc_.summary();
    if (frameMs_.size() <= 2) return;
    // The whole frame (the simulated user, the flow, the solver, both views, the panel,
    // presented): the README's window figure. The first frame sets up.
    std::vector<double> sorted(frameMs_.begin() + 1, frameMs_.end());
    std::sort(sorted.begin(), sorted.end());
    std::printf("window: %s, %ux%u, %zu frames, median %.1f ms a frame\n", desktop_.context().deviceName().c_str(),
                desktop_.target().extent().width, desktop_.target().extent().height, sorted.size(),
                sorted[sorted.size() / 2]);
}

int WindowRun::run() {
    WindowClock clocks(hooks_.fast);
    auto last = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(desktop_.window())) {
        glfwPollEvents();
        const double clock = clocks.next();
        advance(clock);
        const WindowLayout layout = windowLayout(desktop_.window());
        const VkExtent2D& fb = layout.framebuffer;
        WindowViews v;
        buildViews(layout, clock, v);
        desktop_.target().beginUi();
        const std::optional<std::string> redoAsked = sidePanel(clock, v, fb);
        deviceLabels(v);
        if (!desktop_.target().drawFrame(v.views, fb, {sidePanelBackdrop(v.panel, float(fb.height))})) {
            glfwWaitEventsTimeout(0.05);  // minimised
        } else {
            const auto now = std::chrono::steady_clock::now();
            frameMs_.push_back(std::chrono::duration<double, std::milli>(now - last).count());
            last = now;
        }
        if (redoAsked) redo(*redoAsked, clock);
        if (hookCloses()) break;
    }
    report();
    vkDeviceWaitIdle(desktop_.context().device());
    return result_ ? status_ : 1;
}

// Opens the window and runs it; where it cannot be opened, the headless fallback instead.
int runWindow(const GuidedSessionOptions& options, const CalibrationLog& print, const WindowCalls& calls,
              const Avatar& avatar, const std::string& avatarName, const std::filesystem::path& out,
              const FromProfile* from, VmcSessionStream& vmc) {
    const VkExtent2D size = desktopWindowSize();
    WindowHooks hooks = readWindowHooks(from);
    int status = 1;
    bool fallBack = false;
    {
        // One renderer per view (a renderer holds one scene at a time): the mirror and the
        // top-view screen.
        DesktopWindow desktop(size, from ? "fitted-avatars: exercises with a saved profile" : "fitted-avatars: guided calibration", 2);
        fallBack = !desktop.openElseSay(from ? "running the headless profile session instead" : "running headless instead");
        if (!fallBack) {
            desktop.renderer(0).setAvatar(avatar);
            desktop.renderer(1).shareAvatar(desktop.renderer(0));
            if (from) {
                printLoadedProfile(*from->profile, from->file);
                std::printf("fitted-avatars: the exercises in a desktop window, the simulated user wearing the "
                            "profile's devices%s\n", hooks.fast ? " (fast pace)" : "");
            } else {
                std::printf("fitted-avatars: the guided session in a desktop window, with the simulated user%s\n",
                            hooks.fast ? " (fast pace)" : "");
            }
            std::fflush(stdout);
            status = WindowRun(desktop, options, print, calls, avatar, avatarName, out, from, vmc, std::move(hooks)).run();
        }
        if (desktop.close("fitted-avatars session") > 0) status = 1;
    }
    return fallBack ? calls.headless() : status;
}

}  // namespace

int runDesktopSession(const GuidedSessionOptions& options, const CalibrationLog& print,
                      const std::function<int(const GuidedSessionResult&, const Avatar&, const std::string&)>& save,
                      const std::function<int()>& headless, const Avatar& avatar, const std::string& avatarName,
                      const std::filesystem::path& out, VmcSessionStream& vmc) {
    return runWindow(options, print, {save, headless}, avatar, avatarName, out, nullptr, vmc);
}

int runDesktopProfileSession(const ProfileSessionOptions& o, const GuidedSessionOptions& user, const CalibrationLog& print,
                             VmcSessionStream& vmc) {
    const Profile profile = readProfile(o.profile);
    // The headless profile session has no stream (verb_session.cpp refuses --vmc for it).
    auto headless = [&] {
        if (vmc) std::printf("fitted-avatars: the headless profile session sends no VMC stream\n");
        return runProfileSession(o);
    };
    if (const std::optional<std::string> why = whyNoExercisesInWindow(profile, o.profile)) {
        std::printf("fitted-avatars: %s cannot go to the exercises in a window: %s; running the headless profile "
                    "session instead\n", o.profile.c_str(), why->c_str());
        std::fflush(stdout);
        return headless();
    }
    const Avatar avatar = resolveAvatar(o.avatarName);
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);  // questionnaire.csv goes there
    if (ec) throw InputError("cannot create '" + o.out.string() + "': " + ec.message());
    const FromProfile from{&profile, o.profile};
    // Nothing to save when the exercises begin (the profile is saved already): the avatar chosen
    // fitted, as the headless profile session prints it, and the adjustment the sliders start from.
    auto begin = [&](const GuidedSessionResult&, const Avatar& chosen, const std::string& name) {
        printFittedAvatar(profile, chosen.skeleton, name);
        if (profile.adjustments)
            std::printf("fine adjustment: the sliders start from %s's (%s)\n", o.profile.c_str(),
                        describeChange(profile.adjustments->change).c_str());
        return 0;
    };
    const std::function<int(const GuidedSessionResult&, const Avatar&, const std::string&)> save = begin;
    const std::function<int()> fallBack = headless;
    return runWindow(user, print, {save, fallBack}, avatar, o.avatarName, o.out, &from, vmc);
}

}  // namespace fa
