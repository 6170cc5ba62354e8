#include "xr_panel_pointer.h"

namespace fa {

PanelPointing PanelPointer::update(const PanelPlacement& panel, const std::array<ControllerAim, 2>& hands,
                                   bool accepting) {
    PanelPointing out;
    if (!accepting) {
        // A trigger held into the panel's turn must be let go first.
        armed_ = {false, false};
        holder_ = -1;
        return out;
    }
    std::array<std::optional<glm::dvec2>, 2> hit;
    for (int h = 0; h < 2; ++h) {
        const ControllerAim& c = hands[h];
        if (!c.tracked) {
            armed_[h] = false;  // its trigger is unknown while it is lost
            continue;
        }
        if (!c.trigger) armed_[h] = true;
        hit[h] = rayHitPanel(panel, c.aim.position, forwardOf(c.aim));
        const Vec3 end = hit[h] ? panelPoint(panel, *hit[h]) : c.aim.position + kMissedRayMetres * forwardOf(c.aim);
        out.rays.push_back({c.aim.position, end, hit[h] ? glm::vec3(0.9f, 0.9f, 0.95f) : glm::vec3(0.45f, 0.45f, 0.5f)});
    }
    // A press stays with its controller until let go (off the panel too: ImGui then sees the
    // button released elsewhere, which clicks nothing).
    if (holder_ >= 0 && !(hands[holder_].tracked && hands[holder_].trigger)) holder_ = -1;
    int pointing = holder_;
    if (pointing < 0) pointing = hit[1] ? 1 : hit[0] ? 0 : -1;
    if (pointing < 0) return out;
    out.mouse = hit[pointing];
    out.mouseDown = hands[pointing].trigger && armed_[pointing];
    if (out.mouseDown) holder_ = pointing;
    return out;
}

PanelPointing PanelPointer::hover(const PanelPlacement& panel, const std::array<ControllerAim, 2>& hands) {
    update(panel, hands, false);  // the trigger is not the panel's now
    PanelPointing out;
    for (int h : {1, 0}) {
        const ControllerAim& c = hands[h];
        if (!c.tracked) continue;
        const std::optional<glm::dvec2> hit = rayHitPanel(panel, c.aim.position, forwardOf(c.aim));
        if (!hit) continue;
        out.rays.push_back({c.aim.position, panelPoint(panel, *hit), glm::vec3(0.9f, 0.9f, 0.95f)});
        if (!out.mouse) out.mouse = hit;
    }
    return out;
}

}  // namespace fa
