// The VMC stream's sender (engine/vmc/vmc_sender.h): the target's grammar, the frame's messages and
// their split into datagrams, and the sender over a real UDP socket on this machine: what
// arrives, the rate cap, and a send that fails without stopping the stream.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "error.h"
#include "osc_packet.h"
#include "procedural_avatar.h"
#include "vmc_sender.h"

namespace fa {
namespace {

TEST(VmcTarget, HostPortAndDefault) {
    const auto a = parseVmcTarget("127.0.0.1:39539");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->host, "127.0.0.1");
    EXPECT_EQ(a->port, 39539);
    const auto d = parseVmcTarget("default");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->host, "127.0.0.1");
    EXPECT_EQ(d->port, kVmcDefaultPort);
    const auto v6 = parseVmcTarget("[::1]:9000");
    ASSERT_TRUE(v6);
    EXPECT_EQ(v6->host, "::1");
    EXPECT_EQ(parseVmcTarget("studio-pc:1")->host, "studio-pc");
}

TEST(VmcTarget, MalformedIsRefused) {
    for (const char* bad : {"", "127.0.0.1", ":39539", "127.0.0.1:", "127.0.0.1:0", "127.0.0.1:65536",
                            "127.0.0.1:39539x", "127.0.0.1:-1", "::1:9000", "[]:9000", "host: 9"})
        EXPECT_FALSE(parseVmcTarget(bad)) << bad;
}

Skeleton presetSkeleton() { return makeProceduralSkeleton(*presetProportions("SA_male"), "SA_male"); }

// The messages' addresses in one datagram, bundled or not (the OSC strings up to their NUL).
std::vector<std::string> addressesIn(const std::vector<std::uint8_t>& d) {
    auto readInt = [&](size_t at) {
        return static_cast<size_t>(d[at]) << 24 | static_cast<size_t>(d[at + 1]) << 16 |
               static_cast<size_t>(d[at + 2]) << 8 | d[at + 3];
    };
    std::vector<std::string> out;
    const std::string head(reinterpret_cast<const char*>(d.data()));
    if (head != "#bundle") return {head};
    for (size_t at = 16; at < d.size();) {
        const size_t size = readInt(at);
        out.emplace_back(reinterpret_cast<const char*>(d.data() + at + 4));
        at += 4 + size;
    }
    return out;
}

TEST(VmcDatagrams, EveryBoneOnceInOrderAndNoDatagramTooLarge) {
    const Skeleton s = presetSkeleton();
    VmcPoseJob job(s);
    VmcPose pose;
    job.convert(modelTransforms(s), pose);
    const size_t messages = pose.bones.size() + 3;
    const auto bundled = vmcDatagrams({&pose, 1.0}, true);
    const auto single = vmcDatagrams({&pose, 1.0}, false);
    ASSERT_EQ(single.size(), messages);
    std::vector<std::string> all;
    for (const auto& d : bundled) {
        EXPECT_LE(d.size(), kVmcMaxDatagram);
        for (const std::string& a : addressesIn(d)) all.push_back(a);
    }
    ASSERT_EQ(all.size(), messages);
    EXPECT_EQ(all.front(), "/VMC/Ext/Root/Pos");
    EXPECT_EQ(all[all.size() - 2], "/VMC/Ext/OK");
    EXPECT_EQ(all.back(), "/VMC/Ext/T");
    for (size_t i = 1; i + 2 < all.size(); ++i) EXPECT_EQ(all[i], "/VMC/Ext/Bone/Pos");
    // A bone message is 76 to 80 bytes in a bundle: a preset's 20-odd bones need two bundles,
    // and the split takes no more than the size demands.
    size_t total = kOscBundleHeaderSize;
    for (const auto& m : single) total += m.size() + 4;
    EXPECT_EQ(bundled.size(), (total + kVmcMaxDatagram - 1) / kVmcMaxDatagram);
    for (const auto& m : single) EXPECT_EQ(m.size() % 4, 0u);
}

// A UDP socket on 127.0.0.1 at a port the system picks.
struct Receiver {
    int fd = -1;
    std::uint16_t port = 0;
    Receiver() {
        fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
        socklen_t len = sizeof a;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
        port = ntohs(a.sin_port);
        timeval wait{0, 200000};
        ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
        int big = 1 << 22;
        ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
    }
    ~Receiver() { ::close(fd); }
    std::vector<std::vector<std::uint8_t>> drain() {
        std::vector<std::vector<std::uint8_t>> out;
        std::vector<std::uint8_t> buffer(65536);
        for (ssize_t n; (n = ::recv(fd, buffer.data(), buffer.size(), 0)) > 0;) out.emplace_back(buffer.begin(), buffer.begin() + n);
        return out;
    }
};

TEST(VmcSender, WhatArrivesIsTheFramesDatagrams) {
    Receiver rx;
    ASSERT_GT(rx.port, 0);
    const Skeleton s = presetSkeleton();
    VmcSender sender({"127.0.0.1", rx.port}, s, {}, nullptr);
    ASSERT_TRUE(sender.send(modelTransforms(s), 2.0, VmcCalibrationState::Calibrated));
    VmcPoseJob job(s);
    VmcPose pose;
    job.convert(modelTransforms(s), pose);
    EXPECT_EQ(rx.drain(), vmcDatagrams({&pose, 2.0}, true));
    EXPECT_EQ(sender.failedSends(), 0u);
}

