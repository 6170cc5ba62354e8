#include "evaluation_report.h"

#include <nlohmann/json.hpp>

#include "svg_plot.h"
#include "text.h"

namespace fa {

namespace {

const char* const kMethods[2] = {"uniform", "fitted"};
const char* const kGenders[2] = {"female", "male"};  // the paper's Table 1 order

const EvaluationCondition* find(const std::vector<EvaluationCondition>& all, const std::string& type,
                                const std::string& gender, const char* method) {
    for (const EvaluationCondition& c : all)
        if (avatarTypeOf(c.avatar) == type && genderOf(c.avatar) == gender && scalingMethodName(c.method) == std::string(method))
            return &c;
    return nullptr;
}

std::string meanSd(const std::vector<double>& v, double scale) {
    const Statistics s = describe(v);
    return formatText("%.2f ± %.2f", s.mean * scale, s.sd * scale);
}

nlohmann::json meanSdJson(const std::vector<double>& v) {
    const Statistics s = describe(v);
    return {{"mean", s.mean}, {"sd", s.sd}};
}

// The main joints of the truth table, with the names the README uses.
struct TruthGroup {
    const char* label;
    const char* joints[2];
};
const TruthGroup kTruthGroups[] = {{"shoulders", {"leftUpperArm", "rightUpperArm"}},
                                   {"elbows", {"leftLowerArm", "rightLowerArm"}},
                                   {"wrists", {"leftHand", "rightHand"}},
                                   {"hips", {"leftUpperLeg", "rightUpperLeg"}},
                                   {"knees", {"leftLowerLeg", "rightLowerLeg"}},
                                   {"ankles", {"leftFoot", "rightFoot"}}};

// Mean over both exercises and both sides of a group's error, metres; negative when absent.
double groupMean(const EvaluationCondition& c, const TruthGroup& g) {
    double sum = 0;
    size_t n = 0;
    for (const ExerciseSeries* e : {&c.arms, &c.legs})
        for (size_t j = 0; j < e->truthJoints.size(); ++j)
            for (const char* name : g.joints)
                if (e->truthJoints[j] == name)
                    for (double v : e->truthError[j]) sum += v, ++n;
    return n ? sum / double(n) : -1.0;
}

}  // namespace

const std::vector<std::string>& avatarTypes() {
    static const std::vector<std::string> types{"SA", "S_LA", "L_LA", "N_SA", "W_SA"};
    return types;
}

std::string avatarTypeOf(const std::string& preset) { return preset.substr(0, preset.rfind('_')); }
std::string genderOf(const std::string& preset) { return preset.substr(preset.rfind('_') + 1); }

std::string formatTable1(const std::vector<EvaluationCondition>& conditions, int side) {
    std::string out = formatText("Table 1 (%s side): mean ± sd over the exercise; distances in cm, knee angle in degrees\n",
                                 side == 0 ? "left" : "right");
    out += formatText("%-8s %-10s", "Method", "Variable");
    for (const std::string& t : avatarTypes()) out += formatText(" %15s", t.c_str());
    out += "\n";
    struct Row {
        const char* name;
        double scale;
        const std::vector<double>& (*pick)(const EvaluationCondition&, int);
    };
    const Row rows[] = {
        {"Hand_Dist", 100.0, [](const EvaluationCondition& c, int s) -> const std::vector<double>& { return c.arms.handDist[s]; }},
        {"Leg_Dist", 100.0, [](const EvaluationCondition& c, int s) -> const std::vector<double>& { return c.legs.legDist[s]; }},
        {"Knee_Ang", 1.0, [](const EvaluationCondition& c, int s) -> const std::vector<double>& { return c.legs.kneeAngleDeg[s]; }}};
    for (const char* gender : kGenders) {
        out += formatText("%s\n", gender);
        for (const Row& row : rows)
            for (const char* method : kMethods) {
                out += formatText("%-8s %-10s", method, row.name);
                for (const std::string& t : avatarTypes()) {
                    const EvaluationCondition* c = find(conditions, t, gender, method);
                    out += formatText(" %15s", c ? meanSd(row.pick(*c, side), row.scale).c_str() : "-");
                }
                out += "\n";
            }
    }
    return out;
}

std::string formatTruthTable(const std::vector<EvaluationCondition>& conditions) {
    if (conditions.empty() || conditions.front().arms.truthJoints.empty()) return {};
    std::string out = "Error against the true joints: mean over both exercises and both sides, cm\n";
    out += formatText("%-13s %-8s", "avatar", "method");
    for (const TruthGroup& g : kTruthGroups) out += formatText(" %9s", g.label);
    out += "\n";
    for (const EvaluationCondition& c : conditions) {
        out += formatText("%-13s %-8s", c.avatar.c_str(), scalingMethodName(c.method));
        for (const TruthGroup& g : kTruthGroups) {
            const double m = groupMean(c, g);
            out += m < 0 ? formatText(" %9s", "-") : formatText(" %9.2f", m * 100.0);
        }
        out += "\n";
    }
    return out;
}

std::string evaluationJson(const std::vector<EvaluationCondition>& conditions) {
    nlohmann::ordered_json root;
    root["conditions"] = nlohmann::ordered_json::array();
    for (const EvaluationCondition& c : conditions) {
        nlohmann::ordered_json j;
        j["avatar"] = c.avatar;
        j["method"] = scalingMethodName(c.method);
        j["hand_dist_left"] = meanSdJson(c.arms.handDist[0]);
        j["hand_dist_right"] = meanSdJson(c.arms.handDist[1]);
        j["leg_dist_left"] = meanSdJson(c.legs.legDist[0]);
        j["leg_dist_right"] = meanSdJson(c.legs.legDist[1]);
        j["knee_angle_left"] = meanSdJson(c.legs.kneeAngleDeg[0]);
        j["knee_angle_right"] = meanSdJson(c.legs.kneeAngleDeg[1]);
        j["samples"] = {{"arms", c.arms.times.size()}, {"legs", c.legs.times.size()}};
        if (!c.arms.truthJoints.empty() || !c.legs.truthJoints.empty()) {
            nlohmann::ordered_json truth;
            for (const auto& [name, e] : {std::pair<const char*, const ExerciseSeries*>{"arms", &c.arms}, {"legs", &c.legs}}) {
                nlohmann::ordered_json joints = nlohmann::ordered_json::object();
                for (size_t k = 0; k < e->truthJoints.size(); ++k) {
                    if (e->truthError[k].empty()) continue;
                    const Statistics s = describe(e->truthError[k]);
                    joints[e->truthJoints[k]] = {{"mean", s.mean}, {"sd", s.sd}, {"max", s.max}};
                }
                truth[name] = joints;
            }
            j["truth_error"] = truth;
        }
        root["conditions"].push_back(j);
    }
    return root.dump(2) + "\n";
}

std::vector<FigureFile> evaluationFigures(const std::vector<EvaluationCondition>& conditions,
                                          const std::vector<double>& trueKneeTimes,
                                          const std::vector<double>& trueKneeAngle) {
    const std::vector<PlotSeries> methods = {{"Uniform", "#e07b39"}, {"Fitted", "#3b7dd8"}};
    auto boxes = [&](const char* title, const char* label,
                     const std::vector<double>& (*pick)(const EvaluationCondition&)) {
        BoxFigure f;
        f.title = title;
        f.valueLabel = label;
        f.scale = 100.0;
        f.series = methods;
        for (const char* gender : kGenders) {
            BoxPanel panel;
            panel.title = gender;
            panel.categories = avatarTypes();
            panel.boxes.resize(2);
            for (int m = 0; m < 2; ++m)
                for (const std::string& t : avatarTypes()) {
                    const EvaluationCondition* c = find(conditions, t, gender, kMethods[m]);
                    panel.boxes[m].push_back(c ? describe(pick(*c)) : Statistics{});
                }
            f.panels.push_back(panel);
        }
        return boxFigureSvg(f);
    };
    std::vector<FigureFile> files;
    files.push_back({"hand_dist.svg",
                     boxes("ArmsMovExercise: left controller to the avatar's left wrist (Hand_Dist)", "distance (cm)",
                           [](const EvaluationCondition& c) -> const std::vector<double>& { return c.arms.handDist[0]; })});
    files.push_back({"leg_dist.svg",
                     boxes("LegsMovExercise: left controller to the avatar's left hip joint (Leg_Dist)", "distance (cm)",
                           [](const EvaluationCondition& c) -> const std::vector<double>& { return c.legs.legDist[0]; })});

    // Fig. 13: the left knee angle over time, one panel per gender and method.
    LineFigure knees;
    knees.title = "LegsMovExercise: the avatar's left knee angle (Knee_Ang)";
    knees.xLabel = "time (s)";
    knees.yLabel = "knee angle (degrees)";
    knees.columns = 2;
    const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"};
    for (size_t t = 0; t < avatarTypes().size(); ++t) knees.series.push_back({avatarTypes()[t], colours[t]});
    const bool withTruth = !trueKneeAngle.empty();
    if (withTruth) knees.series.push_back({"user (truth)", "black", true});
    for (const char* gender : kGenders)
        for (int m = 0; m < 2; ++m) {
            LinePanel panel;
            panel.title = std::string(gender) + ", " + methods[m].label;
            for (size_t t = 0; t < avatarTypes().size(); ++t)
                if (const EvaluationCondition* c = find(conditions, avatarTypes()[t], gender, kMethods[m]))
                    panel.lines.push_back({int(t), c->legs.times, c->legs.kneeAngleDeg[0]});
            if (withTruth) panel.lines.push_back({int(avatarTypes().size()), trueKneeTimes, trueKneeAngle});
            knees.panels.push_back(panel);
        }
    files.push_back({"knee_angle.svg", lineFigureSvg(knees)});
    return files;
}

}  // namespace fa
