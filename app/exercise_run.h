#pragma once
// The embodiment exercises (§4.2.2), written once for every surface (issue 18), as the live
// calibration is (live_calibration.h): each moment it reads the devices from a LiveDeviceSource
// (the simulated user doing the exercises in the window, exercising_user_devices.h; OpenXR input
// in the headset, xr_live_devices.h), holds each device's last pose, applies the dropout rule
// (dropout_watch.h: a device gone for longer than a moment pauses the exercises, said by its
// role, and their clock stops until it is back), hands the devices by role to the rules
// (EmbodimentExercises, embodiment_exercises.h), writes the exercises' recording where the
// surface keeps one (recording-v1.md, with the pause and resume events), and says when the
// exercises are over and the questionnaire's turn has come. A surface only draws what it holds.
#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "embodiment_exercises.h"
#include "dropout_watch.h"
#include "live_calibration.h"
#include "recording_io.h"
#include "scene.h"

namespace fa {

// What the rules are made from (EmbodimentExercises' live constructor).
struct ExerciseSetup {
    Profile profile;          // calibrated, with its walk-in (coupled here to the skeleton)
    Skeleton skeleton;        // the avatar's own
    std::string avatarName;
    Vec3 wristOffset{0.0};    // the controllers' wrist point (the recording's)
    BasketballRoom room;      // where the game puts its balls and baskets
    std::uint64_t seed = 0;   // the prompts' order and the game's rounds
    ExercisePlan plan;
};

struct ExerciseRunOptions {
    double startTime = 0;  // seconds on the source's clock: the exercises' zero
    double dropoutSeconds = kDropoutSeconds;
    // The exercises' recording (session --xr's DIR/exercises.csv, study --xr's one a condition):
    // each moment's devices while they run, with the pause and resume events, for `animate`
    // with the profile. None: nothing recorded (the window).
    struct File {
        std::filesystem::path path;  // whole once close() has renamed it
        std::string source;          // its `source` line
    };
    std::optional<File> recordTo;
    // Once done(), the devices still pose the avatar, nothing judged (the VMC stream's pose
    // through the headset's questionnaire).
    bool followWhenDone = false;
};

class ExerciseRun {
public:
    // `devices`: the source's, which its frames' samples index into. Throws InputError where
    // the profile names a device the source lacks, or as EmbodimentExercises does, before any
    // file is made.
    ExerciseRun(const ExerciseSetup& setup, const std::vector<RecordedDevice>& devices, ExerciseRunOptions options,
                CalibrationLog print);
    ExerciseRun(const ExerciseRun&) = delete;
    ExerciseRun& operator=(const ExerciseRun&) = delete;

    // One moment of the source: its devices recorded, then judged (or, done, followed). False
    // where the source had no moment (no clock yet; the window's simulated user caught up).
    // A device not in a frame holds its last pose; nothing is judged before all six have been
    // seen. A gap with no frame at all (the headset out of focus, nothing tracked) is left out
    // of the exercises' clock as a pause is, said when frames come again.
    bool step(LiveDeviceSource& source);
    // The source's clock reached `seconds` with no moment (the window between its samples):
    // the exercises' time moves on, pauses left out (what the questionnaire's answers wait on;
    // paused, it stands where the pause began).
    void clockAt(double seconds);
    // Closes the recording; nothing is written after. A second call does nothing.
    void close();

    EmbodimentExercises& exercises() { return exercises_; }
    const EmbodimentExercises& exercises() const { return exercises_; }
    ExercisePhase phase() const { return exercises_.phase(); }
    bool done() const { return phase() == ExercisePhase::Done; }
    // The exercises are over: the questionnaire's turn (the window's, in the rules' own phase,
    // or the headset's panel once they are done).
    bool questionnaireTurn() const { return phase() >= ExercisePhase::Questionnaire; }
    bool paused() const { return dropouts_.paused(); }
    const std::string& pausedFor() const { return dropouts_.pausedFor(); }  // the missing devices, by role
    int pauses() const { return dropouts_.pauses(); }
    // The avatar's pose on its fitted skeleton, once all six devices have been seen; held
    // through a pause.
    bool posed() const { return exercises_.posed(); }
    const std::vector<glm::dmat4>& joints() const { return exercises_.joints(); }
    const Skeleton& fittedSkeleton() const { return exercises_.fitted().skeleton; }
    // The props: the game's ball and basket, and with `promptSphere` the prompt's sphere on the
    // joint to touch (the headset; the window's panel says the prompt).
    void addProps(render::RenderScene& scene, bool promptSphere) const;
    // One line: prompts met, balls in, for the end of the session.
    std::string summary() const;
    // The recording, where there is one.
    const std::filesystem::path& file() const { return file_; }

private:
    std::optional<RecordingEvent> judge(const Frame& frame);
    void follow(const Frame& frame);
    double exerciseTime(double sourceSeconds) const {
        return sourceSeconds - o_.startTime - dropouts_.pausedSeconds() - unseenSeconds_;
    }
    bool seenAll() const { return std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; }); }

    ExerciseRunOptions o_;
    CalibrationLog print_;
    EmbodimentExercises exercises_;
    std::vector<int> partOf_;             // body part by source device, -1 for none
    std::vector<RecordedDevice> byPart_;  // the profile's six devices, in BodyPart order
    DropoutWatch dropouts_;               // over byPart_: device k is body part k
    std::optional<double> lastFrame_;     // Frame::time of the last frame judged
    double unseenSeconds_ = 0;            // gaps with no frame at all
    PerBodyPart<Pose> devices_{};
    PerBodyPart<bool> seen_{};
    std::array<bool, 2> triggers_{};
    std::filesystem::path file_;
    std::optional<RecordingWriter> writer_;
    bool closed_ = false;
};

}  // namespace fa
