#include "questionnaire.h"

#include <filesystem>

#include "atomic_file.h"
#include "error.h"
#include "text.h"

namespace fa {

const std::array<Question, kQuestionCount>& embodimentQuestions() {
    static const std::array<Question, kQuestionCount> questions{{
        {"CH1", "I felt like the form or appearance of my own body had changed."},
        {"CH2", "I felt like the size (height) of my own body had changed."},
        {"CH3", "I felt like the width of my own body had changed."},
        {"CH4", "I felt like the size of my own arms had changed."},
        {"CH5", "I felt like the size of my own legs had changed."},
        {"OW1", "It felt like the virtual body was my body."},
        {"OW2", "It felt like the virtual body parts were my body parts."},
        {"OW3", "The virtual body felt like a human body."},
        {"AG1", "The movements of the virtual body felt like they were my movements."},
        {"AG2", "I felt like I was controlling the movements of the virtual body."},
        {"AG3", "I felt like I was causing the movements of the virtual body."},
    }};
    return questions;
}

EmbodimentScores scoreEmbodiment(const Answers& a) {
    for (int i = 0; i < kQuestionCount; ++i)
        if (a[i] < 1 || a[i] > 7)
            throw InputError(formatText("questionnaire: %s: answer %d is not on the 1-7 scale",
                                        embodimentQuestions()[i].id, a[i]));
    auto mean = [&](int first, int count) {
        double sum = 0;
        for (int i = first; i < first + count; ++i) sum += a[i];
        return sum / count;
    };
    EmbodimentScores s;
    s.change = mean(0, 5);
    s.ownership = mean(5, 3);
    s.agency = mean(8, 3);
    s.resizeAccuracy = 7.0 - s.change;
    s.soe = (s.resizeAccuracy + s.ownership + s.agency) / 3.0;
    return s;
}

std::string questionnaireCsvHeader() {
    std::string h = "participant,order,condition,avatar_type,method,avatar";
    for (const Question& q : embodimentQuestions()) h += std::string(",") + q.id;
    return h + ",change,resize_accuracy,ownership,agency,soe";
}

namespace {

void checkField(const std::string& value, const char* name) {
    if (value.empty() || value.find_first_of(",\n\r\"") != std::string::npos)
        throw InputError(std::string("questionnaire: ") + name + " '" + value +
                         "' must be non-empty without commas, quotes or line breaks");
}

// "SA_fitted" -> ("SA", "fitted"); a condition without '_' keeps its whole name as the type.
std::pair<std::string, std::string> splitCondition(const std::string& condition) {
    const size_t at = condition.rfind('_');
    if (at == std::string::npos) return {condition, ""};
    return {condition.substr(0, at), condition.substr(at + 1)};
}

// The first line of `text`, the file at `path`, must be the header.
void checkHeader(const std::string& text, const std::string& path) {
    if (text.substr(0, text.find('\n')) != questionnaireCsvHeader())
        throw InputError(path + ":1: not the study's questionnaire CSV (header differs)");
}

}  // namespace

std::string questionnaireCsvRow(const QuestionnaireResponse& r) {
    checkField(r.participant, "participant");
    checkField(r.condition, "condition");
    checkField(r.avatar, "avatar");
    const EmbodimentScores s = scoreEmbodiment(r.answers);
    const auto [type, method] = splitCondition(r.condition);
    std::string row = r.participant + "," + std::to_string(r.order) + "," + r.condition + "," + type + "," + method +
                      "," + r.avatar;
    for (int a : r.answers) {
        row += ',';
        row += std::to_string(a);
    }
    row += formatText(",%.4f,%.4f,%.4f,%.4f,%.4f", s.change, s.resizeAccuracy, s.ownership, s.agency, s.soe);
    return row;
}

void recordResponse(const std::string& path, const QuestionnaireResponse& response) {
    const std::string row = questionnaireCsvRow(response);
    const std::string header = questionnaireCsvHeader();
    std::string kept = header + "\n";
    if (std::filesystem::exists(path)) {
        const std::string text = readWholeFile(path);
        checkHeader(text, path);
        size_t at = text.find('\n');
        const std::string key = response.participant + ",";
        while (at != std::string::npos && at + 1 < text.size()) {
            const size_t end = text.find('\n', at + 1);
            const std::string line = text.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
            at = end;
            if (line.empty()) continue;
            // Same participant and condition: fields 0 and 2.
            const size_t c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
            if (line.compare(0, key.size(), key) == 0 && c3 != std::string::npos &&
                line.substr(c2 + 1, c3 - c2 - 1) == response.condition)
                continue;
            kept += line + "\n";
        }
    }
    writeFileAtomically(path, kept + row + "\n");
}

void requireQuestionnaireCsv(const std::string& path) {
    if (std::filesystem::exists(path)) checkHeader(readWholeFile(path), path);
}

std::string conditionOf(const std::string& avatarName, const std::string& method) {
    const bool custom = avatarName.rfind("SA_", 0) != 0 && avatarName.rfind("DA_", 0) != 0;
    return (custom ? std::string("custom") : avatarName.substr(0, 2)) + "_" + method;
}

}  // namespace fa
