#include "vmc_session_stream.h"

#include <chrono>
#include <cstdio>

#include "avatar_coupling.h"
#include "pose_solver.h"
#include "role_samples.h"
#include "walkin_offsets.h"

namespace fa {
namespace {

// The same rest pose and humanoid map: the sender's conversion still holds.
bool sameSkeleton(const Skeleton& a, const Skeleton& b) {
    if (a.bone != b.bone || a.joints.size() != b.joints.size()) return false;
    for (size_t j = 0; j < a.joints.size(); ++j) {
        const SkeletonJoint &x = a.joints[j], &y = b.joints[j];
        if (x.parent != y.parent || x.translation != y.translation || x.rotation != y.rotation || x.scale != y.scale)
            return false;
    }
    return true;
}

}  // namespace

VmcCalibrationState vmcStateOf(CalibrationStep step) {
    switch (step) {
        case CalibrationStep::TPose: return VmcCalibrationState::WaitingForCalibration;
        case CalibrationStep::Done: return VmcCalibrationState::Calibrated;
        default: return VmcCalibrationState::Calibrating;
    }
}

VmcSessionStream::VmcSessionStream(const std::optional<VmcRequest>& request) {
    if (request) sender_ = openVmcSender(*request, "session");
}

VmcSessionStream::~VmcSessionStream() = default;
VmcSessionStream::VmcSessionStream(VmcSessionStream&&) noexcept = default;
VmcSessionStream& VmcSessionStream::operator=(VmcSessionStream&&) noexcept = default;

void VmcSessionStream::calibrating(double time, CalibrationStep step, bool tracking) {
    status(time, vmcStateOf(step), tracking);
}

void VmcSessionStream::status(double time, VmcCalibrationState state, bool tracking) {
    if (sender_) sender_->sendStatus(time, state, tracking);
}

void VmcSessionStream::posed(double time, const Skeleton& fitted, const std::vector<glm::dmat4>& world, bool tracking) {
    if (!sender_) return;
    if (!skeleton_ || !sameSkeleton(*skeleton_, fitted)) {
        sender_->setSkeleton(fitted);
        skeleton_ = fitted;
    }
    sender_->send(world, time, VmcCalibrationState::Calibrated, tracking);
}

void VmcSessionStream::summary() const {
    if (!sender_) return;
    std::printf("session: VMC, %zu frames sent to %s, %zu datagrams failed\n", sender_->framesSent(),
                sender_->describe().c_str(), sender_->failedSends());
    std::fflush(stdout);
}

GuidedSessionResult runGuidedSessionStreaming(const GuidedSessionOptions& options, const CalibrationLog& print,
                                              const Skeleton& avatar, const std::string& avatarName,
                                              VmcSessionStream& vmc, bool paced) {
    GuidedSession session(options, print);
    const auto wallStart = std::chrono::steady_clock::now();
    std::optional<double> firstTime;
    std::optional<FittedSkeleton> fitted;
    std::optional<PoseSolver> solver;
    std::vector<std::optional<Pose>> latest;  // by recording device: its last pose
    size_t framesSeen = 0;
    std::vector<glm::dmat4> world;
    while (session.advance()) {
        if (!firstTime) firstTime = session.time();
        if (paced) waitForStreamTime(wallStart, session.time() - *firstTime);
        const Recording& rec = session.recording();
        latest.resize(rec.devices.size());
        for (; framesSeen < rec.frames.size(); ++framesSeen)
            for (const DeviceSample& s : rec.frames[framesSeen].samples) latest[s.device] = s.pose;
        const CalibrationFlow& flow = session.flow();
        if (!flow.done()) {
            vmc.calibrating(session.time(), flow.step(), !session.paused());
            continue;
        }
        if (!solver) {
            // Steps 3 and 4 as the saved profile takes them (verb_session.cpp), said nothing of:
            // the session prints them once, when it saves.
            Profile profile = flow.profile();
            const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
            fitted = coupleAvatar(profile, avatar, avatarName, ScalingMethod::Fitted, mode);
            solver.emplace(*fitted, *profile.offsets, profile, rec.wristOffset);
        }
        PerBodyPart<Pose> devices{};
        for (int part = 0; part < kBodyPartCount; ++part)
            if (const std::optional<Pose>& p = latest[flow.identification()->device[part]]) devices[part] = *p;
        solver->solve(devices, world);
        vmc.posed(session.time(), fitted->skeleton, world, true);
    }
    return session.finish();
}

void streamRecordedExercises(const Profile& profile, const Skeleton& avatar, const std::string& avatarName,
                             const Recording& recording, const std::string& profileName, VmcSessionStream& vmc,
                             bool paced) {
    if (!vmc) return;
    const RoleSamples samples = samplesByRole(recording, profile, profileName, "the exercises' recording");
    std::optional<FittedSkeleton> fitted;
    std::optional<PoseSolver> solver;
    if (profile.walkin) {
        fitted = fitSkeleton(avatar, profile, ScalingMethod::Fitted);
        const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
        solver.emplace(*fitted, computeWalkinOffsets(profile, *fitted, avatarName, ScalingMethod::Fitted, mode).offsets,
                       profile, recording.wristOffset);
    } else {
        std::printf("session: the profile has no walk-in, so no tracker offsets: the VMC stream says calibrated and "
                    "sends no bones\n");
    }
    const auto wallStart = std::chrono::steady_clock::now();
    std::vector<glm::dmat4> world;
    for (size_t k = 0; k < samples.times.size(); ++k) {
        if (paced) waitForStreamTime(wallStart, samples.times[k] - samples.times[0]);
        if (!solver) {
            vmc.status(samples.times[k], VmcCalibrationState::Calibrated, true);
            continue;
        }
        solver->solve(samples.devices[k], world);
        vmc.posed(samples.times[k], fitted->skeleton, world, true);
    }
    vmc.summary();
}

}  // namespace fa
