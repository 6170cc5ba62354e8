// The fixed script: a LiveUser driven by prompts on a timetable that waits for nothing but
// the person's own presses, the way recordings made elsewhere are.
#include <algorithm>

#include "cohort_internal.h"

namespace fa::cohort {

namespace {

constexpr double kLongestTake = 600.0;  // seconds; a take that runs longer is a bug

}  // namespace

Take record(const Person& person, const Style& style, std::uint64_t seed) { return record(person, style, seed, {}); }

Take record(const Person& person, const Style& style, std::uint64_t seed, const SampleObserver& onSample) {
    LiveUser user(person, style, seed);
    Take take;
    take.recording = user.recordingHeader();
    // Standing at first; the T-pose prompt comes so that the press falls at about 2 s.
    user.prompt(Prompt::TPose, std::max(0.0, 1.7 - person.reactionSeconds - person.easeSeconds));

    // Each prompt comes when the previous exercise has run its time; the person's reaction
    // delays both ends alike, so each exercise lasts the style's seconds.
    enum class Step { TPose, Circles, Head, Legs, WalkIn, Done } step = Step::TPose;
    double due = 0, end = kLongestTake;
    while (user.nextTime() < end) {
        Frame frame = user.next();
        const double t = frame.time;
        if (onSample) onSample(t, user.joints(), user.truePoses());
        if (!frame.samples.empty()) take.recording.frames.push_back(std::move(frame));
        switch (step) {
            case Step::TPose:
                if (user.tposePressed()) {
                    user.prompt(Prompt::ArmCircles, t);
                    due = t + style.circleSeconds;
                    step = Step::Circles;
                }
                break;
            case Step::Circles:
                if (t >= due) {
                    user.prompt(Prompt::HeadRotations, t);
                    due = t + style.headSeconds;
                    step = Step::Head;
                }
                break;
            case Step::Head:
                if (t >= due) {
                    user.prompt(Prompt::LegSwings, t);
                    due = t + 2.0 * (person.easeSeconds + style.legSeconds);
                    step = Step::Legs;
                }
                break;
            case Step::Legs:
                if (t >= due) {
                    user.prompt(Prompt::WalkIn, t);
                    step = Step::WalkIn;
                }
                break;
            case Step::WalkIn:
                if (user.walkinPressed()) {
                    user.prompt(Prompt::Done, t);
                    end = t + 2.0;
                    step = Step::Done;
                }
                break;
            case Step::Done:
                break;
        }
    }
    if (const std::optional<Truth> truth = user.truth()) take.truth = *truth;
    take.phases = user.phases();
    if (!take.phases.empty() && !take.recording.frames.empty())
        take.phases.back().end = take.recording.frames.back().time;
    return take;
}

}  // namespace fa::cohort
