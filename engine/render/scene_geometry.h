#pragma once
// The scene's rigid geometry as triangles in stage space, built on the CPU each picture (a few
// hundred vertices): the room, the mirror's frame and the device models. Triangles wind
// counter-clockwise seen from outside (glTF's convention, as the avatars).
#include <vector>

#include <glm/glm.hpp>

#include "scene.h"

namespace fa::render {

struct SceneVertex {
    glm::vec3 position;  // stage space
    glm::vec3 normal;
    glm::vec4 colour;    // linear RGB; alpha 0 marks the floor, which the shader draws with its grid
};

// A box at a pose: centre and half extents in the pose's frame.
void appendBox(std::vector<SceneVertex>& out, const Pose& pose, const Vec3& centre, const Vec3& halfExtent,
               const glm::vec3& colour);
void appendRoom(std::vector<SceneVertex>& out, const Room& room);
// The frame and the back of the mirror, all behind the glass's plane.
void appendMirrorBody(std::vector<SceneVertex>& out, const Mirror& mirror);
// The glass itself: two triangles, facing the user.
std::vector<SceneVertex> mirrorGlass(const Mirror& mirror);
// A device's model (size and shape by role) in its colour.
void appendDevice(std::vector<SceneVertex>& out, const DeviceModel& device);

}  // namespace fa::render
