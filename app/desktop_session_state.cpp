#include "desktop_session_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app_environment.h"
#include "avatar_source.h"
#include "desktop_session_choice.h"
#include "error.h"
#include "exercise_scene.h"
#include "guide_text.h"
#include "plausibility.h"
#include "profile_adjustment.h"
#include "profile_io.h"
#include "questionnaire_panel.h"
#include "session_pictures.h"
#include "simulated_user.h"
#include "simulation.h"
#include "simulation_prompted_exercises.h"
#include "skinning.h"
#include "stage_scene.h"

namespace fa {

std::optional<AdjustmentChange> scriptedAdjustment(const AdjustmentChange& from) {
    const std::string text = appHook(AppHook::DesktopAdjust);
    if (text.empty()) return std::nullopt;
    auto bad = [&](const std::string& why) {
        return InputError("FITTED_AVATARS_DESKTOP_ADJUST: '" + text + "': " + why);
    };
    AdjustmentChange change = from;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        const size_t eq = item.find('=');
        if (eq == std::string::npos) throw bad("'" + item + "' is not KEY=METRES");
        const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        char* end = nullptr;
        const double metres = std::strtod(value.c_str(), &end);
        if (value.empty() || *end || !std::isfinite(metres)) throw bad("'" + value + "' is not a number of metres");
        double* target = nullptr;
        for (int k = 0; k < kAdjustedLengthCount; ++k)
            if (key == adjustedLengthKey(AdjustedLength(k))) target = &lengthChange(change, AdjustedLength(k));
        for (int axis = 0; axis < 3; ++axis)
            if (key == std::string("head_center_") + "xyz"[axis]) target = &change.headCenter[axis];
        if (!target) throw bad("'" + key + "' is not a length the fine adjustment changes");
        *target = metres;
        start = comma + 1;
    }
    return change;
}

DesktopSessionState::DesktopSessionState(const GuidedSessionOptions& o, const Profile& profile, const Avatar& avatar,
                                         const std::string& avatarName, const CalibrationLog& print)
    : o_(o), avatar_(&avatar), avatarName_(avatarName), print_(print), saved_(profile) {
    // Before the exercises the chooser's mirror is seen from where the user will stand, at the
    // profile's eye height, as the exercises place them (homeAfterWalkin), not from the floor.
    const SimPlacement home = homeAfterWalkin(SimulatedDeviceStream(o.body, o.seed).placement());
    facing_ = Pose{home.origin + Vec3(0.0, profile.measurements.eyeHeight, 0.0), yawRotation(home.yaw)};
    haveFacing_ = tposeFacing_ = true;
}

GuidedSessionResult DesktopSessionState::finish() {
    if (session_) return session_->finish();
    // What EmbodimentExercises takes from a calibration: its profile and the user's wrists
    // (the controllers' wrist point, which the profile does not keep), as the study does.
    GuidedSessionResult r;
    r.profile = *saved_;
    r.recording.wristOffset = o_.body.wristOffset;
    return r;
}

bool DesktopSessionState::advanceTo(double time) {
    time_ = time;
    if (exercises_) {
        run_->advanceTo(time - calibratedAt_);
        return false;
    }
    if (!session_) return false;  // from a profile: nothing to calibrate
    GuidedSession& session = *session_;
    // At least one sample, so the chooser's mirror is seen from the user's eyes, not the floor.
    while (running_ && (session.time() < time || session.recording().frames.empty())) running_ = session.advance();
    const Recording& rec = session.recording();
    latest_.resize(rec.devices.size());
    for (; framesSeen_ < rec.frames.size(); ++framesSeen_)
        for (const DeviceSample& s : rec.frames[framesSeen_].samples) latest_[s.device] = s.pose;
    const CalibrationFlow& flow = session.flow();
    if (!haveFacing_)
        for (size_t d = 0; d < latest_.size(); ++d)
            if (latest_[d] && rec.devices[d].kind == DeviceKind::Hmd) {
                facing_ = *latest_[d];
                haveFacing_ = true;
            }
    // From the T-pose on, the mirror stands where the user faced then (as in the step pictures):
    // the HMD as this frame's samples left it, close to the press.
    if (!tposeFacing_ && flow.identification()) {
        const std::optional<Pose>& hmd = latest_[flow.identification()->device[index(BodyPart::Head)]];
        if (hmd) {
            facing_ = *hmd;
            tposeFacing_ = true;
        }
    }
    if (!waiting_ && flow.step() >= CalibrationStep::WalkIn)
        waiting_ = waitingAtSpot(*avatar_, flow.profile(), rec.walkinSpot);
    return running_;
}

