#include "tracker_identification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "error.h"
#include "text.h"

namespace fa {
namespace {

// The T-pose's devices by kind: one HMD, two controllers and three trackers, or an InputError.
struct DevicesByKind {
    const DeviceInTPose* hmd = nullptr;
    std::vector<const DeviceInTPose*> controllers, trackers;
};

DevicesByKind byKind(std::span<const DeviceInTPose> devices) {
    DevicesByKind out;
    const DeviceInTPose*& hmd = out.hmd;
    std::vector<const DeviceInTPose*>& controllers = out.controllers;
    std::vector<const DeviceInTPose*>& trackers = out.trackers;
    for (const DeviceInTPose& d : devices) {
        if (!isFinite(d.pose.position))
            throw InputError("T-pose: a device position is not finite");
        switch (d.kind) {
            case DeviceKind::Hmd:
                if (hmd) throw InputError("T-pose: more than one hmd");
                hmd = &d;
                break;
            case DeviceKind::Controller: controllers.push_back(&d); break;
            case DeviceKind::Tracker: trackers.push_back(&d); break;
        }
    }
    if (!hmd || controllers.size() != 2 || trackers.size() != 3)
        throw InputError("T-pose: needs 1 hmd, 2 controllers and 3 trackers, got " +
                         std::to_string(hmd ? 1 : 0) + ", " + std::to_string(controllers.size()) +
                         " and " + std::to_string(trackers.size()));
    return out;
}

// Lines 3-5: the normal points where the HMD looks. Only its horizontal part counts:
// "right" must be horizontal whatever the plane's tilt.
UserFrame userFrame(const Plane& plane, const Pose& hmd) {
    const Vec3 up(0, 1, 0);
    const Vec3 hmdForward = forwardOf(hmd);
    Vec3 normal = plane.normal;
    if (glm::dot(normal, hmdForward) < 0) normal = -normal;
    Vec3 forward = normal - glm::dot(normal, up) * up;
    const double horizontal = glm::length(forward);
    Vec3 hmdForwardFlat = hmdForward - glm::dot(hmdForward, up) * up;
    // The paper's authors refuse |cos| < 0.5 between head and body ("head not aligned").
    if (horizontal < 0.5 || glm::length(hmdForwardFlat) < 1e-6 ||
        glm::dot(forward / horizontal, glm::normalize(hmdForwardFlat)) < 0.5)
        throw InputError("T-pose: the head does not face the same way as the body; stand in a "
                         "T-pose looking straight at the mirror");
    forward /= horizontal;
    const Vec3 right = glm::cross(forward, up);  // right-handed: forward x up = right
    return {hmd.position, forward, right, up};
}

}  // namespace

TrackerIdentification identifyTrackers(std::span<const DeviceInTPose> devices) {
    const DevicesByKind kinds = byKind(devices);
    const DeviceInTPose* hmd = kinds.hmd;
    const std::vector<const DeviceInTPose*>& controllers = kinds.controllers;
    const std::vector<const DeviceInTPose*>& trackers = kinds.trackers;

    // The hands before the plane: with the hands together the devices hardly spread sideways,
    // the fitted plane turns edge-on to the body, and the fault would read as the head facing
    // away. A T-pose's controllers are an arm span apart, over 0.9 m even for a child.
    Vec3 handsApart = controllers[1]->pose.position - controllers[0]->pose.position;
    handsApart.y = 0;
    if (glm::length(handsApart) < 0.5)
        throw InputError("T-pose: the controllers are only " + centimetres(glm::length(handsApart)) +
                         " apart; hold both arms straight out to the sides");

    // Line 2: the plane of the body.
    std::vector<Vec3> positions;
    for (const DeviceInTPose& d : devices) positions.push_back(d.pose.position);
    TrackerIdentification out;
    out.plane = fitPlane(positions);

    out.frame = userFrame(out.plane, hmd->pose);
    const Vec3 right = out.frame.right;
    auto sideways = [&](const DeviceInTPose* d) { return glm::dot(d->pose.position - hmd->pose.position, right); };

    // Lines 17-18: the hands, compared with each other.
    const DeviceInTPose* leftHand = controllers[0];
    const DeviceInTPose* rightHand = controllers[1];
    if (sideways(leftHand) > sideways(rightHand)) std::swap(leftHand, rightHand);
    const double handSpread = sideways(rightHand) - sideways(leftHand);
    // A T-pose puts the hands an arm span apart: at least 0.9 m even for a 1.2 m child,
    // whose span is about its height.
    if (handSpread < 0.5)
        throw InputError("T-pose: the controllers are only " + centimetres(handSpread) +
                         " apart sideways; hold both arms straight out to the sides");

    // Lines 19-26: root highest, feet the two lowest, feet left and right of each other.
    std::vector<const DeviceInTPose*> byHeight = trackers;
    std::sort(byHeight.begin(), byHeight.end(),
              [](auto* a, auto* b) { return a->pose.position.y < b->pose.position.y; });
    const DeviceInTPose* root = byHeight[2];
    const DeviceInTPose* leftFoot = byHeight[0];
    const DeviceInTPose* rightFoot = byHeight[1];
    const double rootAboveFeet = root->pose.position.y - byHeight[1]->pose.position.y;
    // The waist is at least 0.4 m above the feet on a 1.2 m child.
    if (rootAboveFeet < 0.25)
        throw InputError("T-pose: no tracker is clearly above the others (the highest is " +
                         centimetres(rootAboveFeet) +
                         " above the next); the root tracker belongs on the lower back");
    if (sideways(leftFoot) > sideways(rightFoot)) std::swap(leftFoot, rightFoot);
    const double feetSpread = sideways(rightFoot) - sideways(leftFoot);
    if (feetSpread < 0.02)
        throw InputError("T-pose: the foot trackers are only " + centimetres(feetSpread) +
                         " apart sideways; stand with the feet a little apart");

    out.device[index(BodyPart::Head)] = hmd->device;
    out.device[index(BodyPart::LeftHand)] = leftHand->device;
    out.device[index(BodyPart::RightHand)] = rightHand->device;
    out.device[index(BodyPart::Root)] = root->device;
    out.device[index(BodyPart::LeftFoot)] = leftFoot->device;
    out.device[index(BodyPart::RightFoot)] = rightFoot->device;
    return out;
}

}  // namespace fa
