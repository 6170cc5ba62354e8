#pragma once
// The simulated user of a live session: instead of playing a fixed script it does what the
// session's prompt asks, from a moment after the prompt appears (a person reads it first), and
// stops a moment after the prompt moves on (it circles its arms until the session says the
// shoulders converged). Its movements are the scripts' (simulation_motions.h).
#include <limits>
#include <vector>

#include "simulation_scripts.h"

namespace fa {

// What the session asks of the user.
enum class SessionPrompt {
    None,            // nothing yet: stand
    TPose,           // step 1: T-pose, press the trigger
    ArmCircles,      // step 2a
    HeadRotations,   // step 2b
    LeftLegSwings,   // step 2c, left leg (standing on the right)
    RightLegSwings,  // step 2c, right leg
    WalkIn,          // step 4: walk into the avatar, T-pose, press the trigger
    Done,            // calibration over: stand
};
const char* sessionPromptText(SessionPrompt prompt);  // the words shown to the user

// What the simulated user is doing.
enum class SimActivity { Standing, TPose, ArmCircles, HeadRotations, LeftLegSwings, RightLegSwings, WalkIn };
const char* simActivityName(SimActivity activity);

struct PromptedUserTiming {
    double reactSeconds = 0.8;  // from a prompt appearing to starting what it asks
    double stopSeconds = 0.4;   // from "stop" (the prompt moving on) to slowing down
    double fadeSeconds = 0.8;   // an exercise winds down over this long
    double pressRetrySeconds = 2.5;  // a press the session did not take is tried again
};

struct SimActivitySpan {
    SimActivity activity = SimActivity::Standing;
    double start = 0;
    double end = std::numeric_limits<double>::infinity();  // when it had wound down
};

class PromptedSimUser {
public:
    PromptedSimUser(const SimulatedBody& body, const SimStyle& style, const SimPlacement& place,
                    PromptedUserTiming timing = {});

    // The session shows `prompt` from `time` on (times non-decreasing).
    void prompt(SessionPrompt prompt, double time);
    // The body at `time` (non-decreasing, not before the last prompt).
    SimBodyState stateAt(double time);

    // Everything it did so far, the current activity last (its end infinite while it lasts).
    const std::vector<SimActivitySpan>& activities() const { return spans_; }

private:
    SimBodyState exercise(const SimActivitySpan& span, double t);
    bool pressing(const SimActivitySpan& span, double firstPress, double t) const;

    SimulatedBody body_;
    SimStyle style_;
    SimPlacement place_;
    PromptedUserTiming timing_;
    SessionPrompt prompt_ = SessionPrompt::None;
    double promptTime_ = 0;
    std::vector<SimActivitySpan> spans_{SimActivitySpan{}};
    double nextStart_ = 0;  // when the activity the prompt asks for begins
    bool atSpot_ = false;   // walked to the walk-in spot
};

}  // namespace fa
