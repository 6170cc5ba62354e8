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

// Step 2's drawing (scene.h, Fig. 5). A captured point is a small octahedron: about 2 pixels
// across at the mirror's distance in a 540-pixel picture, 24 vertices, so a few hundred points
// stay cheap.
constexpr double kCapturedDotRadius = 0.012;  // metres, centre to tip
void appendCapturedDot(std::vector<SceneVertex>& out, const Vec3& at, const glm::vec3& colour);
// A fitted sphere's centre: a cross of three bars along the stage's axes, half this across.
constexpr double kSphereCentreHalfSpan = 0.05;  // metres
void appendSphereCentre(std::vector<SceneVertex>& out, const FittedSphere& sphere);
// The shell: latitude-longitude triangles facing out, smooth normals, alpha kSphereShellAlpha
// (drawn blended by Pass::Translucent).
void appendSphereShell(std::vector<SceneVertex>& out, const FittedSphere& sphere);

}  // namespace fa::render
