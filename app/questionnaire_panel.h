#pragma once
// The embodiment questionnaire in the desktop window (ImGui, large text): the eleven items,
// each with its 1-7 scale to click, and "done" once all have an answer; after it, the scores
// as the paper computes them and where the answers were saved. The panel knows nothing of who
// answers: it shows the answers it is given and says what the mouse chose.
#include <optional>
#include <string>

#include "questionnaire.h"

namespace fa {

struct QuestionnaireView {
    Answers answers{};                       // 0 where not answered yet
    std::optional<EmbodimentScores> scores;  // once submitted
    std::string savedTo;                     // the CSV, once written
};

struct QuestionnaireInput {
    std::optional<std::pair<int, int>> answered;  // (item, value 1..7) clicked this frame
    bool submit = false;                          // "done" clicked (only offered when all are answered)
};

// Inside an ImGui frame (WindowTarget::beginUi): a window over the given area, in pixels.
QuestionnaireInput drawQuestionnaire(const QuestionnaireView& view, float x, float y, float width, float height);

}  // namespace fa
