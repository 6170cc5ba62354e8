#pragma once
// The headset's in-scene panel (issue 7: instructions in large text beside the mirror, the
// embodiment questionnaire answered by pointing a controller), as plain geometry that both
// sides of the OpenXR boundary use: the session draws the panel and its buttons where this
// says, and the simulator runtime's simulated user aims its controller at the same buttons.
// No ImGui and no Vulkan here: only where things are.
//
// Panel pixels: x right and y down from the panel's top-left corner, as ImGui's window
// coordinates are (one ImGui pixel is one texel of the panel's picture).
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "pose.h"

namespace fa {

// The panel's picture, in pixels, and its size in the room, in metres (1 mm a pixel: the
// desktop panel's text at 13 px is then about 13 mm high, readable at the 1.6 m it stands).
constexpr int kPanelPixelsWide = 640, kPanelPixelsHigh = 720;
constexpr double kPanelWidthMetres = 0.64, kPanelHeightMetres = 0.72;

// Where it stands, relative to the user facing the mirror (stage_scene.h puts the mirror,
// 1.2 m wide, 1.5 m ahead): kPanelAheadMetres ahead and kPanelLeftMetres to the left of the
// facing pose's floor point, its centre kPanelCentreHeightMetres above the floor, turned to
// face that point. So it stands just left of the mirror's glass, never in front of it.
constexpr double kPanelAheadMetres = 1.3, kPanelLeftMetres = 0.92, kPanelCentreHeightMetres = 1.35;

struct PanelPlacement {
    Vec3 centre{0.0};        // stage space, the middle of the panel
    Vec3 right{1, 0, 0};     // unit: the panel's +x (pixels to the right)
    Vec3 up{0, 1, 0};        // unit: up the panel (pixels' -y)
    Vec3 normal{0, 0, 1};    // unit: out of the panel's face, toward the user
    double width = kPanelWidthMetres, height = kPanelHeightMetres;  // metres
};

// The panel for a user standing at `facing` (the HMD's pose the mirror is placed from: its
// forward made horizontal is where they face; straight up or down, -Z).
PanelPlacement panelBesideMirror(const Pose& facing);

// The stage-space point of a panel pixel (fractions allowed; outside the panel too).
Vec3 panelPoint(const PanelPlacement& panel, const glm::dvec2& pixel);

// Where a ray from `origin` along `direction` (any length but zero) meets the panel's face, in
// panel pixels. Nothing when it misses the rectangle, runs parallel to the panel's plane (to
// within a thousandth), meets the plane behind the origin, or comes at the back of the panel.
std::optional<glm::dvec2> rayHitPanel(const PanelPlacement& panel, const Vec3& origin, const Vec3& direction);

// A rectangle in panel pixels.
struct PanelRect {
    double x = 0, y = 0, width = 0, height = 0;
    glm::dvec2 centre() const { return {x + width / 2, y + height / 2}; }
    bool contains(const glm::dvec2& p) const { return p.x >= x && p.x < x + width && p.y >= y && p.y < y + height; }
};

// The questionnaire's layout: a header, then one row per item (its statement, then its seven
// answers side by side, 1 on the left), then "done" under the last row.
// The seed paper's eleven items (app/questionnaire.h's kQuestionCount, which checks that the
// two agree: the engine cannot see the app's header).
constexpr int kPanelQuestionCount = 11;
constexpr double kQuestionnaireHeaderPixels = 60, kQuestionnaireRowPixels = 54;
// The statement's line at the row's top; the answers under it.
PanelRect questionnaireItemText(int item);
// Item 0..10's answer 1..7. Throws std::out_of_range outside those.
PanelRect questionnaireAnswer(int item, int value);
PanelRect questionnaireDone();

// The avatar chooser, while step 1 waits for its press (`session --xr` without --avatar): the
// ten presets (procedural_avatar.h's presetNames, in that order) in two columns of five under
// a header, the step's instruction under them. An entry is chosen by pointing at it for
// kChooserDwellSeconds, without the trigger: the trigger is step 1's (session-flow.md).
constexpr int kChooserEntryCount = 10;
constexpr double kChooserDwellSeconds = 1.0;
constexpr double kChooserHeaderPixels = 190;
// Entry 0..9 (0-4 down the left column, 5-9 down the right). Throws std::out_of_range outside.
PanelRect chooserEntry(int entry);

// The walk-in's top-view screen on the panel (the paper's Fig. 9, in the headset): a square
// under step 4's instruction showing the room from above, the avatar waiting at the walk-in
// spot and the user's devices, so that the user sees whether they stand in front of it or
// behind. kWalkinTopViewMetres across, centred on the spot, the way the avatar faces (toward
// the mirror) up the panel and its right to the panel's right.
constexpr double kWalkinTopViewMetres = 2.0;
PanelRect walkinTopView();
// What the top view shows, in stage space: the spot and the way the avatar faces, its bones
// (parent joint to joint), where each of its body parts is (BodyPart's order: head, hands,
// root, feet: where the user's devices belong), and each device of the user now (none: not
// seen, or lost).
struct WalkinTopViewScene {
    Vec3 centre{0.0}, forward{0, 0, -1};
    std::vector<std::pair<Vec3, Vec3>> bones;
    std::array<Vec3, 6> avatarParts{};
    std::array<std::optional<Vec3>, 6> devices;
};
// The panel pixel of stage point `p` in walkinTopView() for a view centred on `centre` with
// `forward` (horizontal, any length but zero) up. Height is dropped.
glm::dvec2 walkinTopViewPixel(const Vec3& centre, const Vec3& forward, const Vec3& p);

// The grip pose with its position at `grip` whose aim pose (the grip composed with
// `aimInGrip`, the runtime's aim offset) points its -Z straight at `target`. For a simulated
// user pointing at a button. `target` must be further from `grip` than the aim offset.
Pose gripAimingAt(const Vec3& grip, const Vec3& target, const Pose& aimInGrip);

}  // namespace fa
