#include "embodiment_exercises.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <cstdio>

#include "avatar_coupling.h"
#include "error.h"
#include "profile_adjustment.h"
#include "study_session.h"

namespace fa {
namespace {

constexpr double kPressWithin = 0.06;      // m: the avatar's palm this near the ball, the user presses
constexpr double kRetryPressSeconds = 0.5;  // a press that grabbed nothing is let go and tried again
constexpr double kOverRim = 0.05;          // m above the rim the ball is carried to
constexpr double kReleaseWithin = 0.05;    // m: over the rim's centre this near, the user lets go
constexpr double kMirrorFollow = 0.05;     // per sample: how fast the user's aim follows what the mirror shows

FittedSkeleton fittedFor(Profile& profile, const Skeleton& skeleton, const std::string& name, ScalingMethod method) {
    return coupleAvatar(profile, skeleton, name, method, WalkinMode::Measured);
}

}  // namespace

const char* exercisePhaseName(ExercisePhase p) {
    switch (p) {
        case ExercisePhase::FreeMovement: return "free movement";
        case ExercisePhase::TouchPrompts: return "touch prompts";
        case ExercisePhase::Basketball: return "basketball";
        case ExercisePhase::Questionnaire: return "questionnaire";
        case ExercisePhase::Done: return "done";
    }
    return "?";
}

EmbodimentExercises::EmbodimentExercises(const Profile& profile, const Skeleton& skeleton, const std::string& avatarName,
                                         const Vec3& wristOffset, const BasketballRoom& room, std::uint64_t seed,
                                         const ExercisePlan& plan, CalibrationLog print)
    : plan_(plan), print_(std::move(print)), profile_(profile), fitted_(fittedFor(profile_, skeleton, avatarName, plan.scaling)),
      solver_(fitted_, *profile_.offsets, profile_, wristOffset), touches_(seed), game_(room, seed),
      wristOffset_(wristOffset), avatarName_(avatarName), skeleton_(skeleton), seed_(seed) {
    say("the embodiment exercises: free movement in front of the mirror");
}

void EmbodimentExercises::steer(ExercisingSimUser& user, const SimJoints& joints) {
    user_ = &user;
    userJoints_ = &joints;
    user_->moveFreely(0.0, plan_.freeSeconds);
}

void EmbodimentExercises::swingSpringBones(const SpringBones& bones, bool on) {
    springBones_ = bones;
    springBonesOn_ = on;
    springs_ = SpringBoneAnimator(springBones_, fitted_, springBonesOn_);
}

void EmbodimentExercises::refit(const AdjustmentChange& change) {
    // adjustProfile counts the change from the measured body it keeps in profile_.adjustments,
    // so refitting on every move of a slider never adds one change to the last.
    Profile adjusted = adjustProfile(profile_, change, &skeleton_);
    FittedSkeleton fitted = fitSkeleton(skeleton_, adjusted, plan_.scaling);
    solver_ = PoseSolver(fitted, *adjusted.offsets, adjusted, wristOffset_);
    profile_ = std::move(adjusted);
    fitted_ = std::move(fitted);
    springs_ = SpringBoneAnimator(springBones_, fitted_, springBonesOn_);  // at rest on the new fit
}

void EmbodimentExercises::say(const std::string& line) const {
    if (print_) print_(line);
}

std::array<Vec3, 2> EmbodimentExercises::avatarPalms() const {
    if (!posed_) return {Vec3(0.0), Vec3(0.0)};
    return {TouchPromptSequence::palm(fitted_.skeleton, world_, HumanBone::LeftHand),
            TouchPromptSequence::palm(fitted_.skeleton, world_, HumanBone::RightHand)};
}

void EmbodimentExercises::clockAt(double seconds) { time_ = std::max(time_, seconds); }

void EmbodimentExercises::addDevices(double seconds, const PerBodyPart<Pose>& devices, const std::array<bool, 2>& triggers) {
    devices_ = devices;
    seen_.fill(true);
    trigger_ = triggers;
    time_ = std::max(time_, seconds);
    judge(seconds, userJoints_);
}

void EmbodimentExercises::follow(double seconds, const PerBodyPart<Pose>& devices) {
    if (phase_ != ExercisePhase::Done) throw std::logic_error("EmbodimentExercises::follow before the exercises ended");
    devices_ = devices;
    time_ = std::max(time_, seconds);
    solver_.solve(devices_, world_);
    springs_.animate(time_, world_);
}

void EmbodimentExercises::enter(ExercisePhase phase, double t) {
    phase_ = phase;
    phaseStart_ = promptStart_ = roundStart_ = t;
    if (user_) {
        user_->rest(0);
        user_->rest(1);
    }
    if (phase == ExercisePhase::TouchPrompts) say("touch prompts: " + touches_.current().text);
    if (phase == ExercisePhase::Basketball)
        say("basketball: grab the ball with the hand of its colour (left red, right blue), drop it in the basket");
    if (phase == ExercisePhase::Questionnaire) {
        // The study mode's model of what this user felt: the fitted avatar's proportions are
        // theirs (no mismatch), its wrists as far from the controllers as they were here.
        modelled_ = simulatedAnswers({meanHandError(), 0.0}, seed_);
        lastAnswer_ = t;
        char line[160];
        std::snprintf(line, sizeof line, "questionnaire: the eleven items, 1-7 (the avatar's wrists were %.1f mm from the "
                                         "controllers on average)", 1000 * meanHandError());
        say(line);
    }
    if (phase == ExercisePhase::Done) say("the exercises are over");
}

void EmbodimentExercises::judge(double t, const SimJoints* user) {
    posed_ = posed_ || std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; });
    if (!posed_) return;
    solver_.solve(devices_, world_);
    springs_.animate(t, world_);
    for (int side = 0; side < 2; ++side) {
        const Pose& grip = devices_[index(side ? BodyPart::RightHand : BodyPart::LeftHand)];
        const int wrist = fitted_.skeleton.bone[index(side ? HumanBone::RightHand : HumanBone::LeftHand)];
        handErrorSum_ += glm::distance(grip.position + grip.rotation * wristOffset_, Vec3(world_[wrist][3]));
        ++handErrorSamples_;
    }
    // What the user sees in the mirror against where their hands are: the aim of a reach
    // into the room follows it, as a person's does.
    const std::array<Vec3, 2> palms = avatarPalms();
    if (user)
        for (int side = 0; side < 2; ++side)
            correction_[side] += kMirrorFollow * ((simPalm(*user, side) - palms[side]) - correction_[side]);

    switch (phase_) {
        case ExercisePhase::FreeMovement:
            if (t >= plan_.freeSeconds)
                enter(plan_.touchPrompts > 0 ? ExercisePhase::TouchPrompts
                                             : plan_.balls > 0 ? ExercisePhase::Basketball : afterGame(), t);
            break;
        case ExercisePhase::TouchPrompts: playTouches(t, user); break;
        case ExercisePhase::Basketball: playBasketball(t); break;
        case ExercisePhase::Questionnaire: playQuestionnaire(t); break;
        case ExercisePhase::Done: break;
    }
}

