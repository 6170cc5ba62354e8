#pragma once
// The embodiment exercises after the desktop session's calibration (§4.2.2), with the
// simulated user doing them: free movement in front of the mirror, then the touch-your-body
// prompts, then the basketball game, then the embodiment questionnaire (the simulated user
// gives the study mode's modelled answers, simulatedAnswers, from how far the avatar's wrists
// were from its controllers here; a person at the desk may answer or change any item first). The user's body (ExercisingSimUser) is the one that was
// calibrated, wearing the same devices (the same ids, so the profile's roles hold); its
// devices report as in the session (noise, dropouts), the fitted avatar is solved from them,
// and every prompt and every ball is judged on the avatar's joints, as the user sees them in
// the mirror. No window here: the desktop session draws what this holds, and the tests run it
// on its own. Live (the second constructor) nobody is simulated: the headset session hands in
// the runtime's devices each frame (xr_exercises.h) and the same rules judge them.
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
    // `result`: the guided session that just calibrated (its profile, recording and options'
    // body and seed make the user). Throws InputError as coupleAvatar does.
    EmbodimentExercises(const GuidedSessionOptions& options, const GuidedSessionResult& result, const Avatar& avatar,
                        const std::string& avatarName, const ExercisePlan& plan = {}, CalibrationLog print = {});
    // Live, with nobody simulated here (the headset, xr_exercises.h): the devices come from
    // outside through addDevices. `profile`: the calibrated one (coupled here to `skeleton`);
    // `room`: where the game puts its balls and baskets; `seed`: the prompts' order and the
    // game's rounds. plan.simulatedUserAnswers is taken as false. Throws as coupleAvatar does.
    EmbodimentExercises(const Profile& profile, const Skeleton& skeleton, const std::string& avatarName,
                        const Vec3& wristOffset, const BasketballRoom& room, std::uint64_t seed, const ExercisePlan& plan,
                        CalibrationLog print = {});

    // Simulated: plays up to `seconds` of exercise time (from 0, non-decreasing).
    void advanceTo(double seconds);
    // Live: every device's pose by role (stage space) and the controllers' triggers (left,
    // right) at `seconds` of exercise time (non-decreasing); judged at once.
    void addDevices(double seconds, const PerBodyPart<Pose>& devices, const std::array<bool, 2>& triggers);
    // Live, once the exercises are over (phase Done): the avatar posed on the devices and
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
    void step(double t);
    // One sample of the devices, judged; `user`: the simulated user's joints then, or null live.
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
    std::optional<SimulatedDeviceStream> stream_;  // none live
    std::optional<ExercisingSimUser> user_;
    std::vector<int> partOf_;  // body part by device index, -1 for none
    PerBodyPart<Pose> devices_{};
    PerBodyPart<bool> seen_{};
    std::array<bool, 2> trigger_{};  // as the controllers report it
    std::vector<glm::dmat4> world_;
    SpringBones springBones_;      // the avatar's; none live (the headset's stage swings its own)
    bool springBonesOn_ = false;
    SpringBoneAnimator springs_;   // on world_, each sample
    bool posed_ = false;
    TouchPromptSequence touches_;
    std::vector<TouchOutcome> outcomes_;
    BasketballGame game_;
    ExercisePhase phase_ = ExercisePhase::FreeMovement;
    double time_ = 0, phaseStart_ = 0, promptStart_ = 0, roundStart_ = 0;
    std::optional<double> pending_;  // the stream's next sample time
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
