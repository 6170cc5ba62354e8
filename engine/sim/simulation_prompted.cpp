#include "simulation_prompted.h"

#include <cmath>

#include "simulation_motions.h"

namespace fa {
namespace {

using namespace sim;

// The scripts' lengths for one pass of each movement, repeated as long as the prompt lasts.
constexpr double kHeadMovementSeconds = 8.0;
constexpr double kLegSwingSeconds = 2.8;
constexpr double kCircleReverseSeconds = 10.0;
constexpr double kWalkSeconds = 5.0;

SimActivity asked(SessionPrompt p) {
    switch (p) {
        case SessionPrompt::TPose: return SimActivity::TPose;
        case SessionPrompt::ArmCircles: return SimActivity::ArmCircles;
        case SessionPrompt::HeadRotations: return SimActivity::HeadRotations;
        case SessionPrompt::LeftLegSwings: return SimActivity::LeftLegSwings;
        case SessionPrompt::RightLegSwings: return SimActivity::RightLegSwings;
        case SessionPrompt::WalkIn: return SimActivity::WalkIn;
        case SessionPrompt::None:
        case SessionPrompt::Done: return SimActivity::Standing;
    }
    return SimActivity::Standing;
}

bool isExercise(SimActivity a) {
    return a == SimActivity::ArmCircles || a == SimActivity::HeadRotations || a == SimActivity::LeftLegSwings ||
           a == SimActivity::RightLegSwings;
}

bool armsUp(SimActivity a) { return a == SimActivity::TPose || a == SimActivity::ArmCircles || a == SimActivity::WalkIn; }

}  // namespace

const char* sessionPromptText(SessionPrompt p) {
    switch (p) {
        case SessionPrompt::None: return "stand in front of the mirror";
        case SessionPrompt::TPose: return "stand in a T-pose and press the trigger";
        case SessionPrompt::ArmCircles: return "circle both arms, straight, until told to stop";
        case SessionPrompt::HeadRotations: return "stop; arms down, nod, turn and circle your head";
        case SessionPrompt::LeftLegSwings: return "stop; on your right leg, swing the left leg straight: forward, sideways, circles";
        case SessionPrompt::RightLegSwings: return "stop; now on your left leg, swing the right leg";
        case SessionPrompt::WalkIn: return "stop; walk into the avatar, stand in a T-pose and press the trigger";
        case SessionPrompt::Done: return "done: calibration is over";
    }
    return "?";
}

const char* simActivityName(SimActivity a) {
    switch (a) {
        case SimActivity::Standing: return "standing";
        case SimActivity::TPose: return "T-pose";
        case SimActivity::ArmCircles: return "arm circles";
        case SimActivity::HeadRotations: return "head rotations";
        case SimActivity::LeftLegSwings: return "left leg swings";
        case SimActivity::RightLegSwings: return "right leg swings";
        case SimActivity::WalkIn: return "walk-in";
    }
    return "?";
}

PromptedSimUser::PromptedSimUser(const SimulatedBody& body, const SimStyle& style, const SimPlacement& place,
                                 PromptedUserTiming timing)
    : body_(body), style_(style), place_(place), timing_(timing) {}

void PromptedSimUser::prompt(SessionPrompt prompt, double time) {
    if (prompt == prompt_) return;
    prompt_ = prompt;
    promptTime_ = time;
    SimActivitySpan& current = spans_.back();
    // An exercise goes on a moment after "stop", then winds down; anything else is simply left
    // when the next thing starts.
    if (isExercise(current.activity))
        current.end = std::max(current.start, time + timing_.stopSeconds) + timing_.fadeSeconds;
    nextStart_ = std::max(time + timing_.reactSeconds, isExercise(current.activity) ? current.end : time);
}

bool PromptedSimUser::pressing(const SimActivitySpan& span, double firstPress, double t) const {
    if (t < firstPress) return false;
    const int k = static_cast<int>((t - firstPress) / timing_.pressRetrySeconds);
    const double pressAt = firstPress + k * timing_.pressRetrySeconds;
    // Press again only while the session still asks (a press it took moves the prompt on).
    const bool stillAsked = asked(prompt_) == span.activity || promptTime_ > pressAt;
    return stillAsked && t < pressAt + 0.3;
}

SimBodyState PromptedSimUser::exercise(const SimActivitySpan& span, double t) {
    SimBodyState s = standing(body_, style_, t);
    place(s, place_);
    if (atSpot_) {
        s.origin = place_.walkinSpot + place_.walkinMisalignment;
        s.yaw = place_.walkinYaw;
    }
    const SimActivity before = spans_.size() > 1 ? spans_[spans_.size() - 2].activity : SimActivity::Standing;
    const double lower = armsUp(before) ? smooth(span.start, span.start + 1.0, t) : 1.0;  // arms coming down
    switch (span.activity) {
        case SimActivity::Standing: setArms(s, blend(kArmT, kArmDown, lower), 0.1); break;
        case SimActivity::TPose:
            setArms(s, blend(kArmDown, kArmT, smooth(span.start, span.start + 1.0, t)), 0.05);
            if (pressing(span, span.start + 1.5, t)) s.trigger[style_.pressHand] = true;
            break;
        case SimActivity::ArmCircles:
            armCircles(s, style_, t, span.start, std::isinf(span.end) ? 1e9 : span.end, kCircleReverseSeconds);
            break;
        case SimActivity::HeadRotations:
            setArms(s, blend(kArmT, kArmDown, lower), 0.1);
            headExercise(s, style_, t, span.start, std::isinf(span.end) ? 1e9 : span.end, kHeadMovementSeconds);
            break;
        case SimActivity::LeftLegSwings:
        case SimActivity::RightLegSwings:
            legSwing(s, body_, style_, t, span.start, std::isinf(span.end) ? 1e9 : span.end,
                     span.activity == SimActivity::LeftLegSwings ? 0 : 1, kLegSwingSeconds);
            break;
        case SimActivity::WalkIn: {
            const double arrive = span.start + kWalkSeconds;
            if (t < arrive) {
                walk(s, body_, place_, t, span.start, arrive);
            } else {
                atSpot_ = true;
                s.origin = place_.walkinSpot + place_.walkinMisalignment;
                s.yaw = place_.walkinYaw;
                setArms(s, blend(kArmDown, kArmT, smooth(arrive, arrive + 1.0, t)), 0.05);
                if (pressing(span, arrive + 1.5, t)) s.trigger[style_.pressHand] = true;
            }
            break;
        }
    }
    return s;
}

SimBodyState PromptedSimUser::stateAt(double t) {
    const SimActivity wanted = asked(prompt_);
    if (wanted != spans_.back().activity && t >= nextStart_) {
        if (!isExercise(spans_.back().activity)) spans_.back().end = nextStart_;
        spans_.push_back({wanted, nextStart_});
    }
    return exercise(spans_.back(), t);
}

}  // namespace fa
