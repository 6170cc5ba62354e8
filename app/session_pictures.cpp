#include "session_pictures.h"

#include <cstdlib>
#include <cstring>

#include "app_environment.h"
#include "atomic_file.h"
#include "gpu_context.h"
#include "png_file.h"
#include "recorded_moment.h"
#include "renderer.h"
#include "role_samples.h"
#include "skinning.h"
#include "stage_scene.h"
#include "vk_check.h"

namespace fa {

namespace {

constexpr uint32_t kWidth = 960, kHeight = 540;

// Every device's latest pose at `time` (each holding its last pose, as animate does).
PerBodyPart<Pose> devicesAt(const RoleSamples& samples, double time) {
    size_t k = 0;
    while (k + 1 < samples.times.size() && samples.times[k + 1] <= time) ++k;
    return samples.devices[k];
}

}  // namespace

// The fitted avatar standing in its T-pose at the walk-in spot, waiting for the user (§3.4).
WaitingJoints waitingJointsAtSpot(const Avatar& avatar, const Profile& profile, const WalkinSpot& spot) {
    WaitingJoints w{fitSkeleton(avatar.skeleton, profile, ScalingMethod::Fitted), {}};
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), Vec3(spot.x, 0.0, spot.z)) *
                             glm::mat4_cast(glm::angleAxis(glm::radians(spot.yawDeg), Vec3(0, 1, 0)));
    w.world = modelTransforms(w.fitted.skeleton);
    for (glm::dmat4& j : w.world) j = place * j;
    return w;
}

std::vector<glm::mat4> waitingPalette(const WaitingJoints& w, const Avatar& avatar) {
    std::vector<glm::mat4> palette;
    for (const glm::dmat4& j : skinningPalette(w.world, w.fitted, avatar.inverseBind)) palette.emplace_back(j);
    return palette;
}

std::vector<glm::mat4> waitingAtSpot(const Avatar& avatar, const Profile& profile, const WalkinSpot& spot) {
    return waitingPalette(waitingJointsAtSpot(avatar, profile, spot), avatar);
}

namespace {

CapturedSphere capturedSphere(const SphereCapture& capture) {
    CapturedSphere c;
    c.points = capture.capturedPoints();
    if (capture.converged()) c.fit = capture.fit();
    return c;
}

// The renderer's errors, validation included, as one GpuError after the pictures are written.
void throwOnValidationMessages(const render::GpuContext& context) {
    const render::ValidationLog& log = context.validation();
    if (log.warningsAndErrors() > 0) {
        std::string all;
        for (const std::string& m : log.messages()) all += "\n" + m;
        throw render::GpuError(std::to_string(log.warningsAndErrors()) + " Vulkan validation warnings or errors:" + all);
    }
}

}  // namespace

void StepTimes::note(CalibrationStep ended, double time, const CalibrationFlow& flow) {
    note(ended, time);
    // A capture ignores points after it converged, so at its step's end it holds what was fitted.
    if (ended == CalibrationStep::ArmCircles) {
        leftShoulder = capturedSphere(flow.shoulderCapture(true));
        rightShoulder = capturedSphere(flow.shoulderCapture(false));
    }
    if (ended == CalibrationStep::HeadRotations) neck = capturedSphere(flow.neckCapture());
}

Step2Drawing step2Drawing(const StepTimes& times, CalibrationStep step) {
    Step2Drawing d;
    auto add = [&](const CapturedSphere& c, BodyPart device) {
        const glm::vec3 colour = render::roleColour(device);
        const bool headset = device == BodyPart::Head;
        if (!c.points.empty()) d.points.push_back({c.points, colour, headset});
        if (c.fit) d.spheres.push_back({c.fit->centre, c.fit->radius, colour, headset});
    };
    if (step == CalibrationStep::ArmCircles) {
        add(times.leftShoulder, BodyPart::LeftHand);
        add(times.rightShoulder, BodyPart::RightHand);
    }
    if (step == CalibrationStep::HeadRotations) add(times.neck, BodyPart::Head);
    return d;
}

void StepTimes::note(CalibrationStep ended, double time) {
    switch (ended) {
        case CalibrationStep::TPose: tpose = time; break;
        case CalibrationStep::ArmCircles: armCircles = time; break;
        case CalibrationStep::HeadRotations: headRotations = time; break;
        case CalibrationStep::LegSwings: legSwings = time; break;
        case CalibrationStep::WalkIn: walkin = time; break;
        case CalibrationStep::Done: break;
    }
}

