#pragma once
// The desktop window's panels (the guide panel, the avatar chooser, the questionnaire) are ImGui
// windows fixed in place: set where they stand and how large each frame, so a resize of the
// window moves them with it, and not movable, resizable or collapsible by the user, who reads
// them rather than arranges them.
#include <imgui.h>

namespace fa {

// Begins the panel `name` at `position`, `size` pixels, its background `backgroundAlpha`
// opaque (the scene shows through a little), its first text at `fontScale`. The caller ends it
// with ImGui::End(). With `backdrop`, ImGui draws no background: the frame clears it beforehand
// (the side panels' sidePanelBackdrop, desktop_panel.h).
inline void beginFixedPanel(const char* name, ImVec2 position, ImVec2 size, float backgroundAlpha, float fontScale,
                            bool backdrop = false) {
    ImGui::SetNextWindowPos(position, ImGuiCond_Always);
    ImGui::SetNextWindowSize(size, ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(backgroundAlpha);
    ImGui::Begin(name, nullptr,
                 ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar | (backdrop ? ImGuiWindowFlags_NoBackground : 0));
    if (backdrop) {
        // NoBackground drops the border too: drawn as ImGui draws it, outside the clip rectangle
        // of the window's contents.
        const ImGuiStyle& style = ImGui::GetStyle();
        const ImVec2 end(position.x + size.x, position.y + size.y);
        ImGui::PushClipRect(position, end, false);
        if (style.WindowBorderSize > 0)
            ImGui::GetWindowDrawList()->AddRect(position, end, ImGui::GetColorU32(ImGuiCol_Border), style.WindowRounding,
                                                0, style.WindowBorderSize);
        ImGui::PopClipRect();
    }
    ImGui::SetWindowFontScale(fontScale);
}

}  // namespace fa
