#pragma once
// `session --vmc` (app/README.md, "`--vmc`"): the VMC stream of a session, whichever surface
// runs it. Each frame the surface hands over what it has: while calibrating, the flow's step
// (the frame then carries /VMC/Ext/OK with loaded 0 and the protocol's calibration state, and
// T); once the avatar is fitted and posed, the pose on the fitted skeleton (every humanoid bone,
// OK "calibrated"). A new fit or another avatar (the fine adjustment, the chooser) is followed
// by comparing the skeleton each frame. Made without a request, it sends nothing.
#include <optional>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "calibration_flow.h"
#include "guided_session.h"
#include "vmc_option.h"

namespace fa {

// The protocol's calibration state for a step of the flow: step 1 waits for its press
// (WaitingForCalibration), steps 2 to 4 run (Calibrating), then Calibrated.
VmcCalibrationState vmcStateOf(CalibrationStep step);

class VmcSessionStream {
public:
    VmcSessionStream() = default;  // sends nothing
    // Opens the sender (openVmcSender's line on stdout). InputError as VmcSender's constructor.
    explicit VmcSessionStream(const std::optional<VmcRequest>& request);
    ~VmcSessionStream();
    VmcSessionStream(VmcSessionStream&&) noexcept;
    VmcSessionStream& operator=(VmcSessionStream&&) noexcept;

    explicit operator bool() const { return sender_ != nullptr; }
    // time: the session's clock in seconds (non-decreasing; the rate cap counts in it).
    // tracking: every device the step needs is tracked (no dropout pause).
    void calibrating(double time, CalibrationStep step, bool tracking);
    void status(double time, VmcCalibrationState state, bool tracking);
    // world: every joint of `fitted`, stage space, as PoseSolver::solve gives them.
    void posed(double time, const Skeleton& fitted, const std::vector<glm::dmat4>& world, bool tracking);
    // The frames sent and the datagrams that failed, one line on stdout; nothing without a sender.
    void summary() const;

private:
    std::unique_ptr<VmcSender> sender_;
    std::optional<Skeleton> skeleton_;  // the one the sender converts for
};

// The headless session (runGuidedSession) with its stream: each sample's calibration state
// while calibrating; once the walk-in press ends it, the avatar fitted and its walk-in offsets
// taken as the saved profile's are (steps 3 and 4, coupleAvatar with the measured walk-in), the
// pose solved at every sample after it until the session's end. `paced`: each sample leaves at
// its time on the wall clock, as animate --vmc paces a recording (a receiver sees the session
// as it would happen); else as fast as the session computes (FITTED_AVATARS_SIM_PACE=fast).
GuidedSessionResult runGuidedSessionStreaming(const GuidedSessionOptions& options, const CalibrationLog& print,
                                              const Skeleton& avatar, const std::string& avatarName,
                                              VmcSessionStream& vmc, bool paced);

// The headless `session --profile` (runProfileSession): the simulated user's exercises, recorded
// whole, posed on the avatar fitted and coupled as `animate` does (steps 3 and 4 from the
// profile) and streamed sample by sample, `paced` as above. A profile without a walk-in has no
// tracker offsets to pose with: each sample's frame is then OK alone (calibrated, loaded 0),
// and a line says so.
void streamRecordedExercises(const Profile& profile, const Skeleton& avatar, const std::string& avatarName,
                             const Recording& recording, const std::string& profileName, VmcSessionStream& vmc,
                             bool paced);

}  // namespace fa
