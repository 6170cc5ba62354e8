#pragma once
// What one picture shows, as data: the room, the mirror, the avatar's joint palette and the
// devices at their poses. The renderer draws it; stage_scene.h builds it from a recorded
// moment.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "camera.h"
#include "profile.h"

namespace fa::render {

// A rectangular room with a floor grid and four walls facing in, its axes along the user's
// facing so the walls stand square to the mirror.
struct Room {
    Vec3 centre{0.0};            // stage space, on the floor
    Vec3 forward{0, 0, -1};      // horizontal: the depth axis
    double width = 7.0, depth = 7.0, height = 2.8;  // metres
};

struct DeviceModel {
    BodyPart role = BodyPart::Head;  // sets its colour and shape
    Pose pose;                       // stage space (the HMD's view centre, a controller's grip)
};

struct RenderScene {
    Room room;
    std::optional<Mirror> mirror;
    // Per avatar joint, rest model space to stage space (skinning.h's palette); empty draws no
    // avatar. Must match the joint count of the avatar the renderer was given.
    std::vector<glm::mat4> palette;
    std::vector<DeviceModel> devices;
    bool devicesOnTop = false;  // the top view: devices drawn over everything, as markers
    bool hideHmd = false;       // first person: the camera is inside it
};

// The colour of each role's device model, linear RGB: head yellow, left hand red, right hand
// green (port and starboard), root purple, left foot orange, right foot blue.
glm::vec3 roleColour(BodyPart role);

}  // namespace fa::render
