#include "xr_session_scene.h"

#include <cmath>

#include "dropout_watch.h"
#include "error.h"
#include "session_pictures.h"
#include "spring_bone_animator.h"
#include "walkin_offsets.h"

namespace fa {

struct LiveStage::Posed {
    Pose facing;  // LiveStage::calibrated's: the mirror stands before it
    std::array<int, kBodyPartCount> deviceOfRole{};
    std::unique_ptr<PoseSolver> solver;
    std::unique_ptr<SkinningPalette> skinning;
    SpringBoneAnimator springs;  // on the solved pose, before the palette
    std::vector<glm::mat4> model, palette;  // per joint, rewritten every frame
};

LiveStage::LiveStage(const Avatar& avatar, std::string avatarName, std::vector<RecordedDevice> devices, bool springBones)
    : avatar_(avatar), avatarName_(std::move(avatarName)), devices_(std::move(devices)), springBones_(springBones) {}

LiveStage::~LiveStage() = default;

void LiveStage::addFrame(const Frame& frame) {
    now_ = frame.time;
    for (const DeviceSample& s : frame.samples)
        if (s.device >= 0 && s.device < kBodyPartCount) {
            latest_[s.device] = s.pose;
            seenAt_[s.device] = frame.time;
        }
    if (!firstFacing_ && latest_[index(BodyPart::Head)]) firstFacing_ = latest_[index(BodyPart::Head)];
}

void LiveStage::calibrated(const Profile& profile, const Vec3& wristOffset, const Pose& facing, ScalingMethod method) {
    if (!profile.walkin) throw std::logic_error("LiveStage::calibrated before the walk-in");
    auto p = std::make_unique<Posed>();
    p->facing = facing;
    for (int part = 0; part < kBodyPartCount; ++part) {
        p->deviceOfRole[part] = -1;
        for (size_t d = 0; d < devices_.size(); ++d)
            if (devices_[d].id == profile.roles[part]) p->deviceOfRole[part] = static_cast<int>(d);
        if (p->deviceOfRole[part] < 0)
            throw InputError("the session's profile names a " + std::string(bodyPartName(static_cast<BodyPart>(part))) +
                             " device '" + profile.roles[part] + "' the session does not have");
    }
    const FittedSkeleton fitted = fitSkeleton(avatar_.skeleton, profile, method);
    const TrackerOffsets offsets = computeWalkinOffsets(profile, fitted, avatarName_, method, WalkinMode::Measured).offsets;
    p->solver = std::make_unique<PoseSolver>(fitted, offsets, profile, wristOffset);
    p->skinning = std::make_unique<SkinningPalette>(fitted, avatar_.inverseBind);
    p->springs = SpringBoneAnimator(avatar_.springBones, fitted, springBones_);
    p->model.resize(p->solver->jointCount());
    p->palette.resize(p->solver->jointCount());
    posed_ = std::move(p);
}

std::optional<LiveStage::Moment> LiveStage::moment(const CalibrationFlow* flow) {
    if (!firstFacing_) return std::nullopt;
    Moment m;
    for (int part = 0; part < kBodyPartCount; ++part) {
        m.devices[part] = latest_[part].value_or(*firstFacing_);
        m.shown[part] = latest_[part] && now_ - seenAt_[part] <= kDropoutSeconds;
    }
    m.facing = *firstFacing_;
    if (posed_) {
        PerBodyPart<Pose> byRole;
        for (int part = 0; part < kBodyPartCount; ++part) byRole[part] = m.devices[posed_->deviceOfRole[part]];
        posed_->solver->solve(byRole, posed_->model);
        posed_->springs.animate(now_, posed_->model);
        posed_->skinning->run(posed_->model, posed_->palette);
        m.palette = posed_->palette;
        m.facing = posed_->facing;
    } else if (flow && flow->step() == CalibrationStep::WalkIn) {
        if (waiting_.empty()) {
            // Fitted once: its palette, and its joints from above for the walk-in's top view.
            const WaitingJoints w = waitingJointsAtSpot(avatar_, flow->profile(), spot_);
            waiting_ = waitingPalette(w, avatar_);
            const Skeleton& s = w.fitted.skeleton;
            WalkinTopViewScene top;
            top.centre = Vec3(spot_.x, 0.0, spot_.z);
            top.forward = glm::angleAxis(glm::radians(spot_.yawDeg), Vec3(0, 1, 0)) * Vec3(0, 0, -1);
            for (size_t j = 0; j < s.joints.size(); ++j)
                if (s.joints[j].parent >= 0) top.bones.push_back({Vec3(w.world[s.joints[j].parent][3]), Vec3(w.world[j][3])});
            const HumanBone partBone[kBodyPartCount] = {HumanBone::Head,  HumanBone::LeftHand, HumanBone::RightHand,
                                                        HumanBone::Hips,  HumanBone::LeftFoot, HumanBone::RightFoot};
            for (int part = 0; part < kBodyPartCount; ++part)
                top.avatarParts[part] = Vec3(w.world[s.bone[index(partBone[part])]][3]);
            waitingTop_ = std::move(top);
        }
        m.palette = waiting_;
    } else if (preview_) {
        // At rest every joint's skinning matrix is the placement alone (joint x inverse bind = I).
        const WalkinSpot spot = walkinSpotBeside(*firstFacing_, *firstFacing_);
        const glm::mat4 place(glm::translate(glm::dmat4(1.0), Vec3(spot.x, 0.0, spot.z)) *
                              glm::mat4_cast(glm::angleAxis(glm::radians(spot.yawDeg), Vec3(0, 1, 0))));
        m.palette.assign(avatar_.inverseBind.size(), place);
    }
    return m;
}

std::optional<WalkinTopViewScene> LiveStage::walkinTopView(const CalibrationFlow* flow) const {
    if (!flow || flow->step() != CalibrationStep::WalkIn || !waitingTop_) return std::nullopt;
    WalkinTopViewScene top = *waitingTop_;
    for (int part = 0; part < kBodyPartCount; ++part)
        if (latest_[part] && now_ - seenAt_[part] <= kDropoutSeconds) top.devices[part] = latest_[part]->position;
    return top;
}

render::Shot LiveStage::shotOf(const Moment& m, render::View view, double aspect) {
    render::Shot shot = render::stageShot(m.devices, m.facing, m.palette, view, aspect);
    // Only the devices seen so far and not lost now, so the user sees which one the session
    // waits for.
    std::erase_if(shot.scene.devices, [&](const render::DeviceModel& d) { return !m.shown[index(d.role)]; });
    return shot;
}

}  // namespace fa
