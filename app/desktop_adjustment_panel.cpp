#include "desktop_adjustment_panel.h"

#include <imgui.h>

#include <algorithm>

#include "profile_adjustment.h"

namespace fa {
namespace {

// Words a person reads, one per AdjustedLength; the slider's ImGui id is the profile's key.
constexpr const char* kLengthWords[kAdjustedLengthCount] = {"left arm", "right arm", "legs", "torso",
                                                            "shoulder width"};
constexpr const char* kHeadAxes[3] = {"head centre, right", "head centre, up", "head centre, back"};

// One slider in centimetres for a change of at most `bound` metres; true when it moved.
bool sliderCm(const char* words, const char* id, double& metres, double bound) {
    float cm = float(metres * 100.0);
    const float limit = float(bound * 100.0);
    ImGui::PushID(id);
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 8.0f);
    const bool moved = ImGui::SliderFloat(words, &cm, -limit, limit, "%+.1f cm", ImGuiSliderFlags_AlwaysClamp);
    ImGui::PopID();
    // Float centimetres back to metres may land a hair beyond the bound: clamp in metres.
    if (moved) metres = std::clamp(double(cm) / 100.0, -bound, bound);
    return moved;
}

}  // namespace

FineAdjustmentInput drawFineAdjustment(const FineAdjustmentView& view) {
    FineAdjustmentInput input;
    AdjustmentChange change = view.change;
    bool moved = false;
    ImGui::Separator();
    ImGui::Text("Fine adjustment");
    ImGui::TextWrapped("If the avatar in the mirror does not fit you, move a slider: it is refitted as you move.");
    for (int k = 0; k < kAdjustedLengthCount; ++k) {
        const auto length = static_cast<AdjustedLength>(k);
        moved |= sliderCm(kLengthWords[k], adjustedLengthKey(length), lengthChange(change, length),
                          lengthChangeBound(view.measured, length));
    }
    for (int axis = 0; axis < 3; ++axis) {
        // The HMD's frame: +X right, +Y up, +Z back.
        const char* ids[3] = {"head_center_x", "head_center_y", "head_center_z"};
        moved |= sliderCm(kHeadAxes[axis], ids[axis], change.headCenter[axis], kMaxHeadCentreChange);
    }
    if (ImGui::Button("Reset")) {
        change = {};
        moved = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Save")) input.save = true;
    if (!view.note.empty()) ImGui::TextWrapped("%s", view.note.c_str());
    if (moved) input.changed = change;
    return input;
}

}  // namespace fa
