// The simulator runtime's user doing the headset's embodiment exercises (headset_exercises.h)
// after its calibration script. The runtime cannot hear the session's prompts, so the user
// follows a script made from what both sides know: the exercise seed gives the prompts' order
// and the game's rounds, the times give when each comes, and the walk-in press (found in the
// calibration recording, as the session's profile keeps it) is the clock's zero and the
// room's place. Prompt k is touched in its slot (free movement + k slots), then the hand rests;
// ball r is reached in its slot after the prompts, the trigger pressed once the user's own palm
// is on the ball, carried over the basket and let go. The session judges all of it on the
// avatar's joints, so a prompt or a ball the avatar misses is missed, as it would be for a
// person who trusted the mirror less than their hands.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.h"
#include "headset_exercises.h"
#include "sim_playback.h"
#include "simulation_prompted_exercises.h"
#include "touch_prompts.h"

namespace fa::xrsim {
namespace {

constexpr double kOnTarget = 0.03;       // m: the user's own palm this near the ball or the rim's middle
constexpr double kHoldBeforeCarry = 0.3;  // s the trigger is held on the ball before carrying it
constexpr double kGiveUpReach = 3.0;      // s: a reach that does not get there presses or lets go anyway
constexpr double kOverRim = 0.05;         // m above the rim the ball is let go

struct Round {
    int side = 0;  // 0 left, 1 right: the ball's colour
    Vec3 ball{0.0}, over{0.0};
};

// The walk-in press: the last trigger of either controller going down in the calibration's
// first `frames` frames (all of them by default), and the frame it is in.
int walkinPressFrame(const Recording& rec, size_t frames = SIZE_MAX) {
    std::vector<bool> down(rec.devices.size(), false);
    int press = -1;
    for (size_t f = 0; f < rec.frames.size() && f < frames; ++f)
        for (const DeviceSample& s : rec.frames[f].samples) {
            if (s.trigger && !down[s.device]) press = static_cast<int>(f);
            down[s.device] = s.trigger;
        }
    if (press < 0) throw InputError("simulator: the calibration recording has no trigger press for the exercises' clock");
    return press;
}

// The pose of device `id` at frame `f` or, lost there, the nearest frame before it that has it.
Pose poseAt(const Recording& rec, int f, const std::string& id) {
    int device = -1;
    for (size_t d = 0; d < rec.devices.size(); ++d)
        if (rec.devices[d].id == id) device = static_cast<int>(d);
    for (; f >= 0 && device >= 0; --f)
        for (const DeviceSample& s : rec.frames[f].samples)
            if (s.device == device) return s.pose;
    throw InputError("simulator: device '" + id + "' is not in the calibration recording");
}

}  // namespace

Recording fromWalkinPress(Recording rec, size_t calibrationFrames) {
    const int press = walkinPressFrame(rec, calibrationFrames);
    Frame first = rec.frames[press];
    for (size_t d = 0; d < rec.devices.size(); ++d) {
        bool held = false;
        for (const DeviceSample& s : first.samples) held = held || s.device == static_cast<int>(d);
        if (!held) first.samples.push_back({static_cast<int>(d), poseAt(rec, press, rec.devices[d].id), false});
    }
    rec.frames.erase(rec.frames.begin(), rec.frames.begin() + press);
    rec.frames.front() = std::move(first);
    // The press's trigger stays down a few frames: let go from the start, as one still user.
    std::vector<bool> released(rec.devices.size(), false);
    for (Frame& f : rec.frames) {
        bool anyHeld = false;
        for (DeviceSample& s : f.samples) {
            if (!s.trigger) released[s.device] = true;
            if (!released[s.device]) s.trigger = false, anyHeld = true;
        }
        if (!anyHeld && &f != &rec.frames.front()) break;
    }
    for (auto& [key, value] : rec.metadata)
        if (key == "source") value += " (from the walk-in press: FITTED_AVATARS_SIM_START=exercises)";
    return rec;
}

std::optional<bool> simExercisesPlayed(const std::string& exercises) {
    if (exercises.empty()) return std::nullopt;
    const std::string& m = exercises;
    if (m != "play" && m != "stand")
        throw InputError("FITTED_AVATARS_SIM_EXERCISES '" + m + "' is not play or stand");
    return m == "play";
}

namespace {

// The script, in seconds since the press: the prompts in their order, the basketball rounds,
// when the touches and the balls begin, and when the script ends.
struct ExercisePlan {
    std::vector<TouchPrompt> prompts;
    std::vector<Round> rounds;
    double touchesFrom = 0, ballsFrom = 0, until = 0;
};

ExercisePlan planExercises(const HeadsetExerciseTimes& times, const BasketballRoom& room, std::uint64_t exerciseSeed,
                           bool play) {
    ExercisePlan plan;
    TouchPromptSequence order(exerciseSeed);
    for (int k = 0; k < times.touchPrompts; ++k, order.skip()) plan.prompts.push_back(order.current());
    BasketballGame game(room, exerciseSeed);
    for (int r = 0; r < times.balls; ++r, game.skipRound())
        plan.rounds.push_back({game.ball().colour == BasketballGame::Hand::Left ? 0 : 1, game.ball().position,
                               game.basket() + Vec3(0, kOverRim, 0)});
    plan.touchesFrom = times.freeSeconds;
    plan.ballsFrom = plan.touchesFrom + times.touchPrompts * times.touchSlotSeconds;
    // Standing still, long enough for every prompt and the first round to run out at the session.
    plan.until = play ? plan.ballsFrom + times.balls * times.ballSlotSeconds + 1.0
                      : times.freeSeconds + times.touchPrompts * times.touchGiveUpSeconds + times.ballGiveUpSeconds +
                            2.0;
    return plan;
}

// The throwing hand through a round: to the ball, holding it, carrying it over the basket,
// letting go; each move given up after a while, as a person would.
class BallHand {
public:
    // A frame at time t of round r; read: the round's ball has been shown long enough to act on.
    template <class PalmNear>
    void step(ExercisingSimUser& user, const Round& b, int r, double t, bool read, PalmNear palmNear) {
        if (r != round_) {
            round_ = r;
            hand_ = Hand::ToBall;
            user.rest(0);
            user.rest(1);
        }
        if (!read) {
            since_ = t;
        } else if (hand_ == Hand::ToBall) {
            user.reach(b.side, b.ball, false);
            if (palmNear(b.side, b.ball) || t - since_ > kGiveUpReach) hand_ = Hand::OnBall, since_ = t;
        } else if (hand_ == Hand::OnBall) {
            user.reach(b.side, b.ball, true);
            if (t - since_ > kHoldBeforeCarry) hand_ = Hand::ToBasket, since_ = t;
        } else if (hand_ == Hand::ToBasket) {
            user.reach(b.side, b.over, true);
            if (palmNear(b.side, b.over) || t - since_ > kGiveUpReach) hand_ = Hand::LetGo, since_ = t;
        } else {
            user.reach(b.side, b.over, false);
            if (t - since_ > 0.5) user.rest(b.side);
        }
    }

private:
    enum class Hand { ToBall, OnBall, ToBasket, LetGo } hand_ = Hand::ToBall;
    int round_ = -1;
    double since_ = 0;
};

}  // namespace

SimExerciseFrames simExerciseScript(const SimulatedBody& body, std::uint64_t seed, bool play, std::uint64_t exerciseSeed,
                                    double zero, double after,
                                    const std::function<Pose(const std::string& id)>& poseAtZero) {
    const HeadsetExerciseTimes times;
    // The same person as the calibration's (simulation.h: one seed, one person, one set of
    // devices), reporting with the same noise and no outages of the calibration's.
    SimulatedDeviceStream stream(body, seed, SimulationOptions{});
    SimExerciseFrames out;
    for (const RecordedDevice& d : stream.devices()) out.ids.push_back(d.id);
    const double press = zero;
    const BasketballRoom room = exerciseRoomAt(poseAtZero(stream.ids()[index(BodyPart::Root)]),
                                               poseAtZero(stream.ids()[index(BodyPart::Head)]));

    const ExercisePlan plan = planExercises(times, room, exerciseSeed, play);
    const std::vector<TouchPrompt>& prompts = plan.prompts;
    const double touchesFrom = plan.touchesFrom, ballsFrom = plan.ballsFrom, until = plan.until;

    ExercisingSimUser user(body, stream.style(), homeAfterWalkin(stream.placement()));
    const double end = after;
    if (play) user.moveFreely(end, press + times.freeSeconds - end);
    double t = stream.nextTime();
    while (t <= end) t = stream.nextTime();
    SimJoints last;
    bool haveLast = false;
    BallHand ballHand;
    auto palmNear = [&](int side, const Vec3& p) { return haveLast && glm::distance(simPalm(last, side), p) < kOnTarget; };
    for (; t - press < until; t = stream.nextTime()) {
        const double s = t - press;
        if (play && s >= touchesFrom && s < ballsFrom) {
            const int k = static_cast<int>((s - touchesFrom) / times.touchSlotSeconds);
            const double inSlot = s - touchesFrom - k * times.touchSlotSeconds;
            user.rest(0);
            user.rest(1);
            if (inSlot >= times.readSeconds)
                user.touch(prompts[k].hand == HumanBone::LeftHand ? 0 : 1, prompts[k].target);
        } else if (play && s >= ballsFrom && s < ballsFrom + times.balls * times.ballSlotSeconds) {
            const int r = static_cast<int>((s - ballsFrom) / times.ballSlotSeconds);
            const double inSlot = s - ballsFrom - r * times.ballSlotSeconds;
            ballHand.step(user, plan.rounds[r], r, t, inSlot >= times.readSeconds, palmNear);
        } else if (play && s >= ballsFrom) {
            user.rest(0);
            user.rest(1);
        }
        out.frames.push_back(stream.frame(t, user.stateAt(t), last));
        haveLast = true;
    }
    return out;
}

Recording appendSimExercises(Recording rec, const SimulatedBody& body, std::uint64_t seed, const SimEnvironment& environment) {
    const std::optional<bool> play = simExercisesPlayed(environment.exercises);
    if (!play || rec.frames.empty()) return rec;
    const int pressFrame = walkinPressFrame(rec);
    SimExerciseFrames script = simExerciseScript(body, seed, *play, parseExerciseSeed(environment.exerciseSeed),
                                                 rec.frames[pressFrame].time, rec.frames.back().time,
                                                 [&](const std::string& id) { return poseAt(rec, pressFrame, id); });
    std::vector<int> toRecording;
    for (const std::string& id : script.ids) {
        int found = -1;
        for (size_t i = 0; i < rec.devices.size(); ++i)
            if (rec.devices[i].id == id) found = static_cast<int>(i);
        if (found < 0) throw std::logic_error("simulator: the exercise stream's device " + id + " is not the calibration's");
        toRecording.push_back(found);
    }
    for (Frame& frame : script.frames) {
        for (DeviceSample& d : frame.samples) d.device = toRecording[d.device];
        rec.frames.push_back(std::move(frame));
    }
    return rec;
}

}  // namespace fa::xrsim
