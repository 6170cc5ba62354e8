// The headset avatar chooser's ImGui drawing (xr_chooser.h); its logic is in xr_chooser.cpp,
// which the tests use without ImGui.
#include <imgui.h>

#include "panel_layout.h"
#include "xr_chooser.h"

namespace fa {

void HeadsetAvatarChooser::draw(const std::string& stepTitle, const std::string& stepInstruction,
                                const std::string& status, const std::string& paused) const {
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                   ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoSavedSettings;
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(float(kPanelPixelsWide), float(kPanelPixelsHigh)), ImGuiCond_Always);
    ImGui::Begin("avatar chooser", nullptr, fixed);
    ImGui::SetWindowFontScale(1.6f);
    ImGui::SetCursorPos(ImVec2(12, 10));
    ImGui::Text("Choose your avatar");
    ImGui::SetWindowFontScale(1.15f);
    ImGui::SetCursorPos(ImVec2(12, 48));
    ImGui::PushTextWrapPos(float(kPanelPixelsWide) - 12);
    ImGui::TextWrapped("Point a controller at an avatar and hold it there for a second. It stands beside you in the "
                       "mirror. The trigger starts step 1 with the avatar chosen.");
    ImGui::PopTextWrapPos();
    ImGui::SetCursorPos(ImVec2(12, 140));
    if (!building_.empty())
        ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.3f, 1), "building %s...", building_.c_str());
    else if (!error_.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1), "%s", error_.c_str());
    else
        ImGui::Text("in use: %s", name_.c_str());

    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetWindowPos();
    for (int e = 0; e < kChooserEntryCount; ++e) {
        const PanelRect r = chooserEntry(e);
        const ImVec2 a(origin.x + float(r.x), origin.y + float(r.y));
        const ImVec2 b(a.x + float(r.width), a.y + float(r.height));
        const bool inUse = entries()[e] == name_, isBuilding = entries()[e] == building_;
        const ImU32 fill = inUse ? IM_COL32(200, 130, 40, 255) : isBuilding ? IM_COL32(120, 100, 50, 255)
                                                                            : IM_COL32(55, 62, 78, 255);
        draw->AddRectFilled(a, b, fill, 6);
        if (e == hovered_) {
            // The dwell fills the entry from the left, so the user sees the choice coming.
            draw->AddRectFilled(a, ImVec2(a.x + float(r.width * dwellFraction()), b.y), IM_COL32(240, 240, 255, 70), 6);
            draw->AddRect(a, b, IM_COL32(240, 240, 255, 255), 6, 0, 3);
        }
        ImGui::SetCursorPos(ImVec2(float(r.x) + 14, float(r.y + r.height / 2) - 10));
        ImGui::Text("%s", entries()[e].c_str());
    }
    const double below = chooserEntry(4).y + chooserEntry(4).height + 24;
    ImGui::SetCursorPos(ImVec2(12, float(below)));
    ImGui::SetWindowFontScale(1.35f);
    ImGui::Text("%s", stepTitle.c_str());
    ImGui::SetWindowFontScale(1.15f);
    ImGui::SetCursorPos(ImVec2(12, float(below) + 34));
    ImGui::PushTextWrapPos(float(kPanelPixelsWide) - 12);
    ImGui::TextWrapped("%s", stepInstruction.c_str());
    if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
    if (!paused.empty()) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1), "%s", paused.c_str());
    ImGui::PopTextWrapPos();
    ImGui::SetWindowFontScale(1.0f);
    ImGui::End();
}

}  // namespace fa
