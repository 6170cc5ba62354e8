#include "questionnaire_panel.h"

#include <imgui.h>

#include "panel_window.h"

namespace fa {

QuestionnaireInput drawQuestionnaire(const QuestionnaireView& view, float x, float y, float width, float height) {
    QuestionnaireInput input;
    beginFixedPanel("questionnaire", ImVec2(x, y), ImVec2(width, height), 0.9f, 1.3f);
    ImGui::TextWrapped("How did the avatar feel? 1: strongly disagree ... 7: strongly agree");
    ImGui::SetWindowFontScale(1.0f);
    ImGui::Separator();
    bool complete = true;
    for (int i = 0; i < kQuestionCount; ++i) {
        const Question& q = embodimentQuestions()[i];
        ImGui::PushID(i);
        ImGui::TextWrapped("%s  %s", q.id, q.text);
        for (int v = 1; v <= 7; ++v) {
            if (v > 1) ImGui::SameLine();
            char label[4] = {char('0' + v), 0};
            // Read-only once scored: the answers saved are the ones shown.
            if (ImGui::RadioButton(label, view.answers[i] == v) && !view.scores) input.answered = {{i, v}};
        }
        ImGui::PopID();
        complete = complete && view.answers[i] != 0;
    }
    ImGui::Separator();
    if (view.scores) {
        const EmbodimentScores& s = *view.scores;
        ImGui::SetWindowFontScale(1.3f);
        ImGui::Text("Sense of embodiment %.2f", s.soe);
        ImGui::SetWindowFontScale(1.0f);
        ImGui::Text("resize accuracy %.2f (7 - change %.2f), ownership %.2f, agency %.2f", s.resizeAccuracy, s.change,
                    s.ownership, s.agency);
        if (!view.savedTo.empty()) ImGui::TextWrapped("saved to %s", view.savedTo.c_str());
    } else if (complete) {
        input.submit = ImGui::Button("done", ImVec2(120, 0));
    } else {
        ImGui::TextDisabled("answer every item, then press done");
    }
    ImGui::End();
    return input;
}

}  // namespace fa
