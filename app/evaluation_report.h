#pragma once
// What `evaluate` prints and writes from the twenty conditions: Table 1 of the seed paper
// (mean ± sd, cm), the per-joint errors against the truth, evaluation.json (cli.md) and the
// figures (Figs. 12, 13 and 15 of the paper, as SVG).
#include <filesystem>
#include <string>
#include <vector>

#include "accuracy_evaluation.h"

namespace fa {

// Table 1's columns in the paper's order, and a preset's type ("N_SA_female" -> "N_SA").
const std::vector<std::string>& avatarTypes();
std::string avatarTypeOf(const std::string& preset);
std::string genderOf(const std::string& preset);  // "male", "female"

// side 0: left (the paper's Table 1 shows the left side), 1: right.
std::string formatTable1(const std::vector<EvaluationCondition>& conditions, int side);
// Mean error of the main joints against the truth, one row per condition; empty without truth.
std::string formatTruthTable(const std::vector<EvaluationCondition>& conditions);

// evaluation.json as cli.md specifies, each condition also carrying its sample counts and,
// with the truth, every joint's error (mean, sd, max in metres) per exercise.
std::string evaluationJson(const std::vector<EvaluationCondition>& conditions);

// The figure files written into the output folder, by name.
struct FigureFile {
    std::string name;  // "hand_dist.svg"
    std::string svg;
};
// trueKneeAngle: the user's own knee angle over the legs exercise (left side, degrees), from the
// truth; empty without it.
std::vector<FigureFile> evaluationFigures(const std::vector<EvaluationCondition>& conditions,
                                          const std::vector<double>& trueKneeTimes,
                                          const std::vector<double>& trueKneeAngle);

}  // namespace fa