void DesktopSessionState::startExercises(const GuidedSessionResult& r) {
    // The same simulated user, wearing the same devices, where the walk-in left them.
    run_ = std::make_unique<WindowExercises>(o_, r, *avatar_, avatarName_, ExercisePlan{},
                                                [this](const std::string& line) { note(line); });
    exercises_ = &run_->exercises();
    calibratedAt_ = time_;
    // A profile adjusted before (`adjust`, or Save here last time): the sliders start where it
    // left them, and the avatar is already fitted with them (the profile holds the change).
    if (r.profile.adjustments) adjustment_ = r.profile.adjustments->change;
}

void DesktopSessionState::streamTo(VmcSessionStream& vmc, double clock) const {
    if (exercises_ && exercises_->posed()) vmc.posed(clock, exercises_->fitted().skeleton, exercises_->joints(), true);
    else if (session_ && !exercises_) vmc.calibrating(clock, session_->flow().step(), !session_->paused());
    else vmc.status(clock, VmcCalibrationState::Calibrated, false);
}

bool DesktopSessionState::poseNow(PerBodyPart<Pose>& devices, std::vector<glm::mat4>& palette) {
    palette.clear();
    if (exercises_) {
        if (!exercises_->posed()) return false;
        devices = exercises_->devices();
        // The mirror stands in front of the user where the exercises begin, as it stood in
        // front of them for the calibration.
        if (!exerciseFacing_) facing_ = devices[index(BodyPart::Head)];
        exerciseFacing_ = true;
        for (const glm::dmat4& j : skinningPalette(exercises_->joints(), exercises_->fitted(), avatar_->inverseBind))
            palette.emplace_back(j);
        return true;
    }
    if (!session_) return false;
    const auto& id = session_->flow().identification();
    if (!id) return false;
    for (int part = 0; part < kBodyPartCount; ++part) {
        const std::optional<Pose>& p = latest_[id->device[part]];
        if (!p) return false;
        devices[part] = *p;
    }
    if (waiting_) palette = *waiting_;
    return true;
}

void DesktopSessionState::addCaptures(render::RenderScene& scene) const {
    if (exercises_ || !session_) return;
    const CalibrationFlow& flow = session_->flow();
    auto add = [&](const SphereCapture& c, BodyPart device) {
        const glm::vec3 colour = render::roleColour(device);
        const bool headset = device == BodyPart::Head;
        if (c.points() > 0) scene.capturedPoints.push_back({c.capturedPoints(), colour, headset});
        if (c.fit() && c.fit()->radius > 0) scene.fittedSpheres.push_back({c.fit()->centre, c.fit()->radius, colour, headset});
    };
    if (flow.step() == CalibrationStep::ArmCircles) {
        add(flow.shoulderCapture(true), BodyPart::LeftHand);
        add(flow.shoulderCapture(false), BodyPart::RightHand);
    } else if (flow.step() == CalibrationStep::HeadRotations) {
        add(flow.neckCapture(), BodyPart::Head);
    }
}

void DesktopSessionState::addProps(render::RenderScene& scene) const {
    if (exercises_) addExerciseProps(*exercises_, scene, false);  // the panel says the prompt
}

void DesktopSessionState::questionnaire(float x, float y, float width, float height, const std::filesystem::path& csv) {
    if (!questionnaireShown()) return;
    QuestionnaireView view{exercises_->answers(), std::nullopt, savedTo_};
    if (exercises_->response()) view.scores = scoreEmbodiment(exercises_->response()->answers);
    const QuestionnaireInput input = drawQuestionnaire(view, x, y, width, height);
    if (input.answered) exercises_->answer(input.answered->first, input.answered->second);
    if (input.submit) exercises_->submit();
    if (exercises_->response() && savedTo_.empty()) {
        try {
            recordResponse(csv.string(), *exercises_->response());
            savedTo_ = csv.string();
            note("questionnaire: saved to " + savedTo_);
        } catch (const InputError& e) {  // the CSV there is not the questionnaire's: said, never overwritten
            savedTo_ = "(not saved)";
            std::fprintf(stderr, "fitted-avatars session: the questionnaire was not saved: %s\n", e.what());
        }
    }
}

