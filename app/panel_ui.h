#pragma once
// The ImGui frames of the headset's panel (xr_questionnaire.h), drawn or not. The panel's logic
// (its layout, what the pointer hovers, which button the trigger clicks) is ImGui's and needs
// no GPU: ImGui lays out, hit-tests and builds its font atlas on the CPU, and only the drawing
// of the picture needs one. So a headless session (`session --xr --headless`) runs the same
// questionnaire as a drawn one, through HeadlessPanelUi, and a drawn one through DrawnPanelUi,
// which hands the frames to the graphics plugin's ScenePanel. Both use ImGui's default font and
// dark style at the panel's pixel size (panel_layout.h), so the two lay out alike.
#include <optional>

#include <glm/glm.hpp>

struct ImGuiContext;

namespace fa {
namespace render {
class ScenePanel;
}

class PanelUi {
public:
    virtual ~PanelUi() = default;
    // An ImGui frame in the panel's own context (current until endUi). mouse: the pointer in
    // panel pixels, none where nothing points at the panel; mouseDown: the pointing
    // controller's trigger, ImGui's left button. dt: seconds since the last frame.
    virtual void beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt) = 0;
    virtual void endUi() = 0;
};

// The frames go to the plugin's panel, which draws the picture when it changes.
class DrawnPanelUi final : public PanelUi {
public:
    explicit DrawnPanelUi(render::ScenePanel& panel) : panel_(panel) {}
    void beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt) override;
    void endUi() override;

private:
    render::ScenePanel& panel_;
};

// An ImGui context of its own with its font atlas built on the CPU; each frame is laid out and
// ended, and nothing is drawn.
class HeadlessPanelUi final : public PanelUi {
public:
    HeadlessPanelUi(int widthPixels, int heightPixels);
    ~HeadlessPanelUi() override;
    HeadlessPanelUi(const HeadlessPanelUi&) = delete;
    HeadlessPanelUi& operator=(const HeadlessPanelUi&) = delete;
    void beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt) override;
    void endUi() override;

private:
    int width_, height_;
    ImGuiContext* ui_ = nullptr;
    ImGuiContext* previous_ = nullptr;  // current before beginUi
    bool frameOpen_ = false;
};

}  // namespace fa
