#include "xr_questionnaire.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "desktop_panel.h"
#include "error.h"
#include "guide_text.h"
#include "panel_layout.h"
#include "text.h"

namespace fa {
namespace {

static_assert(kPanelQuestionCount == kQuestionCount, "the panel lays out the paper's eleven items");

// How long the scores stay on the panel before the session may end, seconds.
constexpr double kScoresShownSeconds = 1.5;

const ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoSavedSettings;

render::PanelQuad quadOf(const PanelPlacement& p) { return {p.centre, p.right, p.up, p.width, p.height}; }

ImU32 roleImColour(BodyPart part, int alpha = 255) {
    const glm::vec3 linear = render::roleColour(part);
    auto srgb = [](float c) { return int(255.0f * std::pow(std::clamp(c, 0.0f, 1.0f), 1.0f / 2.2f) + 0.5f); };
    return IM_COL32(srgb(linear.r), srgb(linear.g), srgb(linear.b), alpha);
}

// The walk-in's top view (Fig. 9) over the guide: the room from above around the spot, the way
// the avatar faces up; its bones in grey, a ring where each device belongs, and each device of
// the user as a dot of its role's colour, so that stepping in means putting dots in rings.
void drawWalkinTopView(const WalkinTopViewScene& v) {
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const PanelRect r = walkinTopView();
    const ImVec2 a(float(r.x), float(r.y)), b(float(r.x + r.width), float(r.y + r.height));
    draw->AddRectFilled(a, b, IM_COL32(22, 26, 34, 255), 6);
    draw->PushClipRect(a, b, true);
    auto at = [&](const Vec3& p) {
        const glm::dvec2 px = walkinTopViewPixel(v.centre, v.forward, p);
        return ImVec2(float(px.x), float(px.y));
    };
    // A half-metre grid on the floor, square to the avatar.
    const Vec3 f = glm::normalize(Vec3(v.forward.x, 0, v.forward.z)), right(-f.z, 0, f.x);
    for (int k = -2; k <= 2; ++k) {
        const double d = 0.5 * k;
        draw->AddLine(at(v.centre + d * right - 1.2 * f), at(v.centre + d * right + 1.2 * f), IM_COL32(60, 66, 80, 255));
        draw->AddLine(at(v.centre + d * f - 1.2 * right), at(v.centre + d * f + 1.2 * right), IM_COL32(60, 66, 80, 255));
    }
    draw->AddTriangleFilled(at(v.centre + 0.95 * f), at(v.centre + 0.85 * f - 0.06 * right),
                            at(v.centre + 0.85 * f + 0.06 * right), IM_COL32(150, 150, 170, 255));  // the mirror's way
    for (const auto& [from, to] : v.bones) draw->AddLine(at(from), at(to), IM_COL32(170, 170, 180, 255), 3);
    for (int part = 0; part < kBodyPartCount; ++part)
        draw->AddCircle(at(v.avatarParts[part]), 11, roleImColour(BodyPart(part)), 20, 3);
    for (int part = 0; part < kBodyPartCount; ++part)
        if (v.devices[part]) draw->AddCircleFilled(at(*v.devices[part]), 7, roleImColour(BodyPart(part)), 16);
    draw->PopClipRect();
    draw->AddText(ImVec2(a.x + 8, a.y + 6), IM_COL32(220, 220, 230, 255), "top view: put each dot in its ring");
}

}  // namespace

HeadsetPanel::HeadsetPanel(PanelUi& panel, std::filesystem::path csv, QuestionnaireResponse filed, CalibrationLog print)
    : panel_(panel), csv_(std::move(csv)), filed_(std::move(filed)), print_(std::move(print)) {}

void HeadsetPanel::frame(const CalibrationFlow* flow, const std::string& paused, const Pose& facing,
                         const std::array<xr::DeviceState, kUserPathCount>& devices, bool questionnaireTurn,
                         double dt, render::RenderScene& out_scene) {
    const PanelPlacement placement = panelBesideMirror(facing);
    // The trigger is the panel's only while no calibration step runs (session-flow.md).
    const bool calibrated = !flow || flow->done();
    const bool accepting = calibrated && questionnaireTurn && !scores_;
    std::array<ControllerAim, 2> hands;
    for (int h = 0; h < 2; ++h) {
        const xr::DeviceState& d = devices[h == 0 ? int(UserPath::LeftHand) : int(UserPath::RightHand)];
        hands[h] = {d.tracked, d.aim, d.trigger};
    }
    // The chooser's turn: step 1 waits for its press, and the press is the flow's.
    const bool choosing = chooser_ && chooser_->open() && flow && flow->step() == CalibrationStep::TPose;
    const PanelPointing pointing = choosing ? pointer_.hover(placement, hands) : pointer_.update(placement, hands, accepting);
    if (choosing) chooser_->point(pointing.mouse, dt);
    panel_.beginUi(pointing.mouse ? std::optional<glm::vec2>(glm::vec2(*pointing.mouse)) : std::nullopt,
                   pointing.mouseDown, dt);
    const std::string pausedLine = paused.empty() ? "" : "Paused: " + paused + " not tracked. Bring it back into view.";
    if (choosing) {
        chooser_->draw(titleFor(CalibrationStep::TPose, GuideSurface::Headset),
                       instructionFor(CalibrationStep::TPose, GuideSurface::Headset), flow->status(), pausedLine);
    } else if (calibrated && questionnaireTurn) {
        drawQuestionnaire();
    } else {
        // The desktop guide panel's words and drawing, over the whole panel; with the
        // calibration skipped, the calibrated step's (the exercises).
        GuideState g;
        const CalibrationStep step = flow ? flow->step() : CalibrationStep::Done;
        g.title = titleFor(step, GuideSurface::Headset);
        g.instruction = instructionFor(step, GuideSurface::Headset);
        if (flow) g.progress = calibrationProgress(*flow, step);
        g.paused = pausedLine;
        if (!calibrated) g.status = flow->status();
        drawGuidePanel(g, float(kPanelPixelsWide), float(kPanelPixelsHigh), false);  // its own background
        if (topView_ && step == CalibrationStep::WalkIn) drawWalkinTopView(*topView_);
    }
    panel_.endUi();
    if (scores_ && !finished_) {
        shownFor_ += dt;
        finished_ = shownFor_ >= kScoresShownSeconds;
    }
    out_scene.panel = quadOf(placement);
    out_scene.pointers = pointing.rays;
}

void HeadsetPanel::drawQuestionnaire() {
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(float(kPanelPixelsWide), float(kPanelPixelsHigh)), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("questionnaire", nullptr, kFixed);
    ImGui::SetCursorPos(ImVec2(12, 8));
    ImGui::SetWindowFontScale(1.3f);
    if (scores_) {
        ImGui::Text("Sense of embodiment %.2f", scores_->soe);
    } else {
        ImGui::Text("How did the avatar feel?");
    }
    ImGui::SetWindowFontScale(1.0f);
    ImGui::SetCursorPos(ImVec2(12, 34));
    if (scores_)
        ImGui::Text("resize accuracy %.2f, ownership %.2f, agency %.2f; %s", scores_->resizeAccuracy, scores_->ownership,
                    scores_->agency, savedTo_.c_str());
    else
        ImGui::Text("1: strongly disagree ... 7: strongly agree. Point and pull the trigger.");
    bool complete = true;
    const ImVec4 chosen(0.85f, 0.55f, 0.15f, 1.0f);
    for (int i = 0; i < kQuestionCount; ++i) {
        const Question& q = embodimentQuestions()[i];
        const PanelRect text = questionnaireItemText(i);
        ImGui::SetCursorPos(ImVec2(float(text.x), float(text.y)));
        ImGui::Text("%s  %s", q.id, q.text);
        ImGui::PushID(i);
        for (int v = 1; v <= 7; ++v) {
            const PanelRect r = questionnaireAnswer(i, v);
            ImGui::SetCursorPos(ImVec2(float(r.x), float(r.y)));
            const bool selected = answers_[i] == v;
            if (selected) ImGui::PushStyleColor(ImGuiCol_Button, chosen);
            char label[4] = {char('0' + v), 0};
            // Read-only once scored: the answers saved are the ones shown.
            if (ImGui::Button(label, ImVec2(float(r.width), float(r.height))) && !scores_) answers_[i] = v;
            if (selected) ImGui::PopStyleColor();
        }
        ImGui::PopID();
        complete = complete && answers_[i] != 0;
    }
    const PanelRect done = questionnaireDone();
    ImGui::SetCursorPos(ImVec2(float(done.x), float(done.y)));
    if (!scores_ && complete) {
        if (ImGui::Button("done", ImVec2(float(done.width), float(done.height)))) submit();
    } else if (!scores_) {
        ImGui::TextDisabled("answer every item, then press done");
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void HeadsetPanel::submit() {
    scores_ = scoreEmbodiment(answers_);
    print_(formatText("questionnaire: change %.1f, resize accuracy %.1f, ownership %.1f, agency %.1f, SoE %.2f",
                      scores_->change, scores_->resizeAccuracy, scores_->ownership, scores_->agency, scores_->soe));
    try {
        QuestionnaireResponse row = filed_;
        row.answers = answers_;
        recordResponse(csv_.string(), row);
        savedTo_ = "saved to " + csv_.string();
        saved_ = true;
        print_("questionnaire: saved to " + csv_.string());
    } catch (const InputError& e) {  // the CSV there is not the questionnaire's: said, never overwritten
        savedTo_ = "not saved";
        std::fprintf(stderr, "fitted-avatars session: the questionnaire was not saved: %s\n", e.what());
    }
}

}  // namespace fa
