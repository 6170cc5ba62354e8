#include "vmc_sender.h"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "error.h"
#include "osc_packet.h"

namespace fa {

std::optional<VmcTarget> parseVmcTarget(std::string_view text) {
    if (text == "default") return VmcTarget{"127.0.0.1", kVmcDefaultPort};
    const size_t colon = text.rfind(':');
    if (colon == std::string_view::npos) return std::nullopt;
    std::string_view host = text.substr(0, colon), port = text.substr(colon + 1);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    else if (host.find(':') != std::string_view::npos) return std::nullopt;  // IPv6 needs its brackets
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (host.empty() || port.empty() || ec != std::errc() || end != port.data() + port.size() || value < 1 || value > 65535)
        return std::nullopt;
    return VmcTarget{std::string(host), static_cast<std::uint16_t>(value)};
}

namespace {

std::vector<std::uint8_t> boneMessage(const char* name, const glm::vec3& p, const glm::quat& q) {
    OscMessage m(std::string_view(name) == "root" ? "/VMC/Ext/Root/Pos" : "/VMC/Ext/Bone/Pos");
    m.add(std::string_view(name)).add(p.x).add(p.y).add(p.z).add(q.x).add(q.y).add(q.z).add(q.w);
    return m.bytes();
}

}  // namespace

std::vector<std::vector<std::uint8_t>> vmcDatagrams(const VmcFrame& frame, bool bundled) {
    std::vector<std::vector<std::uint8_t>> messages;
    messages.reserve((frame.pose ? frame.pose->bones.size() : 0) + 3);
    if (frame.pose) {
        messages.push_back(boneMessage("root", frame.pose->rootPosition, frame.pose->rootRotation));
        for (const VmcBone& b : frame.pose->bones) messages.push_back(boneMessage(unityBoneName(b.bone), b.position, b.rotation));
    }
    // VMC's OK: loaded (whether the bones come), calibration state, calibration mode (0,
    // normal), tracking status.
    messages.push_back(OscMessage("/VMC/Ext/OK")
                           .add(std::int32_t{frame.pose ? 1 : 0})
                           .add(static_cast<std::int32_t>(frame.state))
                           .add(std::int32_t{0})
                           .add(std::int32_t{frame.tracking ? 1 : 0})
                           .bytes());
    messages.push_back(OscMessage("/VMC/Ext/T").add(static_cast<float>(frame.time)).bytes());
    if (!bundled) return messages;
    std::vector<std::vector<std::uint8_t>> out, group;
    size_t size = kOscBundleHeaderSize;
    for (auto& m : messages) {
        if (!group.empty() && size + oscBundleElementSize(m) > kVmcMaxDatagram) {
            out.push_back(oscBundle(group));
            group.clear();
            size = kOscBundleHeaderSize;
        }
        size += oscBundleElementSize(m);
        group.push_back(std::move(m));
    }
    if (!group.empty()) out.push_back(oscBundle(group));
    return out;
}

VmcSender::VmcSender(const VmcTarget& target, const Skeleton& fitted, const VmcSendOptions& options,
                     std::function<void(const std::string&)> warn)
    : VmcSender(target, options, std::move(warn)) {
    setSkeleton(fitted);
}

VmcSender::VmcSender(const VmcTarget& target, const VmcSendOptions& options, std::function<void(const std::string&)> warn)
    : target_(target), options_(options), warn_(std::move(warn)) {
    if (!(options.maxRate > 0)) throw InputError("VMC: the rate cap must be above 0 Hz");
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_DGRAM;
    hints.ai_flags = AI_NUMERICSERV;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(target.port);
    if (const int rc = getaddrinfo(target.host.c_str(), port.c_str(), &hints, &found); rc != 0 || !found)
        throw InputError("VMC target '" + describe() + "': " + gai_strerror(rc));
    socket_ = ::socket(found->ai_family, SOCK_DGRAM, 0);
    if (socket_ >= 0 && found->ai_addrlen <= sizeof address_) {
        std::memcpy(&address_, found->ai_addr, found->ai_addrlen);
        addressSize_ = found->ai_addrlen;
    }
    const int socketErrno = errno;
    freeaddrinfo(found);
    if (socket_ < 0) throw InputError("VMC target '" + describe() + "': socket: " + std::strerror(socketErrno));
}

VmcSender::~VmcSender() {
    if (socket_ >= 0) ::close(socket_);
}

std::string VmcSender::describe() const {
    const bool v6 = target_.host.find(':') != std::string::npos;
    return (v6 ? "[" + target_.host + "]" : target_.host) + ":" + std::to_string(target_.port);
}

void VmcSender::setSkeleton(const Skeleton& fitted) { job_.emplace(fitted); }

bool VmcSender::due(double time) {
    // The cap keeps a schedule of slots 1/maxRate apart rather than a minimum gap, so that a
    // source a little faster than the cap still gives the cap's rate; a stall starts it afresh.
    const double period = 1.0 / options_.maxRate;
    if (nextDue_ && time < *nextDue_ - 1e-6) return false;
    nextDue_ = (!nextDue_ || time > *nextDue_ + period) ? time + period : *nextDue_ + period;
    return true;
}

void VmcSender::transmit(const VmcFrame& frame) {
    for (const auto& datagram : vmcDatagrams(frame, options_.bundled)) {
        const ssize_t sent = ::sendto(socket_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                                      reinterpret_cast<const sockaddr*>(&address_), addressSize_);
        if (sent == static_cast<ssize_t>(datagram.size())) continue;
        if (failedSends_++ == 0 && warn_)
            warn_("VMC: sending to " + describe() + " failed (" + (sent < 0 ? std::strerror(errno) : "short send") +
                  "); the stream goes on, failures are counted");
    }
    ++framesSent_;
}

bool VmcSender::send(const std::vector<glm::dmat4>& world, double time, VmcCalibrationState state, bool tracking) {
    if (!job_) throw std::logic_error("VmcSender::send before a skeleton was set");
    if (!due(time)) return false;
    job_->convert(world, pose_);
    transmit({&pose_, time, state, tracking});
    return true;
}

bool VmcSender::sendStatus(double time, VmcCalibrationState state, bool tracking) {
    if (!due(time)) return false;
    transmit({nullptr, time, state, tracking});
    return true;
}

}  // namespace fa
