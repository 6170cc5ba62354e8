#pragma once
// Every environment variable the simulator runtime reads, read in one place
// (readSimEnvironment) at the two entry points that need them: xrEnumerateInstanceExtensionProperties
// (which extensions are offered) and xrCreateInstance (everything else, for that instance).
// Each value is kept as written, empty when unset; the feature that uses it parses it and names
// the variable in its message. The table in this folder's README.md lists them all.
#include <string>

namespace fa::xrsim {

struct SimEnvironment {
    // The runtime: FITTED_AVATARS_SIM_VIEW, _FRAMES, _FRAMES_EVERY, _PACE, _SPACES, _FORMATS,
    // _CONTROLLER, _TRACKERS, _DEPTH.
    std::string view, frames, framesEvery, renderEvery, pace, spaces, formats, controller, trackers, depth;
    // The user it plays: _RECORDING, _SEED, _START, _ROLES, _SWAP, _CHOOSE, _CONDITIONS,
    // _EXERCISES, _ANSWERS.
    std::string recording, seed, start, roles, swap, choose, conditions, exercises, answers;
    // FITTED_AVATARS_EXERCISE_SEED: the session's, which the scripted user must share.
    std::string exerciseSeed;
    // Tracking faults: _DROPOUT, _RESERIAL, _GARBAGE.
    std::string dropout, reserial, garbage;
};

SimEnvironment readSimEnvironment();

}  // namespace fa::xrsim
