#include "panel_ui.h"

#include <imgui.h>

#include "panel_imgui.h"
#include "scene_panel.h"

namespace fa {

void DrawnPanelUi::beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt) {
    panel_.beginUi(mouse, mouseDown, dt);
}

void DrawnPanelUi::endUi() { panel_.endUi(); }

HeadlessPanelUi::HeadlessPanelUi(int widthPixels, int heightPixels)
    : width_(widthPixels), height_(heightPixels), ui_(render::createPanelContext(widthPixels, heightPixels)) {
    ImGuiContext* before = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(ui_);
    // The atlas ScenePanel uploads (ImGui_ImplVulkan_CreateFontsTexture builds it this way):
    // built here, so that text measures alike, and never uploaded.
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::SetCurrentContext(before);
}

HeadlessPanelUi::~HeadlessPanelUi() {
    ImGuiContext* before = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(ui_);
    if (frameOpen_) ImGui::EndFrame();
    ImGui::DestroyContext(ui_);
    ImGui::SetCurrentContext(before == ui_ ? nullptr : before);
}

void HeadlessPanelUi::beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt) {
    previous_ = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(ui_);
    render::feedPanelInput(width_, height_, mouse, mouseDown, dt);
    ImGui::NewFrame();
    frameOpen_ = true;
}

void HeadlessPanelUi::endUi() {
    // Render, not only EndFrame: the draw lists are built as a drawn frame builds them.
    ImGui::Render();
    frameOpen_ = false;
    ImGui::SetCurrentContext(previous_);
}

}  // namespace fa
