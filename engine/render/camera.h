#pragma once
// Cameras and the mirror's geometry, as plain mathematics (no Vulkan), so tests can project
// the scene's own points with exactly the camera that drew the picture.
//
// Stage space: metres, +Y up. View space is OpenXR's (-Z where the camera looks, +X its
// right). The projection maps to Vulkan's clip space: depth 0 to 1 and +Y DOWN the picture,
// which is why the projections below flip Y; a flip that also turns the triangles' winding
// around, which pipelines.cpp accounts for.
#include <glm/glm.hpp>

#include "pose.h"

namespace fa::render {

struct Camera {
    glm::dmat4 view{1.0};        // stage space to view space
    glm::dmat4 projection{1.0};  // view space to Vulkan clip space
    Vec3 eye{0.0};               // stage space
    bool orthographic = false;

    glm::dmat4 viewProjection() const { return projection * view; }
};

// A camera at a device's pose looking where it looks (the HMD: the first-person view).
Camera poseCamera(const Pose& pose, double verticalFovRadians, double aspect);
// From eye toward target, +Y up.
Camera lookAtCamera(const Vec3& eye, const Vec3& target, double verticalFovRadians, double aspect);
// A camera at a pose with an asymmetric field of view, as OpenXR gives each eye (XrFovf):
// the tangents of the four half-angles, left and down negative.
Camera frustumCamera(const Pose& pose, double tanLeft, double tanRight, double tanUp, double tanDown);
// Orthographic, straight down from above onto centre's floor point; screenUp is the stage
// direction that points up the picture (horizontal); halfHeight metres from the centre to the
// top edge.
Camera topCamera(const Vec3& centre, const Vec3& screenUp, double halfHeight, double aspect);

// Where a stage-space point lands in a width x height picture: x right and y down from the
// top-left corner, in pixels; z is the depth (0 near, 1 far). w <= 0 (behind the camera)
// gives a z outside 0..1.
glm::dvec3 projectToPixel(const Camera& camera, const Vec3& stagePoint, int width, int height);

// A flat rectangular mirror standing on the floor, facing the user.
struct Mirror {
    Vec3 centre{0.0};          // stage space, the middle of the glass
    Vec3 normal{0, 0, 1};      // horizontal, out of the glass toward the user
    double width = 1.2;        // metres
    double height = 2.0;

    // The user's right as they face the glass (the normal points at them).
    Vec3 right() const { return glm::normalize(glm::cross(-normal, Vec3(0, 1, 0))); }
};

// The mirror placed `distance` metres in front of a user standing at `facing` (the HMD's
// pose: its forward, made horizontal, is where they face), its bottom edge `bottom` above the
// floor.
Mirror mirrorInFront(const Pose& facing, double distance = 1.5, double width = 1.2, double height = 2.0,
                     double bottom = 0.05);

// The reflection about the mirror's plane: p - 2 ((p - c) . n) n. Its determinant is -1, so a
// scene drawn through it has its front faces wound the other way.
glm::dmat4 reflectionAbout(const Mirror& mirror);
// The plane as (n, -n.c): positive on the user's side, where the reflected scene is kept.
glm::dvec4 mirrorPlane(const Mirror& mirror);
// The reflected camera: the scene is reflected, then seen from the same eye.
Camera reflectedCamera(const Camera& camera, const Mirror& mirror);

}  // namespace fa::render