GuideState DesktopSessionState::guide() const {
    GuideState g;
    const CalibrationStep step = exercises_ || !session_ ? CalibrationStep::Done : session_->flow().step();
    g.title = titleFor(step);
    g.instruction = saved_ ? instructionFromProfile() : instructionFor(step);
    g.sessionSeconds = exercises_ || !session_ ? time_ : session_->time();
    if (session_) {
        const CalibrationFlow& flow = session_->flow();
        if (!exercises_) {
            g.prompt = sessionPromptText(session_->prompt());
            g.status = flow.status();
        }
        if (session_->paused()) g.paused = "Paused: " + session_->pausedFor() + " not tracked. Bring it back into view.";
        g.progress = calibrationProgress(flow, step);
        if (const auto& id = flow.identification())
            for (int part = 0; part < kBodyPartCount; ++part)
                g.roles.push_back(std::string(bodyPartName(BodyPart(part))) + ": '" +
                                  session_->recording().devices[id->device[part]].id + "'");
        // A redo runs from the profile this window saved: not offered for one it loaded.
        if (exercises_)
            for (const auto& [label, redoStep] : redoableSteps()) g.redoable.push_back(label);
    } else {
        for (int part = 0; part < kBodyPartCount; ++part)
            g.roles.push_back(std::string(bodyPartName(BodyPart(part))) + ": '" + saved_->roles[part] + "'");
    }
    if (exercises_) {
        for (const ChainReport& c : exercises_->fitted().chains) g.measurements.push_back({c.chain, c.fitted, c.original});
        g.exercise = exercisePhaseName(exercises_->phase());
        if (exercises_->phase() == ExercisePhase::TouchPrompts) g.touchPrompt = exercises_->touches().current().text;
        g.touchesDone = exercises_->touches().completed();
        if (exercises_->phase() >= ExercisePhase::Basketball) {
            const BasketballGame& game = exercises_->game();
            g.basketball = {game.score(), game.misses(), game.ball().colour == BasketballGame::Hand::Left,
                            exercises_->phase() == ExercisePhase::Basketball};
        }
    }
    if (exercises_)
        g.adjustment = FineAdjustmentView{adjustment_, measuredBody(exercises_->profile()).measurements, adjustmentNote_};
    g.log.assign(log_.begin(), log_.end());
    return g;
}

void DesktopSessionState::adjust(const AdjustmentChange& change) {
    if (!exercises_) return;
    try {
        exercises_->refit(change);
        adjustment_ = change;
        adjustmentNote_.clear();
    } catch (const InputError& e) {
        adjustmentNote_ = e.what();
    }
}

bool DesktopSessionState::saveAdjustment(const std::filesystem::path& file) {
    try {
        // The profile as saved when calibration ended, coupled to the avatar chosen: the
        // change made to it as `adjust` makes it. A profile loaded (session --profile) may name
        // another avatar than the one chosen here: its offsets are taken again for that one,
        // as `adjust` takes them, so the file keeps describing the avatar it names.
        const Profile before = readProfile(file);
        std::optional<Skeleton> named;
        if (before.offsets && before.offsets->avatar != avatarName_) named = resolveAvatarSkeleton(before.offsets->avatar);
        const Profile adjusted = adjustProfile(before, adjustment_, named ? &*named : &avatar_->skeleton);
        writeProfile(file, adjusted);
        std::printf("fine adjustment: saved to %s\n", file.c_str());
        for (const PlausibilityWarning& w : checkPlausibility(adjusted))
            std::printf("%s\n", warningLine(w, file.string()).c_str());
        std::fflush(stdout);
        adjustmentNote_ = "saved to " + file.string();
        return true;
    } catch (const InputError& e) {
        adjustmentNote_ = std::string("not saved: ") + e.what();
        std::fprintf(stderr, "fitted-avatars session: fine adjustment not saved: %s\n", e.what());
        return false;
    }
}

}  // namespace fa
