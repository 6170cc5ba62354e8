#pragma once
// What the simulated room holds: a recording (recording-v1.md) played back as the six devices
// of an OpenXR system. Each device gets the OpenXR user path a real runtime would give it;
// poses are looked up by time, never interpolated, so in fast pacing the application sees
// exactly the recorded samples.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pose.h"
#include "recording.h"
#include "simulation.h"
#include "sim_environment.h"
#include "user_path.h"

namespace fa::xrsim {

// The six places a device can have in the OpenXR path tree: UserPath (user_path.h).

struct SimSample {
    Pose pose;             // stage space; controllers: grip pose
    bool trigger = false;  // controllers only
};

// FITTED_AVATARS_SIM_RESERIAL (sim_reserial.cpp): a tracker found again under a new serial at
// that frame.
struct SimReconnect {
    int role = 0;   // a UserPath, one of the trackers'
    int frame = 0;  // the first frame it is back in
};

struct Playback {
    Recording recording;
    // Per frame of the recording and per role: the sample, or nothing where that device was
    // not tracked at that frame.
    std::vector<std::array<std::optional<SimSample>, kUserPathCount>> frames;
    std::vector<std::int64_t> frameOffsetNs;  // frame time minus the first frame's, nanoseconds
    std::array<std::string, kUserPathCount> deviceIds;  // the recording's id in each role
    std::string roleRule;                              // how the roles were chosen, for the log
    std::vector<SimReconnect> reconnects;              // in frame order

    // The last frame at or before offsetNs; -1 before the first.
    int frameAt(std::int64_t offsetNs) const;
};

// FITTED_AVATARS_SIM_RECORDING=FILE, or, unset, the built-in simulated user doing the
// calibration script (seed FITTED_AVATARS_SIM_SEED, default 1); with
// FITTED_AVATARS_SIM_DROPOUT=ROLE:START:SECONDS[,...] (simulation_outages.h) the device in that
// role is not tracked for SECONDS from START (seconds after the first frame). Throws
// InputError for a bad file, a recording without one hmd, two controllers and three trackers,
// or a bad dropout list; FITTED_AVATARS_SIM_SWAP (below) is applied last.
Playback loadPlayback(const SimEnvironment& environment);

// FITTED_AVATARS_SIM_EXERCISES (sim_exercises.cpp): `calibration`, the built-in user's
// calibration script (`body`, `seed`), with the same user's embodiment exercises after it, as
// headset_exercises.h has the session ask for them: `play` does them, `stand` stands still
// through them (every prompt and round then runs out). Unset or empty: `calibration` as it is.
// Throws InputError for another value.
Recording appendSimExercises(Recording calibration, const SimulatedBody& body, std::uint64_t seed,
                             const SimEnvironment& environment);

// FITTED_AVATARS_SIM_EXERCISES read: nothing where unset or empty, else whether the user plays
// (`play`) or stands (`stand`). Throws InputError for another value.
std::optional<bool> simExercisesPlayed(const std::string& exercises);

// The built-in user's exercises script (appendSimExercises's), for any clock zero: `zero` is
// the press the script counts from (seconds, on the clock of the frames before it), the room
// placed from the root's and the HMD's poses then (`poseAtZero` of a device id); the frames
// come from just after `after` (the last frame so far), in the order of `ids`' devices.
struct SimExerciseFrames {
    std::vector<std::string> ids;  // the devices' ids, the frames' device indices
    std::vector<Frame> frames;
};
SimExerciseFrames simExerciseScript(const SimulatedBody& body, std::uint64_t seed, bool play, std::uint64_t exerciseSeed,
                                    double zero, double after,
                                    const std::function<Pose(const std::string& id)>& poseAtZero);

// FITTED_AVATARS_SIM_START=exercises: the user calibrated in an earlier session, so the
// playback begins at the walk-in press (the last in the first `calibrationFrames` frames, the
// calibration's, before the exercises' ball grabs), where the exercises' script has its zero (a session
// with --profile begins its exercises at the first moment it tracks every device). The first
// frame holds every device (each at its last pose where the press frame lacks it) and no
// trigger is down until the press's is let go, so the session sees one still user and no press.
// Throws InputError where the recording has no press.
Recording fromWalkinPress(Recording recording, size_t calibrationFrames);

// Takes the device of each outage's role out of the frames in its time span, as a device
// that lost tracking (recording-v1.md: no row). Returns what it did, for the log.
std::string applyOutages(Playback& playback, const std::vector<SimOutage>& outages);

// FITTED_AVATARS_SIM_GARBAGE=ROLE:START:SECONDS[,...] (sim_garbage.cpp): the device in that role
// reports poses that are not numbers (NaN position and orientation) with every tracking flag
// set, as a faulty driver might, for SECONDS from START. Read as FITTED_AVATARS_SIM_DROPOUT's
// list (simulation_outages.h); throws InputError naming the variable for a bad one.
std::string applyGarbagePoses(Playback& playback, const std::string& garbage);

// FITTED_AVATARS_SIM_RESERIAL=ROLE:START:SECONDS[,...] (sim_reserial.cpp): the tracker in
// that role lost for SECONDS from START and found again as another device (a new serial).
// Throws InputError naming the variable for a bad list or a role that is not a tracker's.
std::string applyReserials(Playback& playback, const std::string& reserial);

// FITTED_AVATARS_SIM_SWAP=ROLE:ROLE:START[,...] (sim_swaps.cpp): from START (seconds after the
// first frame) the two roles report each other's device, as a runtime that hands a role to
// another device. Roles as FITTED_AVATARS_SIM_DROPOUT names them, two of one kind.
struct SimRoleSwap {
    UserPath a = UserPath::LeftHand, b = UserPath::RightHand;
    double start = 0;
};
std::vector<SimRoleSwap> parseSimRoleSwaps(const std::string& text);  // throws InputError
std::string applyRoleSwaps(Playback& playback, const std::vector<SimRoleSwap>& swaps);

// Roles from geometry (sim_playback.cpp says how). Exposed for the tests.
// `rolesInOrder` (FITTED_AVATARS_SIM_ROLES=order): the recording's device order instead.
Playback makePlayback(Recording recording, bool rolesInOrder = false);

}  // namespace fa::xrsim