std::vector<StepPicture> writeStepPictures(const Recording& recording, const Profile& profile, const Avatar& avatar,
                                           const std::string& avatarName, const StepTimes& times,
                                           const std::filesystem::path& dir, const std::set<std::string>& only,
                                           bool springBones) {
    auto context = render::GpuContextBuilder().requestValidation(vulkanValidationRequested()).build();
    if (!context) throw render::GpuError(context.error());
    auto renderer = render::Renderer::build(*context.value(), kWidth, kHeight);
    if (!renderer) throw render::GpuError(renderer.error());
    renderer.value()->setAvatar(avatar);

    const RoleSamples samples = samplesByRole(recording, profile, "the session's profile", "the session's recording");
    // The mirror stands in front of the user: where they faced in the T-pose while they calibrate
    // (steps 1 to 3), where they faced at the walk-in press for step 4.
    const Pose& tposeFacing = profile.tpose ? profile.tpose->devices[index(BodyPart::Head)]
                                            : samples.devices.front()[index(BodyPart::Head)];
    const Pose& walkinFacing = profile.walkin ? profile.walkin->devices[index(BodyPart::Head)] : tposeFacing;
    const WalkinSpot spot = profile.walkin ? profile.walkin->spot : recording.walkinSpot;
    const double aspect = double(kWidth) / kHeight;

    using Step = CalibrationStep;
    struct Planned {
        StepPicture picture;
        render::View view;
        enum { None, Waiting, Posed } avatar;
        Step step;  // whose captures it shows (step2Drawing)
    };
    const std::vector<Planned> plan = {
        {{"step1_tpose.png", "step 1: T-pose, each device in its role's colour", times.tpose}, render::View::Mirror, Planned::None, Step::TPose},
        {{"step2a_arm_circles.png", "step 2a: arm circles, shoulders converged: the controllers' points and spheres", times.armCircles}, render::View::Mirror, Planned::None, Step::ArmCircles},
        {{"step2b_head_rotations.png", "step 2b: head rotations, neck converged: the headset's points and sphere", times.headRotations}, render::View::Mirror, Planned::None, Step::HeadRotations},
        {{"step2c_leg_swings.png", "step 2c: leg swings, hips converged", times.legSwings}, render::View::Mirror, Planned::None, Step::LegSwings},
        {{"step3_fitted_avatar.png", "step 3: the fitted avatar waits at the walk-in spot", times.legSwings}, render::View::Mirror, Planned::Waiting, Step::LegSwings},
        {{"step4_walkin_mirror.png", "step 4: walked in, trigger pressed: the avatar on the user", times.walkin}, render::View::Mirror, Planned::Posed, Step::WalkIn},
        {{"step4_walkin_top.png", "step 4, top view: avatar and trackers from above", times.walkin}, render::View::Top, Planned::Posed, Step::WalkIn},
    };
    std::vector<StepPicture> written;
    for (const Planned& p : plan) {
        if (!only.empty() && !only.count(p.picture.file)) continue;
        std::vector<glm::mat4> palette;
        PerBodyPart<Pose> devices = devicesAt(samples, p.picture.time);
        if (p.avatar == Planned::Waiting) palette = waitingAtSpot(avatar, profile, spot);
        if (p.avatar == Planned::Posed) {
            RecordedMoment m = recordedMoment(recording, "the session's recording", profile,
                                                              "the session's profile", avatar, avatarName, p.picture.time, springBones);
            palette = std::move(m.palette);
            devices = m.devices;
        }
        const Pose& facing = p.avatar == Planned::Posed ? walkinFacing : tposeFacing;
        render::Shot shot = render::stageShot(devices, facing, std::move(palette), p.view, aspect);
        Step2Drawing step2 = step2Drawing(times, p.step);
        shot.scene.capturedPoints = std::move(step2.points);
        shot.scene.fittedSpheres = std::move(step2.spheres);
        const std::string png = render::encodePng(renderer.value()->render(shot.scene, shot.camera));
        writeFileAtomically(dir / p.picture.file, png);
        written.push_back(p.picture);
    }
    renderer.value().reset();
    throwOnValidationMessages(*context.value());
    return written;
}

std::vector<StepPicture> writeProfilePictures(const Profile& profile, const Avatar& avatar, const std::string& avatarName,
                                              const WalkinSpot& spot, const std::vector<ExerciseRecording>& exercises,
                                              const std::filesystem::path& dir, bool springBones) {
    if (exercises.empty() || !exercises.front().recording)
        throw std::logic_error("writeProfilePictures: no exercise recording to place the user");
    auto context = render::GpuContextBuilder().requestValidation(vulkanValidationRequested()).build();
    if (!context) throw render::GpuError(context.error());
    auto renderer = render::Renderer::build(*context.value(), kWidth, kHeight);
    if (!renderer) throw render::GpuError(renderer.error());
    renderer.value()->setAvatar(avatar);
    const double aspect = double(kWidth) / kHeight;
    std::vector<StepPicture> written;
    auto write = [&](const StepPicture& picture, const render::Shot& shot) {
        writeFileAtomically(dir / picture.file, render::encodePng(renderer.value()->render(shot.scene, shot.camera)));
        written.push_back(picture);
    };

    // The user as the first exercise begins, facing the mirror, the avatar waiting beside them.
    const Recording& first = *exercises.front().recording;
    const RoleSamples samples = samplesByRole(first, profile, "the loaded profile", "the exercise recording");
    const PerBodyPart<Pose> devices = samples.devices.front();
    write({"step3_fitted_avatar.png", "step 3: the avatar fitted from the profile waits at the walk-in spot",
           samples.times.front()},
          render::stageShot(devices, devices[index(BodyPart::Head)], waitingAtSpot(avatar, profile, spot),
                            render::View::Mirror, aspect));
    if (profile.walkin) {
        for (const ExerciseRecording& e : exercises) {
            RecordedMoment m = recordedMoment(*e.recording, "the exercise recording", profile,
                                                              "the loaded profile", avatar, avatarName, e.time, springBones);
            // The mirror where the user faces now, not where the profile's walk-in was.
            write({e.file, e.caption, e.time}, render::stageShot(m.devices, devices[index(BodyPart::Head)],
                                                                 std::move(m.palette), render::View::Mirror, aspect));
        }
    }
    renderer.value().reset();
    throwOnValidationMessages(*context.value());
    return written;
}

}  // namespace fa
