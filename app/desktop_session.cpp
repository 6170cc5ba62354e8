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

constexpr double kFastSecondsPerFrame = 0.2;  // FITTED_AVATARS_SIM_PACE=fast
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

// The window's loop for both: a calibration (from == null), or the exercises from a profile.
int runWindow(const GuidedSessionOptions& options, const CalibrationLog& print,
              const std::function<int(const GuidedSessionResult&, const Avatar&, const std::string&)>& save,
              const std::function<int()>& headless, const Avatar& avatar, const std::string& avatarName,
              const std::filesystem::path& out, const FromProfile* from, VmcSessionStream& vmc) {
    const VkExtent2D size = desktopWindowSize();
    const bool fast = appHook(AppHook::SimPace) == "fast";
    const bool exitWhenCalibrated = appHook(AppHook::DesktopExit) == "calibrated";
    const bool exitAfterExercises = appHook(AppHook::DesktopExit) == "exercises";
    // FITTED_AVATARS_DESKTOP_REDO=STEP: once calibrated, redo that step as if it were clicked.
    std::optional<std::string> scriptedRedo;
    if (const std::string redo = appHook(AppHook::DesktopRedo); !redo.empty()) {
        const char* r = redo.c_str();
        if (!parseRedoStep(r))
            throw InputError(std::string("FITTED_AVATARS_DESKTOP_REDO: '") + r + "' is not a step (1, 2a, 2b, 2c or 4)");
        // The window redoes a step of the calibration it made and saved in DIR; a loaded
        // profile's step is redone by `session --profile P.json --redo STEP`.
        if (from)
            throw InputError(std::string("FITTED_AVATARS_DESKTOP_REDO: not with --profile (fitted-avatars session --profile ") +
                             from->file.string() + " --redo " + r + " redoes a step of it)");
        scriptedRedo = r;
    }
    // FITTED_AVATARS_DESKTOP_ADJUST=KEY=METRES[,...]: once calibrated, those sliders moved and
    // Save; read now so that a bad one is named before the window opens.
    bool scriptedAdjust = scriptedAdjustment().has_value();

    std::optional<GuidedSessionResult> result;
    int status = 1;
    bool fallBack = false;
    {
        // One renderer per view (a renderer holds one scene at a time): the mirror and the
        // top-view screen.
        DesktopWindow desktop(size, from ? "fitted-avatars: exercises with a saved profile" : "fitted-avatars: guided calibration", 2);
        fallBack = !desktop.openElseSay(from ? "running the headless profile session instead" : "running headless instead");
        if (!fallBack) {
            render::Renderer& mirror = desktop.renderer(0);
            render::Renderer& top = desktop.renderer(1);
            render::WindowTarget& target = desktop.target();
            mirror.setAvatar(avatar);
            top.setAvatar(avatar);
            if (from) {
                printLoadedProfile(*from->profile, from->file);
                std::printf("fitted-avatars: the exercises in a desktop window, the simulated user wearing the "
                            "profile's devices%s\n", fast ? " (fast pace)" : "");
            } else {
                std::printf("fitted-avatars: the guided session in a desktop window, with the simulated user%s\n",
                            fast ? " (fast pace)" : "");
            }
            std::fflush(stdout);
            // Where Save writes the fine adjustment: the profile this window saved, or the one loaded.
            const std::filesystem::path profileFile = from ? from->file : out / "profile.json";
            AvatarChooserPanel chooser(avatarName, avatar, fast ? 3 * kFastSecondsPerFrame : 10.0);
            const AvatarChoice& choice = chooser.choice();
            bool chosen = false;
            // A step redone: the profile it is redone of, where the session's options point.
            std::unique_ptr<Profile> previous;
            auto session = from ? std::make_unique<DesktopSessionState>(options, *from->profile, choice.avatar(), choice.name(), print)
                                : std::make_unique<DesktopSessionState>(options, choice.avatar(), choice.name(), print);
            const auto start = std::chrono::steady_clock::now();
            long frame = 0;
            double startedAt = 0;  // the simulated user's clock starts when the avatar is chosen
            int afterCalibration = 0, afterExercises = 0;
            std::vector<double> frameMs;  // each presented frame, for the figure printed at the end
            auto last = start;
            while (!glfwWindowShouldClose(desktop.window())) {
                glfwPollEvents();
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                const double clock = fast ? kFastSecondsPerFrame * double(frame) : wall;
                if (!chosen) {
                    session->advanceTo(0.0);  // the first sample: where the user stands, for the mirror
                } else if (!session->advanceTo(clock - startedAt) && !result) {
                    result = session->finish();
                    status = save(*result, choice.avatar(), choice.name());  // saved the moment calibration ends
                    std::fflush(stdout);
                    session->startExercises(*result);
                    // A step redone: the profile's fine adjustment made again on what was
                    // measured anew, as `session --redo` makes it (carryAdjustment's rule).
                    if (previous && previous->adjustments && !(previous->adjustments->change == AdjustmentChange{})) {
                        const AdjustmentChange& change = previous->adjustments->change;
                        if (const auto fault = findAdjustmentFault(change, result->profile.measurements)) {
                            std::printf("warning: the fine adjustment is not made again: adjustments.%s: %s; the "
                                        "profile is as measured\n",
                                        fault->field.c_str(), fault->message.c_str());
                        } else if (session->adjust(change); !(session->adjustment() == change)) {
                            // The avatar could not be fitted so (adjust kept the note): as measured.
                            std::printf("warning: the fine adjustment is not made again: %s; the profile is as "
                                        "measured\n",
                                        session->guide().adjustment ? session->guide().adjustment->note.c_str() : "");
                        } else {
                            std::printf("fine adjustment made again on the new measurements: %s\n",
                                        describeChange(change).c_str());
                            session->saveAdjustment(out / "profile.json");
                        }
                        std::fflush(stdout);
                    }
                }
                int w = 0, h = 0;
                glfwGetFramebufferSize(desktop.window(), &w, &h);
                const VkExtent2D fb{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
                const float panel = std::min(0.34f * float(fb.width), 460.0f);

                PerBodyPart<Pose> devices;
                std::vector<glm::mat4> palette;
                const bool posed = session->poseNow(devices, palette);
                if (chosen) session->streamTo(vmc, clock);
                else vmc.status(clock, VmcCalibrationState::Uncalibrated, true);  // the chooser, before step 1
                if (!posed)  // before the T-pose press: the room and the mirror, from the HMD
                    for (Pose& d : devices) d = session->facing();
                const VkRect2D main{{int32_t(panel), 0},
                                    {uint32_t(std::max(1.0f, float(fb.width) - panel)), std::max(fb.height, 1u)}};
                render::Shot mirrorShot = render::stageShot(devices, session->facing(), palette, render::View::Mirror,
                                                            double(main.extent.width) / main.extent.height);
                if (!posed) mirrorShot.scene.devices.clear();
                session->addCaptures(mirrorShot.scene);
                session->addProps(mirrorShot.scene);
                std::vector<render::WindowTarget::View> views = {
                    {&mirror, &mirrorShot.scene, mirrorShot.camera, main}};
                render::Shot topShot;
                const uint32_t side = uint32_t(0.36 * std::min(main.extent.width, main.extent.height));
                const VkRect2D topArea{{int32_t(fb.width) - int32_t(side) - 12, 12}, {side, side}};
                if (posed && fb.width > side + 24) {
                    topShot = render::stageShot(devices, session->facing(), std::move(palette), render::View::Top, 1.0);
                    session->addCaptures(topShot.scene);
                    session->addProps(topShot.scene);
                    views.push_back({&top, &topShot.scene, topShot.camera, topArea});
                }

                target.beginUi();
                std::optional<std::string> redo;
                if (!chosen) {
                    const AvatarChooserPanel::Outcome in = chooser.frame(clock, panel, float(fb.height));
                    if (in.avatarChanged) {
                        mirror.setAvatar(choice.avatar());
                        top.setAvatar(choice.avatar());
                        session->setAvatar(choice.avatar(), choice.name());
                    }
                    if (in.started) {
                        chosen = true;
                        startedAt = clock;
                        std::printf("avatar: %s\n", choice.name().c_str());
                        std::fflush(stdout);
                    }
                } else {
                    const GuideInput in = drawGuidePanel(session->guide(), panel, float(fb.height));
                    redo = in.redo;
                    if (in.adjustment.changed) session->adjust(*in.adjustment.changed);  // the mirror's avatar refitted
                    if (in.adjustment.save) session->saveAdjustment(profileFile);
                }
                if (session->calibrated() && std::exchange(scriptedAdjust, false)) {
                    session->adjust(*scriptedAdjustment(session->adjustment()));  // the others where they stand
                    session->saveAdjustment(profileFile);
                }
                if (session->calibrated() && scriptedRedo) redo = std::exchange(scriptedRedo, std::nullopt);
                const float margin = 0.04f * float(main.extent.width);
                session->questionnaire(float(main.offset.x) + margin, margin, float(main.extent.width) - 2 * margin,
                                      float(main.extent.height) - 2 * margin, out / "questionnaire.csv");
                if (posed && !session->questionnaireShown()) {  // the labels would lie over its text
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
                if (!target.drawFrame(views, fb, {sidePanelBackdrop(panel, float(fb.height))})) {
                    glfwWaitEventsTimeout(0.05);  // minimised
                } else {
                    const auto now = std::chrono::steady_clock::now();
                    frameMs.push_back(std::chrono::duration<double, std::milli>(now - last).count());
                    last = now;
                }
                ++frame;
                if (redo) {
                    // The step again, the others kept (session --redo): from the profile just saved.
                    // The new session is made before the old one goes: a profile that does not
                    // fit the redo (GuidedSession throws) leaves the window's session as it was.
                    try {
                        auto saved = std::make_unique<Profile>(readProfile(out / "profile.json"));
                        GuidedSessionOptions again = options;
                        again.previous = saved.get();
                        again.redo = parseRedoStep(*redo);
                        auto next = std::make_unique<DesktopSessionState>(again, choice.avatar(), choice.name(), print);
                        std::printf("fitted-avatars: redoing step %s in the window\n", redo->c_str());
                        session = std::move(next);
                        previous = std::move(saved);  // the old session, which pointed at the old one, is gone
                        result.reset();
                        startedAt = clock;
                        afterCalibration = afterExercises = 0;
                    } catch (const InputError& e) {
                        std::fprintf(stderr, "fitted-avatars session: cannot redo step %s: %s\n", redo->c_str(), e.what());
                    }
                }
                const bool redoPending = scriptedRedo.has_value() || scriptedAdjust;
                if (result && exitWhenCalibrated && !redoPending && ++afterCalibration >= kFramesAfterCalibration) break;
                if (exitAfterExercises && !redoPending && session->exercisesDone() && ++afterExercises >= kFramesAfterCalibration)
                    break;
            }
            if (!result && from)
                std::fprintf(stderr, "fitted-avatars session: the window was closed before the exercises began\n");
            else if (!result)
                std::fprintf(stderr, "fitted-avatars session: the window was closed before calibration ended; "
                                     "nothing was saved\n");
            vmc.summary();
            if (frameMs.size() > 2) {
                // The whole frame (the simulated user, the flow, the solver, both views, the
                // panel, presented): the README's window figure. The first frame sets up.
                std::vector<double> sorted(frameMs.begin() + 1, frameMs.end());
                std::sort(sorted.begin(), sorted.end());
                std::printf("window: %s, %ux%u, %zu frames, median %.1f ms a frame\n", desktop.context().deviceName().c_str(),
                            target.extent().width, target.extent().height, sorted.size(),
                            sorted[sorted.size() / 2]);
            }
            vkDeviceWaitIdle(desktop.context().device());
        }
        if (desktop.close("fitted-avatars session") > 0) status = 1;
    }
    if (fallBack) return headless();
    return result ? status : 1;
}

}  // namespace

int runDesktopSession(const GuidedSessionOptions& options, const CalibrationLog& print,
                      const std::function<int(const GuidedSessionResult&, const Avatar&, const std::string&)>& save,
                      const std::function<int()>& headless, const Avatar& avatar, const std::string& avatarName,
                      const std::filesystem::path& out, VmcSessionStream& vmc) {
    return runWindow(options, print, save, headless, avatar, avatarName, out, nullptr, vmc);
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
    return runWindow(user, print, begin, headless, avatar, o.avatarName, o.out, &from, vmc);
}

}  // namespace fa
