#include "session_pictures.h"

#include <cstdlib>
#include <cstring>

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

bool validationRequested() {
    const char* v = std::getenv("FA_VULKAN_VALIDATION");
    return v && std::strcmp(v, "") != 0 && std::strcmp(v, "0") != 0;
}

// Every device's latest pose at `time` (each holding its last pose, as animate does).
PerBodyPart<Pose> devicesAt(const RoleSamples& samples, double time) {
    size_t k = 0;
    while (k + 1 < samples.times.size() && samples.times[k + 1] <= time) ++k;
    return samples.devices[k];
}

}  // namespace

std::vector<glm::mat4> waitingAvatarPalette(const Avatar& avatar, const Profile& profile, const WalkinSpot& spot) {
    const FittedSkeleton fitted = fitSkeleton(avatar.skeleton, profile, ScalingMethod::Fitted);
    const glm::dmat4 place = glm::translate(glm::dmat4(1.0), Vec3(spot.x, 0.0, spot.z)) *
                             glm::mat4_cast(glm::angleAxis(glm::radians(spot.yawDeg), Vec3(0, 1, 0)));
    std::vector<glm::dmat4> world = modelTransforms(fitted.skeleton);
    for (glm::dmat4& j : world) j = place * j;
    std::vector<glm::mat4> palette;
    for (const glm::dmat4& j : skinningPalette(world, fitted, avatar.inverseBind)) palette.emplace_back(j);
    return palette;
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
                                           const std::filesystem::path& dir) {
    auto context = render::GpuContextBuilder().requestValidation(validationRequested()).build();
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

    struct Planned {
        StepPicture picture;
        render::View view;
        enum { None, Waiting, Posed } avatar;
    };
    const std::vector<Planned> plan = {
        {{"step1_tpose.png", "step 1: T-pose, each device in its role's colour", times.tpose}, render::View::Mirror, Planned::None},
        {{"step2a_arm_circles.png", "step 2a: arm circles, shoulders converged", times.armCircles}, render::View::Mirror, Planned::None},
        {{"step2b_head_rotations.png", "step 2b: head rotations, neck converged", times.headRotations}, render::View::Mirror, Planned::None},
        {{"step2c_leg_swings.png", "step 2c: leg swings, hips converged", times.legSwings}, render::View::Mirror, Planned::None},
        {{"step3_fitted_avatar.png", "step 3: the fitted avatar waits at the walk-in spot", times.legSwings}, render::View::Mirror, Planned::Waiting},
        {{"step4_walkin_mirror.png", "step 4: walked in, trigger pressed: the avatar on the user", times.walkin}, render::View::Mirror, Planned::Posed},
        {{"step4_walkin_top.png", "step 4, top view: avatar and trackers from above", times.walkin}, render::View::Top, Planned::Posed},
    };
    std::vector<StepPicture> written;
    for (const Planned& p : plan) {
        std::vector<glm::mat4> palette;
        PerBodyPart<Pose> devices = devicesAt(samples, p.picture.time);
        if (p.avatar == Planned::Waiting) palette = waitingAvatarPalette(avatar, profile, spot);
        if (p.avatar == Planned::Posed) {
            render::RecordedMoment m = render::recordedMoment(recording, "the session's recording", profile,
                                                              "the session's profile", avatar, avatarName, p.picture.time);
            palette = std::move(m.palette);
            devices = m.devices;
        }
        const Pose& facing = p.avatar == Planned::Posed ? walkinFacing : tposeFacing;
        const render::Shot shot = render::stageShot(devices, facing, std::move(palette), p.view, aspect);
        const std::string png = render::encodePng(renderer.value()->render(shot.scene, shot.camera));
        writeFileAtomically(dir / p.picture.file, png);
        written.push_back(p.picture);
    }
    renderer.value().reset();
    const render::ValidationLog& log = context.value()->validation();
    if (log.warningsAndErrors() > 0) {
        std::string all;
        for (const std::string& m : log.messages()) all += "\n" + m;
        throw render::GpuError(std::to_string(log.warningsAndErrors()) + " Vulkan validation warnings or errors:" + all);
    }
    return written;
}

}  // namespace fa
