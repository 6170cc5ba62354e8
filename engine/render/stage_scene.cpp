#include "stage_scene.h"

#include <cmath>
#include <numbers>

namespace fa::render {
namespace {

constexpr double kMirrorDistance = 1.5;  // metres ahead of where the user faces it

Vec3 horizontalForward(const Pose& p) {
    const Vec3 f = forwardOf(p);
    const Vec3 h(f.x, 0.0, f.z);
    return glm::length(h) < 1e-9 ? Vec3(0, 0, -1) : glm::normalize(h);
}

}  // namespace

const char* viewName(View view) {
    switch (view) {
    case View::Mirror: return "mirror";
    case View::FirstPerson: return "first-person";
    case View::Top: return "top";
    }
    return "?";
}

Shot stageShot(const PerBodyPart<Pose>& devices, const Pose& facing, std::vector<glm::mat4> palette, View view,
               double aspect) {
    Shot shot;
    RenderScene& s = shot.scene;
    const Vec3 forward = horizontalForward(facing);
    s.mirror = mirrorInFront(facing, kMirrorDistance);
    // The user stands a little behind the room's middle, the mirror ahead of them.
    s.room.forward = forward;
    s.room.centre = Vec3(facing.position.x, 0, facing.position.z) + 0.5 * forward;
    s.palette = std::move(palette);
    for (int part = 0; part < kBodyPartCount; ++part) s.devices.push_back({static_cast<BodyPart>(part), devices[part]});

    const Pose& hmd = devices[index(BodyPart::Head)];
    switch (view) {
    case View::Mirror: {
        // Toward the glass where the reflected body's middle appears: a point at height y is
        // seen on the glass halfway between it and the eyes, so the body (0 to eye height)
        // appears between half and all of the eye height; aim at three quarters.
        const Mirror& m = *s.mirror;
        const Vec3 onGlass(m.centre.x, 0.75 * hmd.position.y, m.centre.z);
        shot.camera = lookAtCamera(hmd.position, onGlass, 50.0 * std::numbers::pi / 180.0, aspect);
        s.hideHmd = true;  // the eyes are inside it
        break;
    }
    case View::FirstPerson:
        shot.camera = poseCamera(hmd, 75.0 * std::numbers::pi / 180.0, aspect);
        s.hideHmd = true;
        break;
    case View::Top: {
        const Vec3 root = devices[index(BodyPart::Root)].position;
        shot.camera = topCamera(root, forward, 1.4, aspect);
        s.devicesOnTop = true;
        break;
    }
    }
    return shot;
}

void addEyesExtras(const RenderScene& eyes, View view, RenderScene& out) {
    out.spheres.insert(out.spheres.end(), eyes.spheres.begin(), eyes.spheres.end());
    out.rings.insert(out.rings.end(), eyes.rings.begin(), eyes.rings.end());
    if (view == View::Top) return;
    out.panel = eyes.panel;
    out.pointers.insert(out.pointers.end(), eyes.pointers.begin(), eyes.pointers.end());
}

}  // namespace fa::render
