#pragma once
// The desktop window's panels (the guide panel, the avatar chooser, the questionnaire) are ImGui
// windows fixed in place: set where they stand and how large each frame, so a resize of the
// window moves them with it, and not movable, resizable or collapsible by the user, who reads
// them rather than arranges them.
#include <imgui.h>

namespace fa {

// Begins the panel `name` at `position`, `size` pixels, its background `backgroundAlpha`
// opaque (the scene shows through a little), its first text at `fontScale`. The caller ends it
// with ImGui::End().
inline void beginFixedPanel(const char* name, ImVec2 position, ImVec2 size, float backgroundAlpha, float fontScale) {
    ImGui::SetNextWindowPos(position, ImGuiCond_Always);
    ImGui::SetNextWindowSize(size, ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(backgroundAlpha);
    ImGui::Begin(name, nullptr,
                 ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar);
    ImGui::SetWindowFontScale(fontScale);
}

}  // namespace fa
