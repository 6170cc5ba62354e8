#include "device_continuity.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "text.h"

namespace fa {
namespace {

// A last position older than this says nothing of where the device is now.
constexpr double kRecentSeconds = 0.5;
// How far a device may move between two samples: hands swing at up to about 10 m/s (11 cm a
// 90 Hz frame); the 8 cm are for tracking noise. A role swap moves a pose by the distance
// between two hands or two trackers: feet stand 15 cm and more apart, hands further. (Feet
// side by side swap unseen, and then little is wrong.)
constexpr double kLeapMetres = 0.08, kFastestMetresPerSecond = 10.0;
// A role given to another device must continue that device's last position closely: a swap
// hands the role the other device's own pose, a moment later. A glitch that throws one pose
// near where another device was is not a swap. (A hand faster than 4 m/s plus 3 cm a sample,
// a throw, can hide a swap at that very frame: it is then missed, and the avatar shows it.)
constexpr double kMatchMetres = 0.03, kMatchMetresPerSecond = 4.0;
// What a role whose device has no recent position costs in a regrouping, and how much better
// (summed distance) a regrouping of roles that all continue their devices must be to be taken.
constexpr double kUnknownMetres = 0.3, kBetterByMetres = 0.15;

}  // namespace

DeviceContinuity::DeviceContinuity(std::vector<RecordedDevice> devices)
    : devices_(std::move(devices)), deviceOfRole_(devices_.size()), last_(devices_.size()) {
    std::iota(deviceOfRole_.begin(), deviceOfRole_.end(), 0);
}

Frame DeviceContinuity::follow(const Frame& byRole, const CalibrationLog& say) {
    // The headset has no other device to swap with, so its leap is the room's: after a
    // tracking loss the runtime's reference frame can jump, and every device with it.
    Vec3 roomLeap(0.0);
    for (const DeviceSample& s : byRole.samples)
        if (s.device >= 0 && s.device < static_cast<int>(devices_.size()) &&
            devices_[s.device].kind == DeviceKind::Hmd && isFinite(s.pose.position)) {
            const Last& l = last_[deviceOfRole_[s.device]];
            const double dt = byRole.time - l.time;
            if (l.seen && dt <= kRecentSeconds &&
                glm::length(s.pose.position - l.position) > kLeapMetres + kFastestMetresPerSecond * std::max(dt, 0.0))
                roomLeap = s.pose.position - l.position;
        }
    for (DeviceKind kind : {DeviceKind::Controller, DeviceKind::Tracker}) {
        std::vector<int> roles;
        for (int r = 0; r < static_cast<int>(devices_.size()); ++r)
            if (devices_[r].kind == kind) roles.push_back(r);
        if (roles.size() > 1) regroup(byRole, roles, roomLeap, say);
    }
    Frame out = byRole;
    for (DeviceSample& s : out.samples) {
        if (s.device < 0 || s.device >= static_cast<int>(devices_.size())) continue;
        s.device = deviceOfRole_[s.device];
        if (isFinite(s.pose.position)) last_[s.device] = {s.pose.position, out.time, true};
    }
    return out;
}

void DeviceContinuity::regroup(const Frame& byRole, const std::vector<int>& roles, const Vec3& roomLeap,
                               const CalibrationLog& say) {
    // The group's roles tracked now, and where.
    std::vector<std::pair<int, Vec3>> tracked;
    for (const DeviceSample& s : byRole.samples)
        if (std::find(roles.begin(), roles.end(), s.device) != roles.end() && isFinite(s.pose.position))
            tracked.emplace_back(s.device, s.pose.position - roomLeap);
    if (tracked.empty()) return;

    struct Cost {
        int leaps = 0;        // roles whose pose would leap from its device's recent position
        double metres = 0;    // summed distance from the devices' recent positions
        bool unsure = false;  // some role's device has no recent position
        bool valid = true;    // every role given another device continues that device closely
    };
    auto costOf = [&](const std::vector<int>& deviceOfRole) {
        Cost c;
        for (const auto& [role, at] : tracked) {
            const Last& l = last_[deviceOfRole[role]];
            const double dt = std::max(byRole.time - l.time, 0.0);
            const bool moved = deviceOfRole[role] != deviceOfRole_[role];
            if (!l.seen || dt > kRecentSeconds) {
                c.valid &= !moved;
                c.metres += kUnknownMetres;
                c.unsure = true;
                continue;
            }
            const double distance = glm::length(at - l.position);
            if (moved && distance > kMatchMetres + kMatchMetresPerSecond * dt) c.valid = false;
            if (distance > kLeapMetres + kFastestMetresPerSecond * dt) ++c.leaps;
            c.metres += distance;
        }
        return c;
    };
    const Cost now = costOf(deviceOfRole_);
    // Nothing to decide while every role continues its own device.
    if (now.leaps == 0 && !now.unsure) return;

    // The group's devices, every way they can be handed to its roles (at most 3! ways).
    std::vector<int> devices;
    for (int r : roles) devices.push_back(deviceOfRole_[r]);
    std::sort(devices.begin(), devices.end());
    std::vector<int> best = deviceOfRole_;
    Cost bestCost = now;
    do {
        std::vector<int> candidate = deviceOfRole_;
        for (size_t i = 0; i < roles.size(); ++i) candidate[roles[i]] = devices[i];
        const Cost c = costOf(candidate);
        // Fewer leaps wins; among regroupings with none, a clearly shorter one (a role back from
        // a dropout holding the device another role had).
        const bool better = c.valid && (c.leaps < bestCost.leaps ||
                            (c.leaps == 0 && bestCost.leaps == 0 && c.metres < bestCost.metres - kBetterByMetres));
        if (better) {
            best = candidate;
            bestCost = c;
        }
    } while (std::next_permutation(devices.begin(), devices.end()));
    if (best == deviceOfRole_) return;

    std::string moves;
    for (int r : roles)
        if (best[r] != deviceOfRole_[r])
            moves += formatText("%srole %s now holds %s", moves.empty() ? "" : ", ", devices_[r].id.c_str(),
                                devices_[best[r]].id.c_str());
    if (say)
        say(formatText("at %.2f s the runtime gave roles to other devices (%s); each device keeps its id, so the "
                       "calibration's identities still hold",
                       byRole.time, moves.c_str()));
    deviceOfRole_ = best;
}

}  // namespace fa
