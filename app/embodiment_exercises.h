#pragma once
// The embodiment exercises' rules (§4.2.2), after calibration: free movement in front of the
// mirror, then the touch-your-body prompts, then the basketball game, then (in the window) the
// embodiment questionnaire. Every prompt and every ball is judged on the fitted avatar's
// joints, solved from the devices by role, as the user sees them in the mirror. The devices
// come from the exercises' core (exercise_run.h), which reads them from a surface's source: in
// the window the simulated user that was calibrated, wearing the same devices
// (exercising_user_devices.h), whom these rules steer (steer) and who gives the study mode's
// modelled answers (simulatedAnswers, from how far the avatar's wrists were from its
// controllers here; a person at the desk may answer or change any item first); in the headset
// the runtime's devices, worn by whoever is there. Nothing is drawn here.
#include <optional>
#include <string>
#include <vector>

#include "avatar.h"
#include "basketball_game.h"
#include "guided_session.h"
#include "pose_solver.h"
#include "questionnaire.h"
#include "simulation_prompted_exercises.h"
#include "spring_bone_animator.h"
#include "touch_prompts.h"

namespace fa {

struct ExercisePlan {
    double freeSeconds = 20;          // free movement in front of the mirror
    int touchPrompts = 6;             // prompts asked, one after another
    double touchGiveUpSeconds = 12;   // a prompt not met by then is passed over, and said so
    int balls = 5;                    // basketball rounds (in or missed)
    double ballGiveUpSeconds = 25;    // a round not ended by then ends the game, said so
    double readSeconds = 0.8;         // the user reads a prompt before moving
    bool simulatedUserAnswers = true; // false: the user stands through the prompts (the tests' control)
    bool questionnaire = true;        // the eleven items at the end
    double answerSeconds = 0.6;       // the simulated user's time for one item
    bool simulatedUserAnswersItems = true;  // false: only answer() fills the questionnaire (the mouse)
    ScalingMethod scaling = ScalingMethod::Fitted;  // how the avatar is fitted (the study's uniform conditions)
};

enum class ExercisePhase { FreeMovement, TouchPrompts, Basketball, Questionnaire, Done };
const char* exercisePhaseName(ExercisePhase phase);

struct TouchOutcome {
    std::string text;           // the prompt
    bool met = false;           // false: passed over after touchGiveUpSeconds
    double seconds = 0;         // from the prompt appearing to it being met (or passed over)
    double userPalmToJoint = 0; // metres, when met: the simulated user's own palm to its own joint
};

class EmbodimentExercises {
public:
    // The devices come from outside through addDevices (the exercises' core, exercise_run.h,
    // reads them from the surface's source). `profile`: the calibrated one (coupled here to
    // `skeleton`); `room`: where the game puts its balls and baskets; `seed`: the prompts' order
    // and the game's rounds. Throws as coupleAvatar does.
    EmbodimentExercises(const Profile& profile, const Skeleton& skeleton, const std::string& avatarName,
                        const Vec3& wristOffset, const BasketballRoom& room, std::uint64_t seed, const ExercisePlan& plan,
                        CalibrationLog print = {});

    // The simulated user wearing the devices (exercising_user_devices.h), told here what to do
    // (with plan.simulatedUserAnswers) and starting to move freely at 0; `joints`: its body at
    // the latest moment, which the mirror's pull on its aim and the touches' outcomes read.
    // Both outlive this. Nobody steered (a person in the headset): whoever wears them answers.
    void steer(ExercisingSimUser& user, const SimJoints& joints);
    // The avatar's spring bones swung on its joints each moment (the window's options.springBones;
    // the headset's stage swings its own).
    void swingSpringBones(const SpringBones& bones, bool on);
    // The exercises' clock reached `seconds` with no devices (between moments; non-decreasing).
    void clockAt(double seconds);
    // Every device's pose by role (stage space) and the controllers' triggers (left, right) at
    // `seconds` of exercise time (non-decreasing); judged at once.
    void addDevices(double seconds, const PerBodyPart<Pose>& devices, const std::array<bool, 2>& triggers);
    // Once the exercises are over (phase Done): the avatar posed on the devices and
    // nothing judged or counted (the VMC stream goes on through the questionnaire).
    void follow(double seconds, const PerBodyPart<Pose>& devices);

