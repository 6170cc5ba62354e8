#include "sim_playback.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "error.h"
#include "headset_exercises.h"
#include "recording_io.h"
#include "sim_conditions.h"
#include "sim_pointing.h"
#include "simulation.h"
#include "simulation_outages.h"
#include "text.h"

namespace fa::xrsim {

int Playback::frameAt(std::int64_t offsetNs) const {
    auto it = std::upper_bound(frameOffsetNs.begin(), frameOffsetNs.end(), offsetNs);
    return static_cast<int>(it - frameOffsetNs.begin()) - 1;
}

namespace {

// Roles as a runtime with a headset, two controllers and three role-assigned trackers would
// report them. In the first frame where all six devices are tracked: seen along the HMD's
// horizontal right axis, the controller further left is /user/hand/left; the highest tracker
// is the waist and of the other two the one further left is the left foot. Without such a
// frame, the recording's device order (first controller left, first tracker waist, ...).
// The application must not rely on these roles (session-flow.md: step 1 decides), which is
// why a guess from geometry is good enough here. FITTED_AVATARS_SIM_ROLES=order skips the
// geometry, so that tests can hand the application roles that are wrong.
std::array<int, kUserPathCount> chooseRoles(const Recording& rec, bool inOrder, std::string& out_rule) {
    std::vector<int> controllers, trackers;
    int hmd = -1;
    for (int i = 0; i < static_cast<int>(rec.devices.size()); ++i) {
        switch (rec.devices[i].kind) {
            case DeviceKind::Hmd: hmd = i; break;
            case DeviceKind::Controller: controllers.push_back(i); break;
            case DeviceKind::Tracker: trackers.push_back(i); break;
        }
    }
    if (hmd < 0 || controllers.size() != 2 || trackers.size() != 3)
        throw InputError("simulator: the recording needs one hmd, two controllers and three trackers");
    std::array<int, kUserPathCount> roles = {hmd, controllers[0], controllers[1], trackers[0], trackers[1], trackers[2]};
    out_rule = "roles in the recording's device order";
    if (inOrder) return roles;
    for (const Frame& frame : rec.frames) {
        if (frame.samples.size() != static_cast<size_t>(kUserPathCount)) continue;
        std::vector<const Pose*> pose(rec.devices.size());
        for (const DeviceSample& s : frame.samples) pose[s.device] = &s.pose;
        Vec3 right = rightOf(*pose[hmd]);
        right.y = 0;
        if (glm::length(right) < 1e-6) continue;
        right = glm::normalize(right);
        auto side = [&](int device) { return glm::dot(pose[device]->position - pose[hmd]->position, right); };
        if (side(controllers[0]) > side(controllers[1])) std::swap(controllers[0], controllers[1]);
        std::sort(trackers.begin(), trackers.end(),
                  [&](int a, int b) { return pose[a]->position.y > pose[b]->position.y; });
        if (side(trackers[1]) > side(trackers[2])) std::swap(trackers[1], trackers[2]);
        roles = {hmd, controllers[0], controllers[1], trackers[0], trackers[1], trackers[2]};
        out_rule = "roles from the geometry at " + std::to_string(frame.time) + " s";
        break;
    }
    return roles;
}

// FITTED_AVATARS_SIM_START: `calibration` (or unset) from the calibration's first frame,
// `exercises` from the walk-in press (fromWalkinPress).
bool simStartsAtExercises(const std::string& start) {
    if (start.empty() || start == "calibration") return false;
    if (start == "exercises") return true;
    throw InputError("FITTED_AVATARS_SIM_START '" + start + "' is not calibration or exercises");
}

}  // namespace

Playback makePlayback(Recording recording, bool rolesInOrder) {
    Playback p;
    p.recording = std::move(recording);
    const std::array<int, kUserPathCount> roles = chooseRoles(p.recording, rolesInOrder, p.roleRule);
    std::vector<int> roleOfDevice(p.recording.devices.size(), -1);
    for (int r = 0; r < kUserPathCount; ++r) {
        roleOfDevice[roles[r]] = r;
        p.deviceIds[r] = p.recording.devices[roles[r]].id;
    }
    const double t0 = p.recording.frames.empty() ? 0.0 : p.recording.frames.front().time;
    for (const Frame& frame : p.recording.frames) {
        auto& slots = p.frames.emplace_back();
        for (const DeviceSample& s : frame.samples) slots[roleOfDevice[s.device]] = SimSample{s.pose, s.trigger};
        p.frameOffsetNs.push_back(std::llround((frame.time - t0) * 1e9));
    }
    return p;
}

std::string applyOutages(Playback& p, const std::vector<SimOutage>& outages) {
    std::string said;
    for (const SimOutage& o : outages) {
        const int role = static_cast<int>(userPathOf(o.part));
        const auto from = std::llround(o.start * 1e9), to = std::llround((o.start + o.seconds) * 1e9);
        int taken = 0;
        for (size_t f = 0; f < p.frames.size(); ++f)
            if (p.frameOffsetNs[f] >= from && p.frameOffsetNs[f] < to && p.frames[f][role]) {
                p.frames[f][role].reset();
                ++taken;
            }
        said += formatText("%s%s not tracked from %.2f s to %.2f s (%d frames)", said.empty() ? "" : "; ",
                           userPathText(static_cast<UserPath>(role)), o.start, o.start + o.seconds, taken);
    }
    return said;
}

Playback loadPlayback(const SimEnvironment& env) {
    // Read first, so that a bad list fails before a long simulation.
    const std::vector<SimOutage> outages = parseSimOutages(env.dropout);
    const std::vector<SimRoleSwap> swaps = parseSimRoleSwaps(env.swap);
    const bool calibrationSkipped = simStartsAtExercises(env.start);
    const std::optional<std::string> choice = simChoice(env.choose);
    if (choice && calibrationSkipped)
        throw InputError("simulator: FITTED_AVATARS_SIM_CHOOSE chooses before calibrating, and "
                         "FITTED_AVATARS_SIM_START=exercises skips the calibration (a session with --profile shows no "
                         "chooser)");
    const int conditions = simConditions(env.conditions);
    const bool builtInUser = env.recording.empty();
    // Read here only for more than one condition: otherwise the modes are as before.
    const std::optional<bool> play = conditions > 1 && builtInUser ? simExercisesPlayed(env.exercises) : std::nullopt;
    if (conditions > 1 && !play)
        throw InputError("simulator: FITTED_AVATARS_SIM_CONDITIONS " + std::to_string(conditions) +
                         " needs the built-in simulated user with FITTED_AVATARS_SIM_EXERCISES play or stand");
    std::uint64_t seed = 1;
    if (!env.seed.empty()) seed = std::strtoull(env.seed.c_str(), nullptr, 10);
    Playback p;
    if (!env.recording.empty()) {
        if (calibrationSkipped)
            throw InputError("simulator: FITTED_AVATARS_SIM_START=exercises needs the built-in simulated user, not "
                             "FITTED_AVATARS_SIM_RECORDING's file");
        if (!env.exercises.empty())
            throw InputError("simulator: FITTED_AVATARS_SIM_EXERCISES needs the built-in simulated user, not "
                             "FITTED_AVATARS_SIM_RECORDING's file");
        p = makePlayback(readRecording(env.recording), env.roles == "order");
    } else {
        Recording calibration = simulate(SimScript::Calibration, SimulatedBody{}, seed).recording;
        const size_t calibrationFrames = calibration.frames.size();
        Recording rec = appendSimExercises(std::move(calibration), SimulatedBody{}, seed, env);
        if (calibrationSkipped) rec = fromWalkinPress(std::move(rec), calibrationFrames);
        p = makePlayback(std::move(rec), env.roles == "order");
    }
    if (!outages.empty()) p.roleRule += "; FITTED_AVATARS_SIM_DROPOUT: " + applyOutages(p, outages);
    if (const std::string lost = applyReserials(p, env.reserial); !lost.empty()) p.roleRule += "; FITTED_AVATARS_SIM_RESERIAL: " + lost;
    if (const std::string garbage = applyGarbagePoses(p, env.garbage); !garbage.empty())
        p.roleRule += "; FITTED_AVATARS_SIM_GARBAGE: " + garbage;
    // After its calibration the simulated user answers the session's questionnaire (sim_pointing.h).
    // With FITTED_AVATARS_SIM_CONDITIONS it does the exercises and the questionnaire again, each
    // time from the last "done" (sim_conditions.h).
    const std::optional<SimAnswers> answers = simAnswers(env.answers, builtInUser);
    if (conditions > 1 && !answers)
        throw InputError("simulator: FITTED_AVATARS_SIM_CONDITIONS " + std::to_string(conditions) +
                         " needs the questionnaire answered (FITTED_AVATARS_SIM_ANSWERS is 'none')");
    if (answers) {
        size_t doneClick = 0;
        const std::string said = appendPointingUser(p, *answers, calibrationSkipped, &doneClick);
        p.roleRule += "; " + said;
        if (conditions > 1) {
            if (doneClick == 0) throw InputError("simulator: FITTED_AVATARS_SIM_CONDITIONS: " + said);
            p.roleRule += "; " + appendLaterConditions(p, conditions, *answers, doneClick, SimulatedBody{}, seed, *play,
                                                          parseExerciseSeed(env.exerciseSeed));
        }
    }
    // Last: from START the roles trade devices, the pointing user's frames too.
    if (!swaps.empty()) p.roleRule += "; FITTED_AVATARS_SIM_SWAP: " + applyRoleSwaps(p, swaps);
    // Before everything, so that the times above count from the calibration's own start.
    if (choice) p.roleRule += "; " + prependChooserPointing(p, *choice);
    return p;
}

}  // namespace fa::xrsim
