#include "xr_session_scene.h"

#include "error.h"
#include "session_pictures.h"
#include "stage_scene.h"
#include "walkin_offsets.h"

namespace fa {

struct LiveStage::Posed {
    Pose facing;  // the HMD at the walk-in press: the mirror stands before it
    std::array<int, kBodyPartCount> deviceOfRole{};
    std::unique_ptr<PoseSolver> solver;
    std::unique_ptr<SkinningPalette> skinning;
    std::vector<glm::mat4> model, palette;  // per joint, rewritten every frame
};

LiveStage::LiveStage(const Avatar& avatar, std::string avatarName, std::vector<RecordedDevice> devices)
    : avatar_(avatar), avatarName_(std::move(avatarName)), devices_(std::move(devices)) {}

LiveStage::~LiveStage() = default;

void LiveStage::addFrame(const Frame& frame) {
    for (const DeviceSample& s : frame.samples)
        if (s.device >= 0 && s.device < kBodyPartCount) latest_[s.device] = s.pose;
    if (!firstFacing_ && latest_[index(BodyPart::Head)]) firstFacing_ = latest_[index(BodyPart::Head)];
}

void LiveStage::calibrated(const Profile& profile, const Vec3& wristOffset) {
    if (!profile.walkin) throw std::logic_error("LiveStage::calibrated before the walk-in");
    auto p = std::make_unique<Posed>();
    p->facing = profile.walkin->devices[index(BodyPart::Head)];
    for (int part = 0; part < kBodyPartCount; ++part) {
        p->deviceOfRole[part] = -1;
        for (size_t d = 0; d < devices_.size(); ++d)
            if (devices_[d].id == profile.roles[part]) p->deviceOfRole[part] = static_cast<int>(d);
        if (p->deviceOfRole[part] < 0)
            throw InputError("the session's profile names a " + std::string(bodyPartName(static_cast<BodyPart>(part))) +
                             " device '" + profile.roles[part] + "' the session does not have");
    }
    const FittedSkeleton fitted = fitSkeleton(avatar_.skeleton, profile, ScalingMethod::Fitted);
    const TrackerOffsets offsets =
        computeWalkinOffsets(profile, fitted, avatarName_, ScalingMethod::Fitted, WalkinMode::Measured).offsets;
    p->solver = std::make_unique<PoseSolver>(fitted, offsets, profile, wristOffset);
    p->skinning = std::make_unique<SkinningPalette>(fitted, avatar_.inverseBind);
    p->model.resize(p->solver->jointCount());
    p->palette.resize(p->solver->jointCount());
    posed_ = std::move(p);
}

std::optional<render::RenderScene> LiveStage::scene(const CalibrationFlow& flow) {
    if (!firstFacing_) return std::nullopt;
    PerBodyPart<Pose> devices;
    for (int part = 0; part < kBodyPartCount; ++part) devices[part] = latest_[part].value_or(*firstFacing_);
    std::vector<glm::mat4> palette;
    Pose facing = *firstFacing_;
    if (posed_) {
        PerBodyPart<Pose> byRole;
        for (int part = 0; part < kBodyPartCount; ++part) byRole[part] = devices[posed_->deviceOfRole[part]];
        posed_->solver->solve(byRole, posed_->model);
        posed_->skinning->run(posed_->model, posed_->palette);
        palette = posed_->palette;
        facing = posed_->facing;
    } else if (flow.step() == CalibrationStep::WalkIn) {
        if (waiting_.empty()) waiting_ = waitingAtSpot(avatar_, flow.profile(), WalkinSpot{});
        palette = waiting_;
    }
    render::RenderScene scene =
        render::stageShot(devices, facing, std::move(palette), render::View::FirstPerson, 1.0).scene;
    // Only the devices seen so far; the camera is each eye's (the plugin's), not the shot's.
    std::erase_if(scene.devices, [&](const render::DeviceModel& d) { return !latest_[index(d.role)]; });
    return scene;
}

}  // namespace fa
