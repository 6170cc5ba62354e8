#pragma once
// What the desktop window's guide panel shows (ImGui, large text), and the role labels drawn
// over the devices' images. The panel knows nothing of the flow: the session fills a
// GuideState each frame.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "backdrop.h"
#include "desktop_adjustment_panel.h"
#include "profile.h"

namespace fa {

struct GuideProgress {
    std::string label;    // "left shoulder"
    double fraction = 0;  // 0..1
    std::string missing;  // what the user still has to do, empty when done
};

struct GuideMeasurement {
    std::string name;          // "right arm"
    double user = 0, avatar = 0;  // metres: the fitted chain and the avatar's own (uniformly scaled)
};

struct GuideState {
    std::string title;        // "Step 2 of 4: arm circles"
    std::string prompt;       // the session's prompt, which the simulated user follows
    std::string instruction;  // what to do, in a sentence or two
    std::string paused;       // why the session is paused (a device missing), empty when not
    std::string status;       // the flow's own words
    std::vector<GuideProgress> progress;
    std::vector<std::string> roles;  // "left hand: controller 'LHR-1D'", after step 1
    std::vector<GuideMeasurement> measurements;  // after step 3
    std::vector<std::string> log;    // the flow's latest messages
    std::string exercise;            // the embodiment exercise now ("touch prompts"), empty before
    std::string touchPrompt;         // the embodiment exercises' current prompt
    int touchesDone = 0;
    struct Basketball {
        int score = 0, misses = 0;
        bool leftBall = true;        // the ball now is the left hand's (red), else the right's (blue)
        bool playing = false;        // the game is on (else its final score)
    };
    std::optional<Basketball> basketball;  // from the game on
    double sessionSeconds = 0;       // the simulated user's clock
    std::vector<std::string> redoable;  // once calibrated: the steps that can be redone ("2a")
    std::optional<FineAdjustmentView> adjustment;  // once calibrated: the fine adjustment's sliders
};

// What the mouse chose in the panel this frame.
struct GuideInput {
    std::optional<std::string> redo;  // a step to redo, as --redo names it
    FineAdjustmentInput adjustment;   // a slider moved, Reset or Save
};

struct ChooserInput {
    std::optional<std::string> choose;  // a preset's name or the path typed
    bool start = false;                 // Start pressed
    bool touched = false;               // anything clicked or typed: the countdown stops
};

struct DeviceLabel {
    glm::vec2 pixel{0.0f};  // window pixels
    BodyPart role = BodyPart::Head;
};

// Both inside an ImGui frame (WindowTarget::beginUi). panelWidth: pixels on the window's left.
// With `backdrop` (the desktop window's), neither draws its background: the frame clears
// sidePanelBackdrop first (no view lies under the panel, so the colour ImGui would blend is the
// same at every pixel); the headset's panel, drawn into a texture of its own, draws its own.
GuideInput drawGuidePanel(const GuideState& state, float panelWidth, float windowHeight, bool backdrop = true);
// Before step 1, in the panel's place: the presets, a file's path (typed into `path`, a
// buffer of `pathSize`), Start, and the seconds left before it starts by itself (none once
// someone has touched it). `chosen`, `building` and `error` as AvatarChoice says them: while an
// avatar is building, the panel says so and nothing in it can be pressed.
ChooserInput drawAvatarChooser(const std::string& chosen, const std::string& building,
                               const std::vector<std::string>& presets,
                               const std::string& error, std::optional<double> secondsLeft, char* path,
                               size_t pathSize, float panelWidth, float windowHeight);
// How opaque the side panels' background is: the scene's background shows through a little.
constexpr float kSidePanelAlpha = 0.82f;
// The side panel's background for WindowTarget::drawFrame: 82 % of ImGui's window colour over
// the window's background, in linear light as the sRGB attachment blends, from the colours as
// ImGui packs them into bytes; inside an ImGui frame (it reads the style).
render::Backdrop sidePanelBackdrop(float panelWidth, float windowHeight);
void drawDeviceLabels(const std::vector<DeviceLabel>& labels);

}  // namespace fa
