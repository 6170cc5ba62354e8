#pragma once
// The live VMC stream (the Virtual Motion Capture protocol, OSC 1.0 over UDP): what `animate
// --vmc` and `session --vmc` send once a frame (app/README.md, "`--vmc`"). One frame is
// /VMC/Ext/Root/Pos, a /VMC/Ext/Bone/Pos for every humanoid bone the avatar has, /VMC/Ext/OK
// and /VMC/Ext/T; before there is a pose to send (a session still calibrating) only OK, saying
// so, and T. Bundled (timetag "immediately", split so no datagram passes
// kVmcMaxDatagram) or one datagram a message. UDP is fire and forget: a send that fails is
// counted and reported once, never fatal, and never waits.
#include <sys/socket.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vmc_pose.h"

namespace fa {

// Where the stream goes. "default" is VMC's usual receiver port on this machine.
struct VmcTarget {
    std::string host;
    std::uint16_t port = 0;
};
constexpr std::uint16_t kVmcDefaultPort = 39539;
// "HOST:PORT" (an IPv6 host in brackets: "[::1]:39539") or "default" (127.0.0.1:39539);
// nullopt for anything else: an empty host, a port that is not 1 to 65535.
std::optional<VmcTarget> parseVmcTarget(std::string_view text);

// The payload UDP carries whole on any path with Ethernet's 1500-byte MTU, with room left for
// the IPv4 or IPv6 and UDP headers and a tunnel's (1500 - 40 - 8 = 1452 for IPv6).
constexpr size_t kVmcMaxDatagram = 1400;

// /VMC/Ext/OK's calibration state, the protocol's numbers (the VMC protocol's specification,
// protocol.vmc.info, "Marionette": Uncalibrated 0, WaitingForCalibrating 1, Calibrating 2,
// Calibrated 3; OK's other arguments: loaded 0 or 1, calibration mode 0 for normal, tracking
// status 1 OK, 0 bad).
enum class VmcCalibrationState : std::int32_t { Uncalibrated = 0, WaitingForCalibration = 1, Calibrating = 2, Calibrated = 3 };

struct VmcFrame {
    // The bones; null for a frame with no pose (OK with loaded 0, which the specification
    // gives for "no bone data follows", and T).
    const VmcPose* pose = nullptr;
    double time = 0;                   // seconds, /VMC/Ext/T
    VmcCalibrationState state = VmcCalibrationState::Calibrated;
    bool tracking = true;              // all six devices tracked: /VMC/Ext/OK's tracking status
};

// A frame's datagrams: bundled, as few bundles as kVmcMaxDatagram allows, in the messages'
// order (Root/Pos, the bones parents first, OK, T; without a pose OK and T); unbundled, one
// message each.
std::vector<std::vector<std::uint8_t>> vmcDatagrams(const VmcFrame& frame, bool bundled);

struct VmcSendOptions {
    bool bundled = true;
    double maxRate = 60;  // Hz: frames closer than this are not sent
};

class VmcSender {
public:
    // Resolves the host (numeric or a name) and opens a non-blocking UDP socket. Throws
    // InputError naming the target when the host cannot be resolved or maxRate is not positive.
    // warn: told once, at the first failed send, what failed.
    VmcSender(const VmcTarget& target, const Skeleton& fitted, const VmcSendOptions& options,
              std::function<void(const std::string&)> warn);
    // The same with no skeleton yet (a session before its avatar is fitted): only sendStatus
    // until setSkeleton.
    VmcSender(const VmcTarget& target, const VmcSendOptions& options, std::function<void(const std::string&)> warn);
    ~VmcSender();
    VmcSender(const VmcSender&) = delete;
    VmcSender& operator=(const VmcSender&) = delete;

    // One frame: world as PoseSolver::solve gives it, time in seconds (the stream's clock, which
    // the rate cap counts in). False where the rate cap left the frame out.
    // Throws std::logic_error before a skeleton is set.
    bool send(const std::vector<glm::dmat4>& world, double time, VmcCalibrationState state, bool tracking = true);
    // A frame with no pose: OK (loaded 0, `state`) and T, under the same rate cap.
    bool sendStatus(double time, VmcCalibrationState state, bool tracking = true);
    // The fitted skeleton the next send()s' world transforms are of (a new fit, another avatar).
    void setSkeleton(const Skeleton& fitted);
    bool hasSkeleton() const { return job_.has_value(); }

    size_t framesSent() const { return framesSent_; }
    size_t failedSends() const { return failedSends_; }  // datagrams
    std::string describe() const;  // "127.0.0.1:39539"

private:
    VmcTarget target_;
    VmcSendOptions options_;
    std::function<void(const std::string&)> warn_;
    std::optional<VmcPoseJob> job_;
    VmcPose pose_;
    int socket_ = -1;
    sockaddr_storage address_{};         // the resolved host and port
    socklen_t addressSize_ = 0;
    std::optional<double> nextDue_;      // the rate cap's next slot, stream seconds
    size_t framesSent_ = 0, failedSends_ = 0;

    bool due(double time);  // the rate cap: true where this frame's slot has come (and takes it)
    void transmit(const VmcFrame& frame);
};

}  // namespace fa
