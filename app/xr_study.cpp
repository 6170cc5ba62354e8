#include "xr_study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "controller_models.h"
#include "error.h"
#include "panel_layout.h"
#include "panel_ui.h"
#include "session_with_profile.h"
#include "text.h"
#include "xr_device_source.h"
#include "xr_exercises.h"
#include "xr_failure.h"
#include "xr_input.h"
#include "xr_profile_start.h"
#include "xr_program.h"
#include "xr_questionnaire.h"

namespace fa {
namespace {

void print(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

int fail(const std::string& line) {
    std::fprintf(stderr, "fitted-avatars study: %s\n", line.c_str());
    return 1;
}

}  // namespace

int runXrStudy(const StudyParticipant& who, const std::string& profilePath, const std::filesystem::path& csv,
               const std::filesystem::path& dir) {
    requireWalkin(who.profile);
    const std::vector<StudyCondition> order = conditionOrder(who.index);
    int answered = 0;  // questionnaires saved
    int current = -1;  // the condition running, an index into `order`
    try {
        xr::Program program({.applicationName = "fitted-avatars", .graphics = nullptr, .debugMessenger = true,
                             .log = print,
                             .debugLog = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }});
        program.createSession();
        xr::Input input(program, print);
        if (!input.hasTrackers())
            return fail("the OpenXR runtime '" + program.runtimeName() +
                        "' offers no XR_HTCX_vive_tracker_interaction, and the study's exercises need the three body "
                        "trackers (README, \"OpenXR and the simulator runtime\")");
        program.onEvent = [&input](const XrEventDataBuffer& event) { input.onEvent(event); };
        xr::DeviceSource source(input, print);
        const Vec3 wristOffset = xr::wristOffsetOf(input.handProfile());
        const PerBodyPart<int> profileDevice = profileDevicesIn(who.profile, source.devices(), profilePath);
        print("fitted-avatars: loaded " + profilePath + ", skipping calibration");
        for (const std::string& line : describeProfile(who.profile)) print(line);
        // Only once a runtime is there and the profile fits it: without one, nothing is left behind.
        const StudyAvatars avatars = makeStudyAvatars(who, dir);
        print("DA for " + who.id + ": " + avatars.daName + ", written to " +
              (dir / (who.id + "_" + avatars.daName + ".glb")).string());
        std::string orderLine;
        for (const StudyCondition& c : order) orderLine += (orderLine.empty() ? "" : ", ") + c.name();
        print(formatText("the conditions in row %d of the Latin square: %s", who.index % 4, orderLine.c_str()));
        print("the first condition's exercises begin once every device of the profile is tracked");

        HeadlessPanelUi panelUi(kPanelPixelsWide, kPanelPixelsHigh);
        std::optional<XrExercises> exercises;
        std::optional<HeadsetPanel> panel;
        Pose facing;  // the HMD where the condition began: the mirror, and the panel beside it, stand before it
        std::vector<std::optional<Pose>> latest(source.devices().size());
        double lastFrameTime = 0;
        std::optional<XrTime> lastDisplayTime;
        bool exitAsked = false;
        // Condition k begins: its avatar, fitted as it says, in the exercises; its panel.
        auto begin = [&](int k, const ExerciseStart& start) {
            const StudyCondition& c = order[k];
            const std::string& name = avatars.nameOf(c.avatar);
            print(formatText("condition %d of %zu: %s, the avatar %s scaled %s; the exercises begin", k + 1,
                             order.size(), c.name().c_str(), name.c_str(),
                             c.method == ScalingMethod::Uniform ? "uniformly" : "fitted"));
            exercises.reset();
            exercises.emplace(who.profile, avatars.of(c.avatar).skeleton, name, wristOffset, source.devices(), start,
                              print, c.method);
            panel.reset();
            panel.emplace(panelUi, csv, QuestionnaireResponse{who.id, k + 1, c.name(), name, {}}, print);
            facing = start.hmd;
            current = k;
        };
        auto startHere = [&]() -> ExerciseStart {
            return {lastFrameTime, *latest[profileDevice[index(BodyPart::Root)]],
                    *latest[profileDevice[index(BodyPart::Head)]]};
        };
        while (program.pollEvents()) {
            if (!program.sessionRunning()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(5));  // nothing to show: do not spin
                continue;
            }
            const XrFrameState frame = program.beginFrame();
            if (program.focused()) {
                if (std::optional<Frame> f = source.frameAt(frame.predictedDisplayTime)) {
                    for (const DeviceSample& s : f->samples) latest[s.device] = s.pose;
                    lastFrameTime = f->time;
                    if (current < 0)
                        if (const std::optional<ExerciseStart> start =
                                exerciseStartFromProfile(profileDevice, latest, f->time)) {
                            for (const std::string& w : roleWarnings(profileDevice, latest)) print(w);
                            begin(0, *start);
                        }
                    if (exercises) exercises->addFrame(*f);
                }
                const double dt = lastDisplayTime ? (frame.predictedDisplayTime - *lastDisplayTime) * 1e-9 : 0.0;
                if (panel) {
                    const bool before = panel->submitted();
                    render::RenderScene undrawn;  // the panel's quad and rays, which nothing draws
                    panel->frame(nullptr, "", facing, source.lastRead(), exercises->done(), std::clamp(dt, 0.0, 0.1),
                                 undrawn);
                    if (panel->submitted() && !before) {
                        ++answered;
                        print(formatText("condition %d of %zu (%s) over: %s", current + 1, order.size(),
                                         order[current].name().c_str(), exercises->summary().c_str()));
                        // The next condition counts from this click, as the runtime's user does.
                        if (current + 1 < static_cast<int>(order.size())) begin(current + 1, startHere());
                    }
                }
            }
            lastDisplayTime = frame.predictedDisplayTime;
            program.endFrame(frame);
            // The last questionnaire answered and its scores shown, the session ends (the
            // runtime may end it first).
            if (answered == static_cast<int>(order.size()) && panel->finished() && !exitAsked) {
                program.requestExit();
                exitAsked = true;
            }
        }
    } catch (const xr::XrFailure& e) {
        return fail(xrFailureLine(e));
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        return fail(e.what());
    }
    if (current < 0)
        return fail("the OpenXR session ended before every device the profile names was tracked, so the exercises "
                    "never began");
    if (answered < static_cast<int>(order.size()))
        return fail(formatText("the OpenXR session ended during condition %d of %zu (%s): %d questionnaires saved to %s",
                               current + 1, order.size(), order[current].name().c_str(), answered, csv.c_str()));
    return 0;
}

}  // namespace fa
