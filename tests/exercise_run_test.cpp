// The exercises' core (app/exercise_run.h) on its own, fed by the simulated user doing the
// exercises (exercising_user_devices.h) through a source that can take a device away: a device
// gone for longer than a moment pauses the exercises named by its role and their clock stops
// until it is back, both as events in the exercises' recording; a moment with no device at all
// is left out of their clock too; nothing is judged before every device has been seen; they are
// over (the questionnaire's turn) when the rules say; and the recording, played back into a
// second core, is judged the same, prompt by prompt.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avatar_source.h"
#include "calibrated_user_fixture.h"
#include "error.h"
#include "exercise_run.h"
#include "exercising_user_devices.h"
#include "guided_session.h"
#include "recording_io.h"

namespace fa {
namespace {

// One calibration, shared (calibrated_user_fixture.h).
using Calibrated = testing_support::CalibratedUser;
const Calibrated& calibrated() { return testing_support::calibratedUser(); }

// A file of this process's own (builds test side by side).
std::filesystem::path scratchFile(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           ("fa_test_" + std::to_string(getpid()) + "_exercise_run_" + name + ".csv");
}

ExercisePlan planOf(double freeSeconds, int touchPrompts, int balls, bool questionnaire) {
    ExercisePlan plan;
    plan.freeSeconds = freeSeconds;
    plan.touchPrompts = touchPrompts;
    plan.balls = balls;
    plan.questionnaire = questionnaire;
    return plan;
}

// The simulated user's devices, with `part`'s device (or, for none, every device: no frame at
// all) gone from `from` to `to` seconds.
class TakenAway final : public LiveDeviceSource {
public:
    TakenAway(ExercisingUserDevices& user, std::optional<int> device, double from, double to)
        : user_(user), device_(device), from_(from), to_(to) {}
    const std::vector<RecordedDevice>& devices() const override { return user_.devices(); }
    std::optional<double> nextMoment() override { return now_ = user_.nextMoment(); }
    std::optional<Frame> devicesAt(SessionPrompt prompt) override {
        std::optional<Frame> f = user_.devicesAt(prompt);
        if (!f || *now_ < from_ || *now_ >= to_) return f;
        if (!device_) return std::nullopt;
        std::erase_if(f->samples, [&](const DeviceSample& s) { return s.device == *device_; });
        return f;
    }

private:
    ExercisingUserDevices& user_;
    std::optional<int> device_;
    double from_, to_;
    std::optional<double> now_;
};

// A recording's frames, one moment each (the exercises' recording played back).
class Played final : public LiveDeviceSource {
public:
    explicit Played(const Recording& r) : r_(r) {}
    const std::vector<RecordedDevice>& devices() const override { return r_.devices; }
    std::optional<double> nextMoment() override {
        if (next_ >= r_.frames.size()) return std::nullopt;
        return r_.frames[next_].time;
    }
    std::optional<Frame> devicesAt(SessionPrompt) override { return r_.frames[next_++]; }

private:
    const Recording& r_;
    size_t next_ = 0;
};

struct Exercising {
    ExercisingUserDevices user;
    std::vector<std::string> said;
    std::unique_ptr<ExerciseRun> run;
    Exercising(const ExercisePlan& plan, std::optional<std::filesystem::path> file = std::nullopt)
        : user(calibrated().options, calibrated().result.profile) {
        const Calibrated& c = calibrated();
        ExerciseRunOptions o;
        if (file) o.recordTo = ExerciseRunOptions::File{*file, "exercise_run_test"};
        run = std::make_unique<ExerciseRun>(ExerciseSetup{c.result.profile, c.avatar.skeleton, "SA_male",
                                                          c.result.recording.wristOffset, user.room(), 1, plan},
                                            user.devices(), o, [this](const std::string& l) { said.push_back(l); });
        run->exercises().steer(user.user(), user.joints());
    }
    int deviceOf(BodyPart part) const {
        const std::vector<RecordedDevice>& d = user.devices();
        for (size_t i = 0; i < d.size(); ++i)
            if (d[i].id == calibrated().result.profile.roles[index(part)]) return int(i);
        return -1;
    }
    std::vector<std::string> saying(const std::string& part) const {
        std::vector<std::string> found;
        for (const std::string& l : said)
            if (l.find(part) != std::string::npos) found.push_back(l);
        return found;
    }
};

// Plays `r` to `seconds` in steps of 0.05 s, as a window would; the first step it was done after.
std::optional<double> playInSteps(Exercising& r, LiveDeviceSource& source, double seconds) {
    for (double t = 0; t <= seconds; t += 0.05) {
        r.user.playTo(t);
        while (r.run->step(source)) {
        }
        r.run->clockAt(t);
        if (r.run->done()) return t;
    }
    return std::nullopt;
}

TEST(ExerciseRun, ADeviceGonePausesTheExercisesByRoleAndTheirClockStops) {
    const std::filesystem::path file = scratchFile("pause");
    Exercising r(planOf(4, 0, 0, false), file);
    const int right = r.deviceOf(BodyPart::RightHand);
    ASSERT_GE(right, 0);
    TakenAway source(r.user, right, 2.0, 3.5);
    // Halfway through the gap the exercises are paused, saying which device is missing.
    ASSERT_FALSE(playInSteps(r, source, 3.0));
    EXPECT_TRUE(r.run->paused());
    EXPECT_NE(r.run->pausedFor().find("the right controller"), std::string::npos) << r.run->pausedFor();
    // Nothing judged while paused: the exercises' clock stands where the pause began.
    EXPECT_NEAR(r.run->exercises().time(), 2.25, 0.05);
    const std::optional<double> doneAt = playInSteps(r, source, 10.0);
    EXPECT_FALSE(r.run->paused());
    EXPECT_EQ(r.run->pauses(), 1);
    const std::vector<std::string> paused = r.saying("exercises: session paused at");
    ASSERT_EQ(paused.size(), 1u);
    EXPECT_NE(paused[0].find("the right controller (" + calibrated().result.profile.roles[index(BodyPart::RightHand)] +
                             ") is not tracked"),
              std::string::npos)
        << paused[0];
    ASSERT_EQ(r.saying("exercises: session resumed at").size(), 1u);
    // Gone 1.5 s, paused from a quarter second after: the 4 s of free movement end some 1.25 s
    // late on the source's clock (within the sample spacing and the simulated user's own
    // dropouts, up to five samples).
    ASSERT_TRUE(doneAt);
    EXPECT_NEAR(*doneAt, 4.0 + 1.25, 0.15);
    EXPECT_TRUE(r.run->questionnaireTurn());
    r.run->close();
    // The recording has every moment until done, and the pause and the resume as events.
    const Recording rec = readRecording(file);
    ASSERT_EQ(rec.events.size(), 2u);
    EXPECT_EQ(rec.events[0].name, "pause");
    EXPECT_NEAR(rec.events[0].time, 2.25, 0.05);
    EXPECT_EQ(rec.events[1].name, "resume");
    EXPECT_NEAR(rec.events[1].time, 3.5, 0.07);
    ASSERT_FALSE(rec.frames.empty());
    EXPECT_NEAR(rec.frames.back().time, *doneAt, 0.05);
    std::filesystem::remove(file);
}

TEST(ExerciseRun, AMomentWithNoDeviceAtAllIsLeftOutOfTheirClock) {
    Exercising r(planOf(4, 0, 0, false));
    TakenAway source(r.user, std::nullopt, 2.0, 3.5);
    const std::optional<double> doneAt = playInSteps(r, source, 10.0);
    const std::vector<std::string> gap = r.saying("exercises: no device seen for");
    ASSERT_EQ(gap.size(), 1u);
    EXPECT_NEAR(std::stod(gap[0].substr(gap[0].find(" for ") + 5)), 1.5, 0.05) << gap[0];
    EXPECT_EQ(r.run->pauses(), 0);  // nothing to name: no device is missing more than another
    ASSERT_TRUE(doneAt);
    EXPECT_NEAR(*doneAt, 4.0 + 1.5, 0.1);
}

TEST(ExerciseRun, NothingIsJudgedBeforeEveryDeviceHasBeenSeen) {
    Exercising r(planOf(2, 0, 0, false));
    TakenAway source(r.user, r.deviceOf(BodyPart::LeftFoot), 0.0, 1.0);
    ASSERT_FALSE(playInSteps(r, source, 0.9));
    EXPECT_FALSE(r.run->posed());
    EXPECT_EQ(r.run->pauses(), 0);  // not a dropout: never seen yet
    ASSERT_FALSE(playInSteps(r, source, 1.2));
    EXPECT_TRUE(r.run->posed());
}

// The window's questionnaire comes in the rules' own phase: its turn, not yet done.
TEST(ExerciseRun, TheQuestionnairesTurnComesWhenTheRulesSay) {
    Exercising r(planOf(2, 0, 0, true));
    ExercisingUserDevices& source = r.user;
    ASSERT_FALSE(playInSteps(r, source, 1.9));
    EXPECT_FALSE(r.run->questionnaireTurn());
    ASSERT_FALSE(playInSteps(r, source, 2.1));
    EXPECT_TRUE(r.run->questionnaireTurn());
    EXPECT_FALSE(r.run->done());
    EXPECT_EQ(r.run->phase(), ExercisePhase::Questionnaire);
}

// The touch prompts met by the simulated user, recorded, then played back into a core with
// nobody steered: the same prompts are met at the same moments, judged on the same devices.
TEST(ExerciseRun, TheRecordingPlayedBackIsJudgedTheSame) {
    const std::filesystem::path file = scratchFile("played");
    Exercising live(planOf(2, 3, 0, false), file);
    ASSERT_TRUE(playInSteps(live, live.user, 120.0));
    live.run->close();
    const Recording rec = readRecording(file);
    std::filesystem::remove(file);

    const Calibrated& c = calibrated();
    ExerciseRun played(ExerciseSetup{c.result.profile, c.avatar.skeleton, "SA_male", c.result.recording.wristOffset,
                                     live.user.room(), 1, planOf(2, 3, 0, false)},
                       rec.devices, {}, {});
    Played source(rec);
    while (played.step(source)) {
    }
    EXPECT_TRUE(played.done());
    const std::vector<TouchOutcome>& a = live.run->exercises().touchOutcomes();
    const std::vector<TouchOutcome>& b = played.exercises().touchOutcomes();
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), a.size());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(b[i].text, a[i].text);
        EXPECT_TRUE(a[i].met) << a[i].text;
        EXPECT_EQ(b[i].met, a[i].met) << a[i].text;
        // The recording keeps poses to 17 digits: the same moment.
        EXPECT_NEAR(b[i].seconds, a[i].seconds, 1e-9) << a[i].text;
    }
}

TEST(ExerciseRun, AProfileNamingADeviceTheSourceLacksIsRefused) {
    const Calibrated& c = calibrated();
    ExercisingUserDevices user(c.options, c.result.profile);
    Profile p = c.result.profile;
    p.roles[index(BodyPart::LeftFoot)] = "no_such_tracker";
    try {
        ExerciseRun run(ExerciseSetup{p, c.avatar.skeleton, "SA_male", c.result.recording.wristOffset, user.room(), 1,
                                      planOf(2, 0, 0, false)},
                        user.devices(), {}, {});
        ADD_FAILURE() << "a profile with a device the source lacks was taken";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("left_foot device 'no_such_tracker' the session does not have"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace fa
