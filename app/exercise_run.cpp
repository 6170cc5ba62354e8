#include "exercise_run.h"

#include <algorithm>

#include "error.h"
#include "exercise_scene.h"
#include "text.h"

namespace fa {

ExerciseRun::ExerciseRun(const ExerciseSetup& setup, const std::vector<RecordedDevice>& devices,
                         ExerciseRunOptions options, CalibrationLog print)
    : o_(std::move(options)), print_(std::move(print)),
      exercises_(setup.profile, setup.skeleton, setup.avatarName, setup.wristOffset, setup.room, setup.seed, setup.plan,
                 print_),
      byPart_(kBodyPartCount), dropouts_(kBodyPartCount, o_.dropoutSeconds) {
    for (const RecordedDevice& d : devices) {
        int part = -1;
        for (int p = 0; p < kBodyPartCount; ++p)
            if (setup.profile.roles[p] == d.id) part = p;
        partOf_.push_back(part);
        if (part >= 0) byPart_[part] = d;
    }
    for (int p = 0; p < kBodyPartCount; ++p)
        if (std::find(partOf_.begin(), partOf_.end(), p) == partOf_.end())
            throw InputError("the session's profile names a " + std::string(bodyPartName(static_cast<BodyPart>(p))) +
                             " device '" + setup.profile.roles[p] + "' the session does not have");
    if (!o_.recordTo) return;
    const Vec3& w = setup.wristOffset;
    file_ = o_.recordTo->path;
    writer_.emplace(file_,
                    std::vector<std::pair<std::string, std::string>>{
                        {"source", o_.recordTo->source}, {"wrist_offset", formatText("%.17g,%.17g,%.17g", w.x, w.y, w.z)}},
                    w);
    if (!writer_->keptEarlier().empty() && print_)
        print_("an earlier session here did not end: its exercises so far are kept as " + writer_->keptEarlier().string());
}

bool ExerciseRun::step(LiveDeviceSource& source) {
    if (!source.nextMoment()) return false;
    // The calibration is over: the prompt the simulated user is shown is Done (it takes its
    // orders from the rules instead, EmbodimentExercises::steer).
    const std::optional<Frame> frame = source.devicesAt(SessionPrompt::Done);
    if (!frame) return true;
    if (done()) {
        if (o_.followWhenDone) follow(*frame);
        return true;
    }
    const bool recording = writer_ && !closed_;
    if (recording) writer_->writeFrame(*frame, source.devices());
    const std::optional<RecordingEvent> event = judge(*frame);
    if (recording && event) writer_->writeEvent(*event);
    return true;
}

std::optional<RecordingEvent> ExerciseRun::judge(const Frame& frame) {
    // No frame for longer than the dropout rule's moment: nothing was seen, so nothing is
    // judged for that time (a pause already running counts it itself).
    if (lastFrame_ && frame.time - *lastFrame_ > o_.dropoutSeconds && !dropouts_.paused() && seenAll()) {
        const double gap = frame.time - *lastFrame_;
        unseenSeconds_ += gap;
        if (print_)
            print_(formatText("exercises: no device seen for %.1f s (to %.2f s): left out of the exercises' time", gap,
                              frame.time));
    }
    lastFrame_ = frame.time;
    for (const DeviceSample& s : frame.samples) {
        if (s.device < 0 || s.device >= static_cast<int>(partOf_.size())) continue;
        const int part = partOf_[s.device];
        if (part < 0) continue;
        devices_[part] = s.pose;
        seen_[part] = true;
        dropouts_.seen(part, frame.time);
        if (part == index(BodyPart::LeftHand)) triggers_[0] = s.trigger;
        if (part == index(BodyPart::RightHand)) triggers_[1] = s.trigger;
    }
    if (!seenAll()) return std::nullopt;
    // The roles are the profile's: device k of byPart_ is body part k.
    TrackerIdentification roles;
    for (int p = 0; p < kBodyPartCount; ++p) roles.device[p] = p;
    auto say = [this](const std::string& line) {
        if (print_) print_("exercises: " + line);
    };
    std::optional<RecordingEvent> event = dropouts_.check(frame.time, byPart_, roles, say);
    if (dropouts_.paused()) return event;
    // The exercises' clock leaves the pauses out (the moment before each, with the last poses
    // held, still counts).
    exercises_.addDevices(exerciseTime(frame.time), devices_, triggers_);
    return event;
}

void ExerciseRun::follow(const Frame& frame) {
    for (const DeviceSample& s : frame.samples)
        if (s.device >= 0 && s.device < static_cast<int>(partOf_.size()) && partOf_[s.device] >= 0)
            devices_[partOf_[s.device]] = s.pose;
    exercises_.follow(exerciseTime(frame.time), devices_);
}

void ExerciseRun::clockAt(double seconds) {
    // Paused, the clock stands where the pause began.
    exercises_.clockAt(exerciseTime(paused() ? std::min(seconds, dropouts_.pausedSince()) : seconds));
}

void ExerciseRun::close() {
    if (closed_ || !writer_) return;
    writer_->close();
    closed_ = true;
}

void ExerciseRun::addProps(render::RenderScene& scene, bool promptSphere) const {
    addExerciseProps(exercises_, scene, promptSphere);
}

std::string ExerciseRun::summary() const {
    int met = 0;
    for (const TouchOutcome& o : exercises_.touchOutcomes()) met += o.met;
    return formatText("exercises: %d of %d touch prompts met, %d balls in and %d missed, ended in %s", met,
                      int(exercises_.touchOutcomes().size()), exercises_.game().score(), exercises_.game().misses(),
                      exercisePhaseName(exercises_.phase()));
}

}  // namespace fa
