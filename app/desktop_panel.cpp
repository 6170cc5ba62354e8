#include "desktop_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "panel_window.h"
#include "renderer.h"
#include "scene.h"

namespace fa {
namespace {

ImVec4 colourOf(BodyPart role) {
    const glm::vec3 c = render::roleColour(role);
    // roleColour is linear; the panel is drawn in the swapchain's sRGB-encoded space by ImGui,
    // which takes colours as they are, so lift them by the sRGB curve's rough gamma.
    return ImVec4(std::pow(c.r, 1 / 2.2f), std::pow(c.g, 1 / 2.2f), std::pow(c.b, 1 / 2.2f), 1.0f);
}

}  // namespace

render::Backdrop sidePanelBackdrop(float panelWidth, float windowHeight) {
    ImVec4 c = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    c.w = kSidePanelAlpha;
    const ImU32 packed = ImGui::ColorConvertFloat4ToU32(c);
    auto channel = [&](int shift) { return float((packed >> shift) & 0xff) / 255.0f; };
    const float a = channel(IM_COL32_A_SHIFT);
    render::Backdrop b;
    b.area = {{0, 0}, {uint32_t(std::max(0.0f, panelWidth)), uint32_t(std::max(0.0f, windowHeight))}};
    const int shifts[3] = {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT};
    for (int i = 0; i < 3; ++i) b.colour.float32[i] = a * channel(shifts[i]) + (1 - a) * render::kBackground.float32[i];
    b.colour.float32[3] = 1.0f;
    return b;
}

GuideInput drawGuidePanel(const GuideState& s, float panelWidth, float windowHeight, bool backdrop) {
    GuideInput input;
    // Large text: the user reads it from where they stand (issue 7), not from a desk.
    beginFixedPanel("fitted-avatars", ImVec2(0, 0), ImVec2(panelWidth, windowHeight), kSidePanelAlpha, 1.6f, backdrop);
    ImGui::TextWrapped("%s", s.title.c_str());
    ImGui::SetWindowFontScale(1.3f);
    ImGui::Separator();
    if (!s.paused.empty()) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "%s", s.paused.c_str());
    if (!s.prompt.empty()) {
        // The prompt is the session's word to the user: capitalised, as a sentence.
        std::string p = s.prompt;
        p[0] = char(std::toupper(static_cast<unsigned char>(p[0])));
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.9f, 0.55f, 1.0f));
        ImGui::TextWrapped("%s.", p.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::SetWindowFontScale(1.0f);
    ImGui::TextWrapped("%s", s.instruction.c_str());
    ImGui::SetWindowFontScale(1.3f);
    ImGui::Spacing();
    for (const GuideProgress& p : s.progress) {
        ImGui::Text("%s", p.label.c_str());
        ImGui::ProgressBar(float(p.fraction), ImVec2(-1, 0));
        if (!p.missing.empty()) ImGui::TextWrapped("  %s", p.missing.c_str());
    }
    ImGui::SetWindowFontScale(1.0f);
    if (!s.status.empty()) ImGui::TextWrapped("%s", s.status.c_str());
    if (!s.exercise.empty()) {
        ImGui::Separator();
        ImGui::Text("now: %s", s.exercise.c_str());
    }
    if (!s.touchPrompt.empty()) {
        ImGui::SetWindowFontScale(1.3f);
        ImGui::TextWrapped("%s", s.touchPrompt.c_str());
        ImGui::SetWindowFontScale(1.0f);
        ImGui::Text("%d done", s.touchesDone);
    }
    if (s.basketball) {
        ImGui::SetWindowFontScale(1.3f);
        ImGui::Text("Basketball: %d in, %d missed", s.basketball->score, s.basketball->misses);
        ImGui::SetWindowFontScale(1.0f);
        // The ball's colour says the hand: the same words as the game's rules.
        if (s.basketball->playing)
            ImGui::TextColored(s.basketball->leftBall ? colourOf(BodyPart::LeftHand) : ImVec4(0.35f, 0.55f, 1.0f, 1.0f),
                           "%s", s.basketball->leftBall ? "red ball: grab it with your left hand"
                                                        : "blue ball: grab it with your right hand");
    }
    if (!s.roles.empty()) {
        ImGui::Separator();
        ImGui::Text("devices, by role");
        for (const std::string& r : s.roles) ImGui::BulletText("%s", r.c_str());
    }
    if (!s.measurements.empty()) {
        ImGui::Separator();
        ImGui::Text("you / the avatar as it came (m)");
        for (const GuideMeasurement& m : s.measurements)
            ImGui::Text("  %-15s %.3f / %.3f", m.name.c_str(), m.user, m.avatar);
    }
    if (!s.log.empty()) {
        ImGui::Separator();
        for (const std::string& line : s.log) ImGui::TextWrapped("%s", line.c_str());
    }
    if (!s.redoable.empty()) {
        // One step again without the others (session --redo): its exercise, then steps 3 and 4.
        ImGui::Separator();
        ImGui::Text("redo a step:");
        for (const std::string& step : s.redoable) {
            ImGui::SameLine();
            if (ImGui::Button(step.c_str())) input.redo = step;
        }
    }
    if (s.adjustment) input.adjustment = drawFineAdjustment(*s.adjustment);
    ImGui::Separator();
    ImGui::Text("simulated user, %.1f s", s.sessionSeconds);
    ImGui::End();
    return input;
}