TEST(VmcSender, RateCapGivesSixtyOfNinetyFramesASecond) {
    Receiver rx;
    const Skeleton s = presetSkeleton();
    VmcSender sender({"127.0.0.1", rx.port}, s, {.bundled = false, .maxRate = 60}, nullptr);
    const std::vector<glm::dmat4> rest = modelTransforms(s);
    size_t sent = 0;
    for (int k = 0; k < 90; ++k) sent += sender.send(rest, 10.0 + k / 90.0, VmcCalibrationState::Calibrated);
    EXPECT_EQ(sent, 60u);
    EXPECT_EQ(sender.framesSent(), 60u);
    // A source slower than the cap is not held back.
    VmcSender slow({"127.0.0.1", rx.port}, s, {.bundled = false, .maxRate = 60}, nullptr);
    for (int k = 0; k < 30; ++k) EXPECT_TRUE(slow.send(rest, k / 30.0, VmcCalibrationState::Calibrated)) << k;
    EXPECT_THROW(VmcSender({"127.0.0.1", rx.port}, s, {.maxRate = 0}, nullptr), InputError);
}

TEST(VmcSender, FailedSendsAreCountedAndWarnedOnceNotFatal) {
    // The broadcast address without SO_BROADCAST: every send is refused (EACCES) at once.
    const Skeleton s = presetSkeleton();
    int warnings = 0;
    std::string said;
    VmcSender sender({"255.255.255.255", 39539}, s, {}, [&](const std::string& line) {
        ++warnings;
        said = line;
    });
    const std::vector<glm::dmat4> rest = modelTransforms(s);
    for (int k = 0; k < 10; ++k) EXPECT_TRUE(sender.send(rest, k * 0.1, VmcCalibrationState::Calibrated));
    EXPECT_EQ(sender.framesSent(), 10u);
    EXPECT_GE(sender.failedSends(), 10u);
    EXPECT_EQ(warnings, 1);
    EXPECT_NE(said.find("255.255.255.255:39539"), std::string::npos) << said;
}

// A session still calibrating has no pose: its frame is OK, saying no bones follow (loaded 0)
// and the state, and T; the bytes written out by hand from OSC 1.0's rules.
TEST(VmcDatagrams, AFrameWithoutAPoseIsOkLoadedZeroAndT) {
    const auto single = vmcDatagrams({nullptr, 2.0, VmcCalibrationState::Calibrating, false}, false);
    ASSERT_EQ(single.size(), 2u);
    const std::vector<std::uint8_t> ok = {'/', 'V', 'M', 'C', '/', 'E', 'x', 't', '/', 'O', 'K', 0,
                                          ',', 'i', 'i', 'i', 'i', 0, 0, 0,  //
                                          0, 0, 0, 0,   // loaded 0
                                          0, 0, 0, 2,   // calibrating
                                          0, 0, 0, 0,   // mode normal
                                          0, 0, 0, 0};  // tracking bad
    EXPECT_EQ(single[0], ok);
    EXPECT_EQ(single[1], OscMessage("/VMC/Ext/T").add(2.0f).bytes());
    EXPECT_EQ(vmcDatagrams({nullptr, 2.0, VmcCalibrationState::Calibrating, false}, true),
              std::vector<std::vector<std::uint8_t>>{oscBundle(single)});
}

// The protocol's numbers (protocol.vmc.info, "Marionette"): a receiver reads them as such.
TEST(VmcDatagrams, TheCalibrationStatesAreTheProtocols) {
    EXPECT_EQ(static_cast<int>(VmcCalibrationState::Uncalibrated), 0);
    EXPECT_EQ(static_cast<int>(VmcCalibrationState::WaitingForCalibration), 1);
    EXPECT_EQ(static_cast<int>(VmcCalibrationState::Calibrating), 2);
    EXPECT_EQ(static_cast<int>(VmcCalibrationState::Calibrated), 3);
    const Skeleton s = presetSkeleton();
    VmcPoseJob job(s);
    VmcPose pose;
    job.convert(modelTransforms(s), pose);
    const auto all = vmcDatagrams({&pose, 1.0, VmcCalibrationState::Calibrated, true}, false);
    EXPECT_EQ(all[all.size() - 2], OscMessage("/VMC/Ext/OK")
                                       .add(std::int32_t{1})
                                       .add(std::int32_t{3})
                                       .add(std::int32_t{0})
                                       .add(std::int32_t{1})
                                       .bytes());
}

// A sender made before the avatar is fitted: status frames under the same rate cap, then the
// pose once it has the skeleton; a pose before that is a bug, not a frame.
TEST(VmcSender, StatusFramesUntilTheSkeletonThenThePose) {
    Receiver rx;
    VmcSender sender({"127.0.0.1", rx.port}, {.bundled = true, .maxRate = 60}, nullptr);
    EXPECT_FALSE(sender.hasSkeleton());
    const Skeleton s = presetSkeleton();
    const std::vector<glm::dmat4> rest = modelTransforms(s);
    EXPECT_THROW(sender.send(rest, 0.0, VmcCalibrationState::Calibrated), std::logic_error);
    size_t sent = 0;
    for (int k = 0; k < 90; ++k) sent += sender.sendStatus(k / 90.0, VmcCalibrationState::Calibrating);
    EXPECT_EQ(sent, 60u);
    std::vector<std::vector<std::uint8_t>> received = rx.drain();
    ASSERT_EQ(received.size(), 60u);
    EXPECT_EQ(received.front(), vmcDatagrams({nullptr, 0.0, VmcCalibrationState::Calibrating, true}, true).front());
    sender.setSkeleton(s);
    ASSERT_TRUE(sender.send(rest, 1.0, VmcCalibrationState::Calibrated));
    VmcPoseJob job(s);
    VmcPose pose;
    job.convert(rest, pose);
    EXPECT_EQ(rx.drain(), vmcDatagrams({&pose, 1.0, VmcCalibrationState::Calibrated, true}, true));
    EXPECT_EQ(sender.framesSent(), 61u);
}

}  // namespace
}  // namespace fa
