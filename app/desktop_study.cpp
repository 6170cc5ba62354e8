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
#include "exercising_user_devices.h"
#include "questionnaire_panel.h"
#include "skinning.h"
#include "stage_scene.h"
#include "study_run.h"
#include "text.h"

namespace fa {
namespace {

constexpr int kFramesBetween = 4;             // frames the saved scores stay before the next condition

bool simulatedAnswering() {
    const std::string v = appHook(AppHook::StudyAnswers);
    if (v.empty()) return false;
    if (v != "simulated") throw InputError("FITTED_AVATARS_STUDY_ANSWERS: '" + v + "' is not 'simulated'");
    return true;
}

// What the window keeps of the condition running (the study's core, StudyRun, has which it is):
// its avatar's exercises, the mirror's stand, what was saved.
struct ConditionRun {
    std::unique_ptr<WindowExercises> exercises;  // the exercises' core, fed by the simulated user
    double startedAt = 0;
    std::optional<Pose> facing;  // the HMD when the avatar first moved: the mirror stands before it
    Answers modelled{};          // FITTED_AVATARS_STUDY_ANSWERS=simulated
    bool modelledMade = false;
    std::string savedTo;
    int framesSinceSaved = 0;
};

// The study's window over the study's core (study_run.h): each condition a ConditionRun, with
// the simulated user doing the exercises; one named step per method.
class StudyWindowRun {
public:
    StudyWindowRun(DesktopWindow& desktop, const StudyParticipant& who, const std::filesystem::path& csv,
                   const std::filesystem::path& dir, bool fast, bool modelledAnswers, bool springBones);
    // Until every condition is answered or the window is closed; the study's status.
    int run();

private:
    void note(const std::string& line);
    // The condition after the one saved, once its scores have stayed a few frames; false when
    // none is left.
    bool nextCondition(double clock);
    void modelAnswers(EmbodimentExercises& ex);
    render::Shot mirrorShot(EmbodimentExercises& ex, const VkRect2D& main);
    void sidePanel(const EmbodimentExercises& ex, float panel, const VkExtent2D& fb);
    void questionnaire(EmbodimentExercises& ex, const VkRect2D& main);
    void saveResponse(const EmbodimentExercises& ex);

