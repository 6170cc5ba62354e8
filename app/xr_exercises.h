#pragma once
// The embodiment exercises in the headset (§4.2.2), after `session --xr`'s calibration: free
// movement in front of the mirror, the touch prompts, the basketball game, with the times,
// seed and room of headset_exercises.h, judged on the avatar's joints by the same logic as the
// desktop session's (EmbodimentExercises, live: the devices are the runtime's). Each prompt is
// printed as a line and shown in the scene as a sphere on the avatar's joint to touch, in the
// colour of the hand to touch it with (left red, right blue, as the game's balls); the
// questionnaire panel in the scene is not here (it follows the exercises in xr_session.cpp).
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "desktop_session_exercises.h"
#include "dropout_watch.h"
#include "headset_exercises.h"
#include "recording.h"
#include "recording_io.h"
#include "scene.h"

namespace fa {

// Where the exercises begin (headset_exercises.h): the clock's zero and the room's place.
struct ExerciseStart {
    double time = 0;  // seconds, Frame::time's clock
    Pose root, hmd;   // stage space: the room stands under the root, facing where the HMD faces
};
// Calibrated in this session: the walk-in press (profile.walkin), which the simulator's user knows too.
ExerciseStart exerciseStartAtWalkin(const Profile& profile);

class XrExercises {
public:
    // `profile`: the session's, calibrated; `start`: where the exercises begin; `devices`: the
    // session's, in UserPath order; `method`: how the avatar is fitted (the study's uniform
    // conditions, `study --xr`). Throws InputError where the profile names a device the
    // session lacks, or for a bad FITTED_AVATARS_EXERCISE_SEED.
    XrExercises(const Profile& profile, const Skeleton& skeleton, const std::string& avatarName, const Vec3& wristOffset,
                const std::vector<RecordedDevice>& devices, const ExerciseStart& start, CalibrationLog print,
                ScalingMethod method = ScalingMethod::Fitted);

    // One frame of the session's devices (Frame::time on the calibration's clock). A device
    // not in the frame holds its last pose; nothing is judged before all six have been seen.
    // Once they have, a device gone for longer than the session's moment (dropout_watch.h)
    // pauses the exercises, said with the device's role: their clock stops, so a prompt or a
    // ball does not run out while the user cannot be seen, and goes on when every device is back.
    // A gap with no frame at all (the session out of focus, no device tracked) is left out of
    // their clock the same way, said when frames come again.
    // Returns the `pause` or `resume` event of that frame, for the exercises' recording.
    std::optional<RecordingEvent> addFrame(const Frame& frame);
    // Once done(): the frame's devices pose the avatar, nothing judged (the VMC stream's pose
    // through the questionnaire).
    void follow(const Frame& frame);
    bool paused() const { return dropouts_.paused(); }
    const std::string& pausedFor() const { return dropouts_.pausedFor(); }  // the missing devices, by role
    int pauses() const { return dropouts_.pauses(); }
    bool done() const { return exercises_.phase() == ExercisePhase::Done; }
    ExercisePhase phase() const { return exercises_.phase(); }
    // The avatar's pose (EmbodimentExercises::joints) on its fitted skeleton, once all six
    // devices have been seen; held through a pause.
    bool posed() const { return exercises_.posed(); }
    const std::vector<glm::dmat4>& joints() const { return exercises_.joints(); }
    const Skeleton& fittedSkeleton() const { return exercises_.fitted().skeleton; }
    // The props for the eyes: the prompt's sphere, or the ball and the basket.
    void addProps(render::RenderScene& scene) const;
    // One line: prompts met, balls in, for the end of the session.
    std::string summary() const;

private:
    EmbodimentExercises exercises_;
    double startTime_;  // ExerciseStart::time
    std::vector<int> partOf_;  // body part by device slot, -1 for none
    std::vector<RecordedDevice> byPart_;  // the profile's six devices, in BodyPart order
    DropoutWatch dropouts_;              // over byPart_: device k is body part k
    bool seenAll() const { return std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; }); }
    std::optional<double> lastFrame_;    // Frame::time of the last frame handed in
    double unseenSeconds_ = 0;           // gaps with no frame at all (out of focus, nothing tracked)
    CalibrationLog print_;
    PerBodyPart<Pose> devices_{};
    PerBodyPart<bool> seen_{};
    std::array<bool, 2> triggers_{};
};

// The exercises with their recording, as both headset verbs keep them (session --xr's
// DIR/exercises.csv, study --xr's one a condition): each frame handed to record() while they
// run is written (recording-v1.md) with the pause or resume event the exercises give it, for
// `animate` with the profile (the avatar's joints through the exercises).
class RecordedXrExercises : public XrExercises {
public:
    struct File {
        std::filesystem::path path;  // whole once close() has renamed it
        std::string source;          // its `source` line
    };
    // XrExercises' arguments after the file. Throws as XrExercises does, before the file is made.
    RecordedXrExercises(const File& file, const Profile& profile, const Skeleton& skeleton, const std::string& avatarName,
                        const Vec3& wristOffset, const std::vector<RecordedDevice>& devices, const ExerciseStart& start,
                        CalibrationLog print, ScalingMethod method = ScalingMethod::Fitted);
    // Until done(): the frame written (`devices`: what its samples index into), then judged.
    void record(const Frame& frame, const std::vector<RecordedDevice>& devices);
    void close();  // nothing is written after; a second call does nothing
    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    RecordingWriter writer_;
    bool closed_ = false;
};

// The headset's plan (headset_exercises.h's times), no questionnaire, the avatar fitted by `method`.
ExercisePlan headsetExercisePlan(ScalingMethod method = ScalingMethod::Fitted);

}  // namespace fa
