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

// The study's window: the conditions one after another, each a ConditionRun, with the
// simulated user doing the exercises; one named step per method.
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
    const StudyAvatars avatars_;
    const std::vector<StudyCondition> order_;
    std::deque<std::string> log_;
    // The simulated user who plays the participant, wearing the profile's devices.
    GuidedSessionOptions options_;
    GuidedSessionResult calibrated_;
    std::optional<ConditionRun> run_;
    size_t next_ = 0;
    int answeredConditions_ = 0;
};

StudyWindowRun::StudyWindowRun(DesktopWindow& desktop, const StudyParticipant& who, const std::filesystem::path& csv,
                               const std::filesystem::path& dir, bool fast, bool modelledAnswers, bool springBones)
    : desktop_(desktop), who_(who), csv_(csv), fast_(fast), modelledAnswers_(modelledAnswers),
      avatars_(makeStudyAvatars(who, dir)), order_(conditionOrder(who.index)) {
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
    if (next_ == order_.size()) return false;
    const StudyCondition& c = order_[next_];
    run_.emplace();
    run_->order = int(next_) + 1;
    run_->condition = c;
    run_->avatar = &avatars_.of(c.avatar);
    run_->avatarName = avatars_.nameOf(c.avatar);
    note(formatText("condition %d of %zu: %s, %s", run_->order, order_.size(), c.name().c_str(), run_->avatarName.c_str()));
    run_->exercises = std::make_unique<EmbodimentExercises>(options_, calibrated_, *run_->avatar, run_->avatarName,
                                                            studyExercisePlan(c.method),
                                                            [this](const std::string& line) { note(line); });
    run_->startedAt = clock;
    desktop_.renderer(0).setAvatar(*run_->avatar);
    ++next_;
    return true;
}

// FITTED_AVATARS_STUDY_ANSWERS=simulated: one item a frame from the study's model of this
// condition (study_session.h), from the hands seen here and the avatar's proportions shown.
void StudyWindowRun::modelAnswers(EmbodimentExercises& ex) {
    if (!modelledAnswers_ || ex.phase() != ExercisePhase::Questionnaire) return;
    if (!run_->modelledMade) {
        run_->modelled = simulatedAnswers(
            {ex.meanHandError(), proportionMismatch(run_->avatar->skeleton, who_.profile, run_->condition.method)},
            conditionAnswerSeed(who_.id, run_->condition));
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
        for (const glm::dmat4& j : skinningPalette(ex.joints(), ex.fitted(), run_->avatar->inverseBind))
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
    g.title = formatText("Condition %d of %zu: %s", run_->order, order_.size(), run_->condition.name().c_str());
    g.instruction = "Your avatar now: " + run_->avatarName + " (" + scalingMethodName(run_->condition.method) +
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

// As `study` records it: the participant, the condition's place in their order.
void StudyWindowRun::saveResponse(const EmbodimentExercises& ex) {
    if (!ex.response() || !run_->savedTo.empty()) return;
    recordResponse(csv_.string(), {who_.id, run_->order, run_->condition.name(), run_->avatarName, ex.response()->answers});
    run_->savedTo = csv_.string();
    ++answeredConditions_;
    const EmbodimentScores s = scoreEmbodiment(ex.response()->answers);
    note(formatText("  %d. %-10s %-22s hands %.1f mm off: change %.1f, ownership %.1f, agency %.1f, SoE %.2f; saved to %s",
                    run_->order, run_->condition.name().c_str(), run_->avatarName.c_str(), 1000 * ex.meanHandError(),
                    s.change, s.ownership, s.agency, s.soe, csv_.c_str()));
}

int StudyWindowRun::run() {
    WindowClock clocks(fast_);
    while (!glfwWindowShouldClose(desktop_.window())) {
        glfwPollEvents();
        const double clock = clocks.next();
        if (!nextCondition(clock)) break;
        EmbodimentExercises& ex = *run_->exercises;
        ex.advanceTo(clock - run_->startedAt);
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
    const int status = answeredConditions_ == int(order_.size()) ? 0 : 1;
    if (status != 0)
        std::fprintf(stderr, "fitted-avatars study: the window was closed after %d of %zu conditions; the answers given "
                             "are saved in %s\n",
                     answeredConditions_, order_.size(), csv_.c_str());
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
