#include "xr_exercises.h"

#include <algorithm>

#include "app_environment.h"
#include "error.h"
#include "exercise_scene.h"
#include "text.h"

namespace fa {

ExercisePlan headsetExercisePlan(ScalingMethod method) {
    const HeadsetExerciseTimes t;
    ExercisePlan plan;
    plan.freeSeconds = t.freeSeconds;
    plan.touchPrompts = t.touchPrompts;
    plan.touchGiveUpSeconds = t.touchGiveUpSeconds;
    plan.balls = t.balls;
    plan.ballGiveUpSeconds = t.ballGiveUpSeconds;
    plan.readSeconds = t.readSeconds;
    plan.questionnaire = false;  // the in-scene panel's, after these (xr_session.cpp)
    plan.scaling = method;
    return plan;
}

ExerciseStart exerciseStartAtWalkin(const Profile& profile) {
    if (!profile.walkin) throw std::logic_error("XrExercises before the walk-in");
    return {profile.walkin->time, profile.walkin->devices[index(BodyPart::Root)],
            profile.walkin->devices[index(BodyPart::Head)]};
}

XrExercises::XrExercises(const Profile& profile, const Skeleton& skeleton, const std::string& avatarName,
                         const Vec3& wristOffset, const std::vector<RecordedDevice>& devices, const ExerciseStart& start,
                         CalibrationLog print, ScalingMethod method)
    : exercises_(profile, skeleton, avatarName, wristOffset, exerciseRoomAt(start.root, start.hmd),
                 parseExerciseSeed(appHook(AppHook::ExerciseSeed)), headsetExercisePlan(method), print),
      startTime_(start.time),
      byPart_(kBodyPartCount),
      dropouts_(kBodyPartCount, kDropoutSeconds),
      print_(std::move(print)) {
    for (const RecordedDevice& d : devices) {
        int part = -1;
        for (int p = 0; p < kBodyPartCount; ++p)
            if (profile.roles[p] == d.id) part = p;
        partOf_.push_back(part);
        if (part >= 0) byPart_[part] = d;
    }
    for (int p = 0; p < kBodyPartCount; ++p)
        if (std::find(partOf_.begin(), partOf_.end(), p) == partOf_.end())
            throw InputError("the session's profile names a " + std::string(bodyPartName(static_cast<BodyPart>(p))) +
                             " device '" + profile.roles[p] + "' the session does not have");
}

std::optional<RecordingEvent> XrExercises::addFrame(const Frame& frame) {
    // No frame for longer than the dropout rule's moment: nothing was seen, so nothing is
    // judged for that time (a pause already running counts it itself).
    if (lastFrame_ && frame.time - *lastFrame_ > kDropoutSeconds && !dropouts_.paused() && seenAll()) {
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
    exercises_.addDevices(frame.time - startTime_ - dropouts_.pausedSeconds() - unseenSeconds_, devices_, triggers_);
    return event;
}

void XrExercises::follow(const Frame& frame) {
    for (const DeviceSample& s : frame.samples)
        if (s.device >= 0 && s.device < static_cast<int>(partOf_.size()) && partOf_[s.device] >= 0)
            devices_[partOf_[s.device]] = s.pose;
    exercises_.follow(frame.time - startTime_ - dropouts_.pausedSeconds() - unseenSeconds_, devices_);
}

RecordedXrExercises::RecordedXrExercises(const File& file, const Profile& profile, const Skeleton& skeleton,
                                         const std::string& avatarName, const Vec3& wristOffset,
                                         const std::vector<RecordedDevice>& devices, const ExerciseStart& start,
                                         CalibrationLog print, ScalingMethod method)
    : XrExercises(profile, skeleton, avatarName, wristOffset, devices, start, print, method),  // print: once more below
      file_(file.path),
      writer_(file.path,
              {{"source", file.source},
               {"wrist_offset", formatText("%.17g,%.17g,%.17g", wristOffset.x, wristOffset.y, wristOffset.z)}},
              wristOffset) {
    if (!writer_.keptEarlier().empty())
        print("an earlier session here did not end: its exercises so far are kept as " + writer_.keptEarlier().string());
}

void RecordedXrExercises::record(const Frame& frame, const std::vector<RecordedDevice>& devices) {
    if (done() || closed_) return;
    writer_.writeFrame(frame, devices);
    if (const std::optional<RecordingEvent> e = addFrame(frame)) writer_.writeEvent(*e);
}

void RecordedXrExercises::close() {
    if (closed_) return;
    writer_.close();
    closed_ = true;
}

void XrExercises::addProps(render::RenderScene& scene) const { addExerciseProps(exercises_, scene, true); }

std::string XrExercises::summary() const {
    int met = 0;
    for (const TouchOutcome& o : exercises_.touchOutcomes()) met += o.met;
    return formatText("exercises: %d of %d touch prompts met, %d balls in and %d missed, ended in %s", met,
                      int(exercises_.touchOutcomes().size()), exercises_.game().score(), exercises_.game().misses(),
                      exercisePhaseName(exercises_.phase()));
}

}  // namespace fa