ChooserInput drawAvatarChooser(const std::string& chosen, const std::string& building,
                               const std::vector<std::string>& presets, const std::string& error,
                               std::optional<double> secondsLeft, char* path, size_t pathSize, float panelWidth,
                               float windowHeight) {
    ChooserInput input;
    beginFixedPanel("choose an avatar", ImVec2(0, 0), ImVec2(panelWidth, windowHeight), kSidePanelAlpha, 1.6f, true);
    ImGui::TextWrapped("Choose your avatar");
    ImGui::SetWindowFontScale(1.3f);
    ImGui::Separator();
    ImGui::TextWrapped("now: %s", chosen.c_str());
    if (!building.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.9f, 0.55f, 1.0f), "building the avatar %s...", building.c_str());
    ImGui::SetWindowFontScale(1.0f);
    // One build at a time; Start waits for it, so the session starts on the avatar shown.
    ImGui::BeginDisabled(!building.empty());
    for (const std::string& p : presets)
        if (ImGui::RadioButton(p.c_str(), p == chosen)) input.choose = p;
    ImGui::Spacing();
    ImGui::TextWrapped("or a .glb, .gltf or .vrm file:");
    if (ImGui::InputText("##path", path, pathSize)) input.touched = true;
    if (ImGui::Button("load")) input.choose = std::string(path);
    if (!error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "%s", error.c_str());
    ImGui::Separator();
    ImGui::SetWindowFontScale(1.3f);
    input.start = ImGui::Button("Start", ImVec2(-1, 0));
    ImGui::SetWindowFontScale(1.0f);
    ImGui::EndDisabled();
    if (secondsLeft) ImGui::Text("starts by itself in %.0f s", std::ceil(*secondsLeft));
    ImGui::End();
    input.touched = input.touched || input.choose || input.start;
    return input;
}

void drawDeviceLabels(const std::vector<DeviceLabel>& labels) {
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    for (const DeviceLabel& l : labels) {
        const char* name = bodyPartName(l.role);
        const ImVec2 at(l.pixel.x + 8, l.pixel.y - 8);
        const ImVec2 size = ImGui::CalcTextSize(name);
        draw->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + size.x + 3, at.y + size.y + 2), IM_COL32(20, 20, 24, 200), 3.0f);
        draw->AddText(at, ImGui::GetColorU32(colourOf(l.role)), name);
    }
}

}  // namespace fa