void EmbodimentExercises::playTouches(double t, const SimJoints* user) {
    const TouchPrompt prompt = touches_.current();
    const int side = prompt.hand == HumanBone::LeftHand ? 0 : 1;
    if (user_ && plan_.simulatedUserAnswers && t >= promptStart_ + plan_.readSeconds) user_->touch(side, prompt.target);
    const bool met = touches_.update(fitted_.skeleton, world_, t);
    const bool givenUp = !met && t - promptStart_ > plan_.touchGiveUpSeconds;
    if (!met && !givenUp) return;
    TouchOutcome outcome{prompt.text, met, t - promptStart_, 0.0};
    if (const std::optional<Vec3> joint = user ? simJoint(*user, prompt.target) : std::nullopt)
        outcome.userPalmToJoint = glm::distance(simPalm(*user, side), *joint);
    outcomes_.push_back(outcome);
    char line[200];
    std::snprintf(line, sizeof line, "touch prompt %s in %.1f s: %s", met ? "met" : "passed over", outcome.seconds,
                  prompt.text.c_str());
    say(line);
    if (givenUp) touches_.skip();
    if (user_) user_->rest(side);
    promptStart_ = t;
    if (int(outcomes_.size()) < plan_.touchPrompts) {
        say("touch prompts: " + touches_.current().text);
        return;
    }
    int metCount = 0;
    for (const TouchOutcome& o : outcomes_) metCount += o.met;
    std::snprintf(line, sizeof line, "touch prompts: %d of %d met, judged on the avatar's joints", metCount,
                  int(outcomes_.size()));
    say(line);
    enter(plan_.balls > 0 ? ExercisePhase::Basketball : afterGame(), t);
}

