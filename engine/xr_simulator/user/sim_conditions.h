#pragma once
// FITTED_AVATARS_SIM_CONDITIONS=N: the study in the headset (`study --xr`, issue 7) runs its
// participant's conditions one after another in one session, each its exercises and then its
// questionnaire, and the runtime's scripted user does the same N times. It cannot see where the
// session is, so both sides keep one rule (headset_exercises.h): condition 1 counts from the
// playback's clock zero as before (the walk-in press, or with FITTED_AVATARS_SIM_START=exercises
// the first frame), and condition k+1 from the frame its user lets go of the trigger on the
// previous questionnaire's "done", the frame the session's panel takes the click in; the room
// and the mirror (with the panel beside it) stand where the root tracker and the HMD are then.
#include <cstdint>
#include <optional>

#include "sim_playback.h"
#include "sim_pointing.h"

namespace fa::xrsim {

// FITTED_AVATARS_SIM_CONDITIONS: 1 when unset or empty (every session as before), else a whole
// number 1..8. Throws InputError naming the variable for anything else.
int simConditions(const std::string& conditions);  // FITTED_AVATARS_SIM_CONDITIONS's text

// Conditions 2..`conditions` after the first's questionnaire, whose "done" click is at frame
// `doneClick`: for each, the exercises' script of the built-in user (`body`, `seed`; `play`
// as FITTED_AVATARS_SIM_EXERCISES says) from the previous click, then the pointing user
// answering `answers` with the panel placed for the HMD at that click. Returns what it did,
// for the log.
std::string appendLaterConditions(Playback& playback, int conditions, const SimAnswers& answers, size_t doneClick,
                                  const SimulatedBody& body, std::uint64_t seed, bool play, std::uint64_t exerciseSeed);

}  // namespace fa::xrsim
