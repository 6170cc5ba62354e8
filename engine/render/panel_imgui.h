#pragma once
// The headset panel's ImGui context, made and fed alike whether its frames are drawn
// (scene_panel.h) or only laid out and clicked (app/panel_ui.h's headless panel): one default
// font, the dark style and the panel's pixel size, so that both lay out the same frames and the
// same pointer clicks the same button. Needs <imgui.h>; header-only, as both sides link ImGui.
#include <imgui.h>

#include <cfloat>
#include <optional>

#include <glm/glm.hpp>

namespace fa::render {

// A new context of the panel's own, `width` x `height` pixels; the current one stays current.
inline ImGuiContext* createPanelContext(int width, int height) {
    ImGuiContext* before = ImGui::GetCurrentContext();
    ImGuiContext* ui = ImGui::CreateContext();
    ImGui::SetCurrentContext(ui);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(float(width), float(height));
    ImGui::StyleColorsDark();
    ImGui::SetCurrentContext(before);
    return ui;
}

// One frame's input into the current context. mouse: the pointer in panel pixels, none where
// nothing points at the panel; mouseDown: the pointing controller's trigger; dt: seconds.
inline void feedPanelInput(int width, int height, std::optional<glm::vec2> mouse, bool mouseDown, double dt) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = dt > 0 ? float(dt) : 1.0f / 90.0f;
    // ImGui's "no mouse" is -FLT_MAX; a ray off the panel is such a mouse.
    io.MousePos = mouse ? ImVec2(mouse->x, mouse->y) : ImVec2(-FLT_MAX, -FLT_MAX);
    io.MouseDown[0] = mouse && mouseDown;
}

}  // namespace fa::render