void EmbodimentExercises::playBasketball(double t) {
    const std::array<Vec3, 2> palms = avatarPalms();
    game_.update(palms, trigger_);
    if (ballsPlayed() != lastBalls_) {  // that round ended: a new ball and basket
        lastBalls_ = ballsPlayed();
        roundStart_ = t;
        pressedSince_.reset();
        if (user_) {
            user_->rest(0);
            user_->rest(1);
        }
        char line[120];
        std::snprintf(line, sizeof line, "basketball: %d in, %d missed", game_.score(), game_.misses());
        say(line);
        if (lastBalls_ >= plan_.balls) enter(afterGame(), t);
        return;
    }
    if (t - roundStart_ > plan_.ballGiveUpSeconds) {
        say("basketball: the ball was not played in time; the game ends");
        enter(afterGame(), t);
        return;
    }
    if (!user_ || !plan_.simulatedUserAnswers || t < roundStart_ + plan_.readSeconds) return;
    const BasketballGame::Ball& ball = game_.ball();
    const int own = ball.colour == BasketballGame::Hand::Left ? 0 : 1;
    user_->rest(1 - own);
    if (!ball.held) {
        // To the ball, the trigger up; pressed once the avatar's hand is on it in the mirror.
        const bool near = glm::distance(palms[own], ball.position) < kPressWithin;
        if (near && !pressedSince_) pressedSince_ = t;
        if (pressedSince_ && t - *pressedSince_ > kRetryPressSeconds + 0.3) pressedSince_.reset();
        const bool press = pressedSince_ && t - *pressedSince_ < kRetryPressSeconds;
        user_->reach(own, ball.position + correction_[own], press);
        return;
    }
    // Carried over the rim, then let go.
    pressedSince_.reset();
    const Vec3 over = game_.basket() + Vec3(0, kOverRim, 0);
    const Vec3 d = palms[own] - over;
    const bool there = std::hypot(d.x, d.z) < kReleaseWithin && std::abs(d.y) < kReleaseWithin;
    user_->reach(own, over + correction_[own], !there);
}

}  // namespace fa

namespace fa {

ExercisePhase EmbodimentExercises::afterGame() const {
    return plan_.questionnaire ? ExercisePhase::Questionnaire : ExercisePhase::Done;
}

void EmbodimentExercises::answer(int item, int value) {
    if (item < 0 || item >= kQuestionCount)
        throw InputError("questionnaire: item " + std::to_string(item + 1) + " is not one of the " +
                         std::to_string(kQuestionCount));
    if (value < 1 || value > 7)
        throw InputError(std::string("questionnaire: ") + embodimentQuestions()[item].id + ": answer " +
                         std::to_string(value) + " is not on the 1-7 scale");
    if (phase_ != ExercisePhase::Questionnaire) return;
    answers_[item] = value;
    lastAnswer_ = time_;
}

bool EmbodimentExercises::submit() {
    if (phase_ != ExercisePhase::Questionnaire) return false;
    for (int a : answers_)
        if (a == 0) return false;
    response_ = QuestionnaireResponse{"simulated-" + std::to_string(seed_), 1,
                                      conditionOf(avatarName_, scalingMethodName(plan_.scaling)), avatarName_, answers_};
    const EmbodimentScores s = scoreEmbodiment(answers_);
    char line[200];
    std::snprintf(line, sizeof line, "questionnaire: change %.1f, resize accuracy %.1f, ownership %.1f, agency %.1f, SoE %.2f",
                  s.change, s.resizeAccuracy, s.ownership, s.agency, s.soe);
    say(line);
    enter(ExercisePhase::Done, time_);
    return true;
}

void EmbodimentExercises::playQuestionnaire(double t) {
    time_ = std::max(time_, t);
    if (!user_ || !plan_.simulatedUserAnswers || !plan_.simulatedUserAnswersItems) return;
    if (t < phaseStart_ + plan_.readSeconds || t < lastAnswer_ + plan_.answerSeconds) return;
    // One item at a time, in order, skipping those already answered (at the desk).
    for (int i = 0; i < kQuestionCount; ++i)
        if (answers_[i] == 0) {
            answers_[i] = modelled_[i];
            lastAnswer_ = t;
            return;
        }
    submit();  // every item answered: it presses "done"
}

}  // namespace fa
