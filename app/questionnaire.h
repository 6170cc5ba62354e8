#pragma once
// The embodiment questionnaire of the seed paper (§4.2.2, after Roth and Latoschik 2020):
// eleven statements answered on a 1-7 Likert scale after each condition, scored as the paper
// does:
//   Change = mean(CH1..CH5), Ownership = mean(OW1..OW3), Agency = mean(AG1..AG3),
//   ResizeAccuracy = 7 - Change, SoE = (ResizeAccuracy + Ownership + Agency) / 3.
#include <array>
#include <string>
#include <vector>

namespace fa {

constexpr int kQuestionCount = 11;

struct Question {
    const char* id;    // "CH1"
    const char* text;  // as the paper words it
};
const std::array<Question, kQuestionCount>& embodimentQuestions();

using Answers = std::array<int, kQuestionCount>;  // 1..7, in embodimentQuestions()'s order

struct EmbodimentScores {
    double change = 0, resizeAccuracy = 0, ownership = 0, agency = 0, soe = 0;
};

// Throws InputError naming the question when an answer is outside 1..7.
EmbodimentScores scoreEmbodiment(const Answers& answers);

// One participant's answers in one condition of the study (study_design.h names conditions).
struct QuestionnaireResponse {
    std::string participant;  // no commas, no line breaks
    int order = 0;            // 1-based position of the condition in the participant's sequence
    std::string condition;    // "SA_fitted", "DA_uniform", ...
    std::string avatar;       // the avatar shown (preset name or file)
    Answers answers{};
};

// The condition an avatar is answered under, by its name and method ("fitted", "uniform"):
// "SA_fitted" or "DA_uniform" for the presets of those types (study_design.h),
// "custom_fitted" for any other avatar.
std::string conditionOf(const std::string& avatarName, const std::string& method);
inline std::string fittedConditionOf(const std::string& avatarName) { return conditionOf(avatarName, "fitted"); }

// CSV in long form, one row per participant and condition, which R, SPSS, JASP or pandas read
// as is: participant,order,condition,avatar_type,method,avatar,CH1..AG3,change,
// resize_accuracy,ownership,agency,soe.
std::string questionnaireCsvHeader();
std::string questionnaireCsvRow(const QuestionnaireResponse& response);

// Adds the response to the study's CSV at `path` (made with its header when absent), rewriting
// the file atomically so a crash never leaves it half-written. A row for the same participant
// and condition replaces the earlier one (a condition answered again). Throws InputError when
// the file exists and is not such a CSV.
void recordResponse(const std::string& path, const QuestionnaireResponse& response);

// Throws InputError, as recordResponse would, when the file at `path` exists and is not the
// questionnaire's CSV: for a verb to refuse a wrong file before the participant answers
// anything, not after the first condition.
void requireQuestionnaireCsv(const std::string& path);

}  // namespace fa
