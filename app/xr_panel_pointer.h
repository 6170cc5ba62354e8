#pragma once
// Pointing at the headset's panel with a controller (issue 7): each controller's aim ray, where
// it meets the panel (panel_layout.h) as the panel's mouse, and its trigger as the mouse's
// button. The panel takes the trigger only while no calibration step runs (session-flow.md:
// the menus never take it then, so every press during calibration belongs to the flow), and a
// trigger already held when it starts taking it counts only once let go. Either controller
// will do; where both point at the panel, the right one leads, and a press stays with the
// controller that began it until it is let go.
#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "panel_layout.h"
#include "pose.h"
#include "scene.h"

namespace fa {

struct ControllerAim {
    bool tracked = false;
    Pose aim;              // stage space: the ray leaves its origin along its -Z
    bool trigger = false;
};

struct PanelPointing {
    std::optional<glm::dvec2> mouse;  // panel pixels; none where no ray meets the panel
    bool mouseDown = false;
    std::vector<render::PointerRay> rays;  // to draw: each tracked controller's, while the panel takes input
};

class PanelPointer {
public:
    // hands: [0] left, [1] right. accepting: the panel takes the trigger now.
    PanelPointing update(const PanelPlacement& panel, const std::array<ControllerAim, 2>& hands, bool accepting);
    // Pointing without the trigger (the avatar chooser, while step 1's press is the flow's):
    // the mouse where a ray meets the panel (the right one leading), never down; rays only for
    // the controllers that meet it, so a user not pointing sees none. The trigger is taken as
    // not taking input: one held into a later turn counts only once let go.
    PanelPointing hover(const PanelPlacement& panel, const std::array<ControllerAim, 2>& hands);

private:
    std::array<bool, 2> armed_{};  // the trigger was seen up while the panel took input
    int holder_ = -1;              // the controller whose press is held, -1 for none
};

// How far a ray that misses the panel is drawn, metres.
constexpr double kMissedRayMetres = 1.5;

}  // namespace fa
