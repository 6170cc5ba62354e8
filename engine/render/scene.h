#pragma once
// What one picture shows, as data: the room, the mirror, the avatar's joint palette, the
// devices at their poses and step 2's captured points and fitted spheres. The renderer draws
// it; stage_scene.h builds it from a recorded moment.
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

// Step 2 as the paper's Fig. 5 shows it (§3.2): the limb end's positions captured during an
// exercise, drawn as small dots, and the sphere fitted through them, drawn translucent with its
// centre marked by a cross. The app fills these from its captures (calibration's
// SphereCapture) as points arrive; the renderer draws what it is given and fits nothing.
struct CapturedPoints {
    std::vector<Vec3> points;     // stage space
    glm::vec3 colour{1.0f};       // linear RGB
    // The HMD's own points (head rotations): they surround the eyes, so where the camera is
    // inside the headset (hideHmd) they are drawn only in the mirror, as the HMD is.
    bool withHeadset = false;
};

struct FittedSphere {
    Vec3 centre{0.0};             // stage space
    double radius = 0;            // metres, > 0
    glm::vec3 colour{1.0f};       // linear RGB; the shell is this at kSphereShellAlpha
    bool withHeadset = false;     // the neck's sphere: as CapturedPoints::withHeadset
};

// How opaque a fitted sphere's shell is: enough to read as a sphere, little enough to show
// the points and the centre inside it.
constexpr float kSphereShellAlpha = 0.3f;

// The embodiment exercises' props (§4.2.2, the basketball game): an opaque ball and a
// horizontal ring (the basket's rim), drawn with the room, so the mirror and the top view show
// them as they show the room. The app says where; the renderer draws what it is given.
struct ColouredSphere {
    Vec3 centre{0.0};             // stage space
    double radius = 0;            // metres, > 0
    glm::vec3 colour{1.0f};       // linear RGB
};

struct Ring {
    Vec3 centre{0.0};             // stage space, the ring's middle; it lies horizontal
    double radius = 0;            // metres, the centre to the middle of the tube, > 0
    double tube = 0.012;          // metres, the tube's radius, > 0 and under `radius`
    glm::vec3 colour{1.0f};       // linear RGB
};

// The headset's in-scene panel (panel_layout.h: instructions in large text, the
// questionnaire) and the controllers' pointing rays. Only a picture drawn with a ScenePanel's
// extras (scene_panel.h: the headset's eyes, the spectator window's mirror view) shows them,
// the panel also in the mirror; without them the renderer leaves them out.
struct PanelQuad {
    Vec3 centre{0.0};             // stage space
    Vec3 right{1, 0, 0}, up{0, 1, 0};  // unit: the picture's +x and its -y
    double width = 0, height = 0;  // metres
};

struct PointerRay {
    Vec3 from{0.0}, to{0.0};      // stage space: the aim pose's origin, where it meets the panel
    glm::vec3 colour{1.0f};       // linear RGB
};

struct RenderScene {
    Room room;
    std::optional<Mirror> mirror;
    // Per avatar joint, rest model space to stage space (skinning.h's palette); empty draws no
    // avatar. Must match the joint count of the avatar the renderer was given.
    std::vector<glm::mat4> palette;
    std::vector<DeviceModel> devices;
    bool devicesOnTop = false;  // the top view: devices drawn over everything, as markers
    // First person: the camera is inside the HMD, at the eyes. The HMD is not drawn, nor, in
    // the direct view, the avatar's triangles for the third person only (first_person.h).
    bool hideHmd = false;
    std::vector<CapturedPoints> capturedPoints;  // step 2's point clouds, empty for none
    std::vector<FittedSphere> fittedSpheres;
    std::vector<ColouredSphere> spheres;  // the exercises' props, empty for none
    std::vector<Ring> rings;
    std::optional<PanelQuad> panel;      // none: no panel
    std::vector<PointerRay> pointers;
};

// The colour of each role's device model, linear RGB: head yellow, left hand red, right hand
// green (port and starboard), root purple, left foot orange, right foot blue.
glm::vec3 roleColour(BodyPart role);

}  // namespace fa::render
