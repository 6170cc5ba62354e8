#include "desktop_study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <optional>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app_environment.h"
#include "desktop_panel.h"
#include "desktop_window.h"
#include "error.h"
#include "exercise_scene.h"
#include "questionnaire_panel.h"
#include "skinning.h"
#include "stage_scene.h"
#include "text.h"

namespace fa {
namespace {

constexpr double kFastSecondsPerFrame = 0.2;  // FITTED_AVATARS_SIM_PACE=fast, as the session's
constexpr int kFramesBetween = 4;             // frames the saved scores stay before the next condition

bool simulatedAnswering() {
    const std::string v = appHook(AppHook::StudyAnswers);
    if (v.empty()) return false;
    if (v != "simulated") throw InputError("FITTED_AVATARS_STUDY_ANSWERS: '" + v + "' is not 'simulated'");
    return true;
}

// One condition running: its avatar's exercises, the mirror's stand, what was saved.
struct ConditionRun {
    int order = 0;  // 1-based
    StudyCondition condition;
    const Avatar* avatar = nullptr;
    std::string avatarName;
    std::unique_ptr<EmbodimentExercises> exercises;
    double startedAt = 0;
    std::optional<Pose> facing;  // the HMD when the avatar first moved: the mirror stands before it
    Answers modelled{};          // FITTED_AVATARS_STUDY_ANSWERS=simulated
    bool modelledMade = false;
    std::string savedTo;
    int framesSinceSaved = 0;
};

}  // namespace

ExercisePlan studyExercisePlan(ScalingMethod method) {
    ExercisePlan plan;
    plan.freeSeconds = 8;
    plan.touchPrompts = 3;
    plan.balls = 2;
    plan.simulatedUserAnswersItems = false;  // the mouse answers, or the study's model (below)
    plan.scaling = method;
    return plan;
}

int runDesktopStudy(const StudyParticipant& who, const std::filesystem::path& csv, const std::filesystem::path& dir,
                    const std::function<int()>& headless, bool springBones) {
    requireWalkin(who.profile);
    const VkExtent2D size = desktopWindowSize();
    const bool fast = appHook(AppHook::SimPace) == "fast";
    const bool modelledAnswers = simulatedAnswering();

    int status = 1;
    bool fallBack = false;
    {
        DesktopWindow desktop(size, "fitted-avatars: study", 1);
        fallBack = !desktop.openElseSay("running the study headless instead");
        if (!fallBack) {
            render::Renderer& mirror = desktop.renderer(0);
            render::WindowTarget& target = desktop.target();
            std::printf("fitted-avatars study: participant %s (index %d) in a desktop window, the simulated user doing "
                        "the exercises%s; the questionnaire %s\n",
                        who.id.c_str(), who.index, fast ? " (fast pace)" : "",
                        modelledAnswers ? "answered by the simulated participant (the study's model)" : "answered with the mouse");
            std::fflush(stdout);
            const StudyAvatars avatars = makeStudyAvatars(who, dir);
            const std::vector<StudyCondition> order = conditionOrder(who.index);
            std::deque<std::string> log;
            auto note = [&log](const std::string& line) {
                std::printf("%s\n", line.c_str());
                std::fflush(stdout);
                log.push_back(line);
                if (log.size() > 5) log.pop_front();
            };
            // The simulated user who plays the participant, wearing the profile's devices.
            GuidedSessionOptions options;
            options.body = who.body;
            options.seed = static_cast<std::uint64_t>(who.index) + 1;
            options.springBones = springBones;
            GuidedSessionResult calibrated;
            calibrated.profile = who.profile;
            calibrated.recording.wristOffset = who.body.wristOffset;
            std::optional<ConditionRun> run;
            size_t next = 0;
            int answeredConditions = 0;
            const auto start = std::chrono::steady_clock::now();
            long frame = 0;
            while (!glfwWindowShouldClose(desktop.window())) {
                glfwPollEvents();
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                const double clock = fast ? kFastSecondsPerFrame * double(frame) : wall;
                if (run && !run->savedTo.empty() && ++run->framesSinceSaved > kFramesBetween) run.reset();
                if (!run) {
                    if (next == order.size()) break;
                    const StudyCondition& c = order[next];
                    run.emplace();
                    run->order = int(next) + 1;
                    run->condition = c;
                    run->avatar = &avatars.of(c.avatar);
                    run->avatarName = avatars.nameOf(c.avatar);
                    note(formatText("condition %d of %zu: %s, %s", run->order, order.size(), c.name().c_str(),
                                    run->avatarName.c_str()));
                    run->exercises = std::make_unique<EmbodimentExercises>(options, calibrated, *run->avatar,
                                                                           run->avatarName, studyExercisePlan(c.method), note);
                    run->startedAt = clock;
                    mirror.setAvatar(*run->avatar);
                    ++next;
                }
                EmbodimentExercises& ex = *run->exercises;
                ex.advanceTo(clock - run->startedAt);
                if (modelledAnswers && ex.phase() == ExercisePhase::Questionnaire) {
                    if (!run->modelledMade) {
                        // The study's model of this condition (study_session.h), from the hands
                        // seen here and the avatar's proportions shown.
                        run->modelled = simulatedAnswers(
                            {ex.meanHandError(), proportionMismatch(run->avatar->skeleton, who.profile, run->condition.method)},
                            conditionAnswerSeed(who.id, run->condition));
                        run->modelledMade = true;
                    }
                    const auto& given = ex.answers();
                    const auto open = std::find(given.begin(), given.end(), 0);
                    if (open != given.end()) ex.answer(int(open - given.begin()), run->modelled[open - given.begin()]);
                    else ex.submit();
                }

                int w = 0, h = 0;
                glfwGetFramebufferSize(desktop.window(), &w, &h);
                const VkExtent2D fb{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
                const float panel = std::min(0.34f * float(fb.width), 460.0f);
                const VkRect2D main{{int32_t(panel), 0},
                                    {uint32_t(std::max(1.0f, float(fb.width) - panel)), std::max(fb.height, 1u)}};
                PerBodyPart<Pose> devices;
                std::vector<glm::mat4> palette;
                if (ex.posed()) {
                    devices = ex.devices();
                    if (!run->facing) run->facing = devices[index(BodyPart::Head)];
                    for (const glm::dmat4& j : skinningPalette(ex.joints(), ex.fitted(), run->avatar->inverseBind))
                        palette.emplace_back(j);
                } else {
                    for (Pose& d : devices) d = Pose{Vec3(0, 1.6, 0), Quat(1, 0, 0, 0)};
                }
                const Pose facing = run->facing.value_or(devices[index(BodyPart::Head)]);
                render::Shot shot = render::stageShot(devices, facing, std::move(palette), render::View::Mirror,
                                                      double(main.extent.width) / main.extent.height);
                if (!ex.posed()) shot.scene.devices.clear();
                addExerciseProps(ex, shot.scene, false);
                const std::vector<render::WindowTarget::View> views = {{&mirror, &shot.scene, shot.camera, main}};

                target.beginUi();
                GuideState g;
                g.title = formatText("Condition %d of %zu: %s", run->order, order.size(), run->condition.name().c_str());
                g.instruction = "Your avatar now: " + run->avatarName + " (" + scalingMethodName(run->condition.method) +
                                "). Do the exercises in front of the mirror, then answer the questionnaire.";
                g.exercise = exercisePhaseName(ex.phase());
                if (ex.phase() == ExercisePhase::TouchPrompts) g.touchPrompt = ex.touches().current().text;
                g.touchesDone = ex.touches().completed();
                if (ex.phase() >= ExercisePhase::Basketball)
                    g.basketball = {ex.game().score(), ex.game().misses(),
                                    ex.game().ball().colour == BasketballGame::Hand::Left,
                                    ex.phase() == ExercisePhase::Basketball};
                g.sessionSeconds = ex.time();
                g.log.assign(log.begin(), log.end());
                drawGuidePanel(g, panel, float(fb.height));
                if (ex.phase() == ExercisePhase::Questionnaire || ex.response()) {
                    const float margin = 0.04f * float(main.extent.width);
                    QuestionnaireView view{ex.answers(), std::nullopt, run->savedTo};
                    if (ex.response()) view.scores = scoreEmbodiment(ex.response()->answers);
                    const QuestionnaireInput input =
                        drawQuestionnaire(view, float(main.offset.x) + margin, margin, float(main.extent.width) - 2 * margin,
                                          float(main.extent.height) - 2 * margin);
                    if (input.answered) ex.answer(input.answered->first, input.answered->second);
                    if (input.submit) ex.submit();
                }
                if (ex.response() && run->savedTo.empty()) {
                    // As `study` records it: the participant, the condition's place in their order.
                    recordResponse(csv.string(),
                                   {who.id, run->order, run->condition.name(), run->avatarName, ex.response()->answers});
                    run->savedTo = csv.string();
                    ++answeredConditions;
                    const EmbodimentScores s = scoreEmbodiment(ex.response()->answers);
                    note(formatText("  %d. %-10s %-22s hands %.1f mm off: change %.1f, ownership %.1f, agency %.1f, "
                                    "SoE %.2f; saved to %s",
                                    run->order, run->condition.name().c_str(), run->avatarName.c_str(),
                                    1000 * ex.meanHandError(), s.change, s.ownership, s.agency, s.soe, csv.c_str()));
                }
                if (!target.drawFrame(views, fb, {sidePanelBackdrop(panel, float(fb.height))}))
                    glfwWaitEventsTimeout(0.05);  // minimised
                ++frame;
            }
            status = answeredConditions == int(order.size()) ? 0 : 1;
            if (status != 0)
                std::fprintf(stderr, "fitted-avatars study: the window was closed after %d of %zu conditions; the "
                                     "answers given are saved in %s\n",
                             answeredConditions, order.size(), csv.c_str());
            vkDeviceWaitIdle(desktop.context().device());
        }
        if (desktop.close("fitted-avatars study") > 0) status = 1;
    }
    if (fallBack) return headless();
    return status;
}

}  // namespace fa