    DesktopWindow& desktop_;
    const StudyParticipant& who_;
    const std::filesystem::path& csv_;
    const bool fast_, modelledAnswers_;
    StudyRun study_;
    std::deque<std::string> log_;
    // The simulated user who plays the participant, wearing the profile's devices.
    GuidedSessionOptions options_;
    GuidedSessionResult calibrated_;
    std::optional<ConditionRun> run_;
};

StudyWindowRun::StudyWindowRun(DesktopWindow& desktop, const StudyParticipant& who, const std::filesystem::path& csv,
                               const std::filesystem::path& dir, bool fast, bool modelledAnswers, bool springBones)
    : desktop_(desktop), who_(who), csv_(csv), fast_(fast), modelledAnswers_(modelledAnswers),
      study_(who, csv, dir) {
    study_.makeAvatars();
    options_.body = who.body;
    options_.seed = static_cast<std::uint64_t>(who.index) + 1;
    options_.springBones = springBones;
    calibrated_.profile = who.profile;
    calibrated_.recording.wristOffset = who.body.wristOffset;
}

void StudyWindowRun::note(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    log_.push_back(line);
    if (log_.size() > 5) log_.pop_front();
}

bool StudyWindowRun::nextCondition(double clock) {
    if (run_ && !run_->savedTo.empty() && ++run_->framesSinceSaved > kFramesBetween) run_.reset();
    if (run_) return true;
    if (!study_.beginNext()) return false;
    const StudyCondition& c = study_.condition();
    run_.emplace();
    note(formatText("condition %d of %d: %s, %s", study_.placeInOrder(), study_.conditions(), c.name().c_str(),
                    study_.avatarName().c_str()));
    run_->exercises = std::make_unique<WindowExercises>(options_, calibrated_, study_.avatar(), study_.avatarName(),
                                                           studyExercisePlan(c.method),
                                                           [this](const std::string& line) { note(line); });
    run_->startedAt = clock;
    desktop_.renderer(0).setAvatar(study_.avatar());
    return true;
}

// FITTED_AVATARS_STUDY_ANSWERS=simulated: one item a frame from the study's model of this
// condition (study_session.h), from the hands seen here and the avatar's proportions shown.
void StudyWindowRun::modelAnswers(EmbodimentExercises& ex) {
    if (!modelledAnswers_ || ex.phase() != ExercisePhase::Questionnaire) return;
    if (!run_->modelledMade) {
        run_->modelled = study_.modelledAnswers(study_.impression(ex.meanHandError()));
        run_->modelledMade = true;
    }
    const auto& given = ex.answers();
    const auto open = std::find(given.begin(), given.end(), 0);
    if (open != given.end()) ex.answer(int(open - given.begin()), run_->modelled[open - given.begin()]);
    else ex.submit();
}

render::Shot StudyWindowRun::mirrorShot(EmbodimentExercises& ex, const VkRect2D& main) {
    PerBodyPart<Pose> devices;
    std::vector<glm::mat4> palette;
    if (ex.posed()) {
        devices = ex.devices();
        if (!run_->facing) run_->facing = devices[index(BodyPart::Head)];
        for (const glm::dmat4& j : skinningPalette(ex.joints(), ex.fitted(), study_.avatar().inverseBind))
            palette.emplace_back(j);
    } else {
        for (Pose& d : devices) d = Pose{Vec3(0, 1.6, 0), Quat(1, 0, 0, 0)};
    }
    const Pose facing = run_->facing.value_or(devices[index(BodyPart::Head)]);
    render::Shot shot = render::stageShot(devices, facing, std::move(palette), render::View::Mirror,
                                          double(main.extent.width) / main.extent.height);
    if (!ex.posed()) shot.scene.devices.clear();
    addExerciseProps(ex, shot.scene, false);
    return shot;
}

void StudyWindowRun::sidePanel(const EmbodimentExercises& ex, float panel, const VkExtent2D& fb) {
    GuideState g;
    g.title = formatText("Condition %d of %d: %s", study_.placeInOrder(), study_.conditions(),
                         study_.condition().name().c_str());
    g.instruction = "Your avatar now: " + study_.avatarName() + " (" + scalingMethodName(study_.condition().method) +
                    "). Do the exercises in front of the mirror, then answer the questionnaire.";
    g.exercise = exercisePhaseName(ex.phase());
    if (ex.phase() == ExercisePhase::TouchPrompts) g.touchPrompt = ex.touches().current().text;
    g.touchesDone = ex.touches().completed();
    if (ex.phase() >= ExercisePhase::Basketball)
        g.basketball = {ex.game().score(), ex.game().misses(), ex.game().ball().colour == BasketballGame::Hand::Left,
                        ex.phase() == ExercisePhase::Basketball};
    g.sessionSeconds = ex.time();
    g.log.assign(log_.begin(), log_.end());
    drawGuidePanel(g, panel, float(fb.height));
}

void StudyWindowRun::questionnaire(EmbodimentExercises& ex, const VkRect2D& main) {
    if (ex.phase() != ExercisePhase::Questionnaire && !ex.response()) return;
    const float margin = 0.04f * float(main.extent.width);
    QuestionnaireView view{ex.answers(), std::nullopt, run_->savedTo};
    if (ex.response()) view.scores = scoreEmbodiment(ex.response()->answers);
    const QuestionnaireInput input = drawQuestionnaire(view, float(main.offset.x) + margin, margin,
                                                       float(main.extent.width) - 2 * margin,
                                                       float(main.extent.height) - 2 * margin);
    if (input.answered) ex.answer(input.answered->first, input.answered->second);
    if (input.submit) ex.submit();
}

// Into the condition's row of the study CSV, as every surface files it (StudyRun::record).
void StudyWindowRun::saveResponse(const EmbodimentExercises& ex) {
    if (!ex.response() || !run_->savedTo.empty()) return;
    study_.record(ex.response()->answers);
    run_->savedTo = csv_.string();
    const EmbodimentScores s = scoreEmbodiment(ex.response()->answers);
    note(formatText("  %d. %-10s %-22s hands %.1f mm off: change %.1f, ownership %.1f, agency %.1f, SoE %.2f; saved to %s",
                    study_.placeInOrder(), study_.condition().name().c_str(), study_.avatarName().c_str(),
                    1000 * ex.meanHandError(),
                    s.change, s.ownership, s.agency, s.soe, csv_.c_str()));
}

int StudyWindowRun::run() {
    WindowClock clocks(fast_);
    while (!glfwWindowShouldClose(desktop_.window())) {
        glfwPollEvents();
        const double clock = clocks.next();
        if (!nextCondition(clock)) break;
        run_->exercises->advanceTo(clock - run_->startedAt);
        if (run_->exercises->run().questionnaireTurn()) study_.exercisesOver();
        EmbodimentExercises& ex = run_->exercises->exercises();
        modelAnswers(ex);
        const WindowLayout layout = windowLayout(desktop_.window());
        const VkExtent2D& fb = layout.framebuffer;
        const float panel = layout.panel;
        const VkRect2D& main = layout.main;
        const render::Shot shot = mirrorShot(ex, main);
        const std::vector<render::WindowTarget::View> views = {{&desktop_.renderer(0), &shot.scene, shot.camera, main}};
        desktop_.target().beginUi();
        sidePanel(ex, panel, fb);
        questionnaire(ex, main);
        saveResponse(ex);
        if (!desktop_.target().drawFrame(views, fb, {sidePanelBackdrop(panel, float(fb.height))}))
            glfwWaitEventsTimeout(0.05);  // minimised
    }
    const int status = study_.complete() ? 0 : 1;
    if (status != 0)
        std::fprintf(stderr, "fitted-avatars study: the window was closed after %d of %d conditions; the answers given "
                             "are saved in %s\n",
                     study_.answered(), study_.conditions(), csv_.c_str());
    vkDeviceWaitIdle(desktop_.context().device());
    return status;
}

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
            std::printf("fitted-avatars study: participant %s (index %d) in a desktop window, the simulated user doing "
                        "the exercises%s; the questionnaire %s\n",
                        who.id.c_str(), who.index, fast ? " (fast pace)" : "",
                        modelledAnswers ? "answered by the simulated participant (the study's model)" : "answered with the mouse");
            std::fflush(stdout);
            status = StudyWindowRun(desktop, who, csv, dir, fast, modelledAnswers, springBones).run();
        }
        if (desktop.close("fitted-avatars study") > 0) status = 1;
    }
    if (fallBack) return headless();
    return status;
}

}  // namespace fa
