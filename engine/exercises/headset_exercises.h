#pragma once
// The embodiment exercises in the headset (§4.2.2), as both sides of the OpenXR boundary know
// them: the session (app/xr_exercises.h) asks and judges, and the simulator runtime's user
// (xr_simulator/user/sim_exercises.cpp) must do what it will be asked without hearing it. A person
// reads the prompt; the simulated user follows a script made from the same seed and the same
// times, so the two agree on which prompt comes when and where each ball and basket appear.
//   the clock      seconds since the walk-in press (profile.walkin->time): the session's
//                  exercises begin when calibration is done, the runtime knows its own press;
//                  with --profile, the first frame every device is tracked (the runtime's
//                  playback begins at its press); in the study (`study --xr`) condition 1 so,
//                  and condition k+1 at the frame the panel takes the click on condition k's
//                  "done" (the runtime's user let go of its trigger there: sim_conditions.h);
//   the seed       FITTED_AVATARS_EXERCISE_SEED (default 1): the touch prompts' order
//                  (TouchPromptSequence) and the game's rounds (BasketballGame);
//   the room       under the root tracker at the press (at the clock's zero), facing where the
//                  HMD faced then (the mirror), so the balls and baskets are where the
//                  runtime's script puts them.
#include <cstdint>
#include <string>

#include "basketball_game.h"
#include "pose.h"

namespace fa {

struct HeadsetExerciseTimes {
    double freeSeconds = 6;          // free movement in front of the mirror, from the press
    int touchPrompts = 4;            // prompts asked, one after another
    double touchGiveUpSeconds = 8;   // a prompt not met by then is passed over
    int balls = 3;                   // basketball rounds
    double ballGiveUpSeconds = 12;   // a round not played by then ends the game
    double readSeconds = 0.8;        // the simulated user reads a prompt before moving
    // The simulated user's script only: each prompt has this long from the end of the free
    // movement (prompt k from freeSeconds + k * touchSlotSeconds), each ball this long from the
    // end of the prompts. Longer than a reach and the 0.3 s hold, shorter than the give-ups.
    double touchSlotSeconds = 4;
    double ballSlotSeconds = 8;
};

// FITTED_AVATARS_EXERCISE_SEED's text (the app and the simulator runtime each read it): a
// whole number; 1 when empty. Throws InputError naming the variable for anything else.
std::uint64_t parseExerciseSeed(const std::string& text);

// The game's room from the root tracker's and the HMD's poses at the walk-in press (stage
// space): centred on the floor under the root tracker, facing the HMD's horizontal forward
// (-Z where it looks straight up or down).
BasketballRoom exerciseRoomAt(const Pose& root, const Pose& hmd);

}  // namespace fa