    ExercisePhase phase() const { return phase_; }
    double time() const { return time_; }
    bool posed() const { return posed_; }                   // all six devices seen
    const PerBodyPart<Pose>& devices() const { return devices_; }  // by role, stage space
    // The avatar's, stage space; with options.springBones, its spring bones swung on them
    // (the humanoid joints the exercises judge are never spring joints).
    const std::vector<glm::dmat4>& joints() const { return world_; }
    const FittedSkeleton& fitted() const { return fitted_; }
    // The profile the avatar is fitted to (coupled to it here), adjusted where refit() was.
    const Profile& profile() const { return profile_; }
    // The user's fine adjustment (profile_adjustment.h), live: the avatar fitted again (step 3)
    // and the walk-in offsets taken again with the change from what calibration measured; the
    // exercises go on where they were. Throws InputError as adjustProfile does, the fit kept.
    void refit(const AdjustmentChange& change);
    const TouchPromptSequence& touches() const { return touches_; }
    const std::vector<TouchOutcome>& touchOutcomes() const { return outcomes_; }
    const BasketballGame& game() const { return game_; }
    int ballsPlayed() const { return game_.score() + game_.misses(); }
    // The avatar's palms (left, right), stage space: what grabs the ball and touches the body.
    std::array<Vec3, 2> avatarPalms() const;
    // Metres: each controller's wrist point to the avatar's wrist, over both hands and every
    // sample so far (what the simulated user's agency answers follow).
    double meanHandError() const { return handErrorSamples_ ? handErrorSum_ / handErrorSamples_ : 0.0; }

    // The questionnaire, in its phase. answers(): 0 where not answered yet. answer(): the person
    // at the desk (the mouse) or the simulated user; throws InputError naming the item for a
    // value off the 1-7 scale or an item that is not one; ignored outside the phase.
    const Answers& answers() const { return answers_; }
    void answer(int item, int value);
    // Scores and keeps the response once every item has an answer (the phase then ends);
    // false, and nothing kept, before.
    bool submit();
    // Once submitted: participant "simulated-SEED", order 1, condition the avatar's type (SA,
    // DA or custom) with the fitted method, the avatar's name.
    const std::optional<QuestionnaireResponse>& response() const { return response_; }

private:
    // One sample of the devices, judged; `user`: the simulated user's joints then, or null.
    void judge(double t, const SimJoints* user);
    void playTouches(double t, const SimJoints* user);
    void playBasketball(double t);
    void playQuestionnaire(double t);
    void enter(ExercisePhase phase, double t);
    ExercisePhase afterGame() const;  // the questionnaire, or the end
    void say(const std::string& line) const;

    ExercisePlan plan_;
    CalibrationLog print_;
    Profile profile_;
    FittedSkeleton fitted_;
    PoseSolver solver_;
    ExercisingSimUser* user_ = nullptr;     // steered: the simulated user
    const SimJoints* userJoints_ = nullptr;  // its body at the latest moment
    PerBodyPart<Pose> devices_{};
    PerBodyPart<bool> seen_{};
    std::array<bool, 2> trigger_{};  // as the controllers report it
    std::vector<glm::dmat4> world_;
    SpringBones springBones_;      // the avatar's, where swung here
    bool springBonesOn_ = false;
    SpringBoneAnimator springs_;   // on world_, each sample
    bool posed_ = false;
    TouchPromptSequence touches_;
    std::vector<TouchOutcome> outcomes_;
    BasketballGame game_;
    ExercisePhase phase_ = ExercisePhase::FreeMovement;
    double time_ = 0, phaseStart_ = 0, promptStart_ = 0, roundStart_ = 0;
    std::array<Vec3, 2> correction_{Vec3(0.0), Vec3(0.0)};  // the user's palm minus the avatar's, smoothed
    std::optional<double> pressedSince_;
    int lastBalls_ = 0;
    Vec3 wristOffset_{0.0};
    double handErrorSum_ = 0;
    long handErrorSamples_ = 0;
    std::string avatarName_;
    Skeleton skeleton_;  // the avatar's own, which refit() fits again
    std::uint64_t seed_ = 0;
    Answers answers_{}, modelled_{};
    double lastAnswer_ = 0;
    std::optional<QuestionnaireResponse> response_;
};

}  // namespace fa
