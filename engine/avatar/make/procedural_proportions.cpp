// The proportions of make-avatar's bodies: SA's rules, the ten presets, the proportions file.
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "error.h"
#include "procedural_avatar.h"
#include "procedural_body.h"

namespace fa {
namespace {

// §4.1: SA's lower/upper body ratio is the golden ratio, the navel at 1/phi of the stature.
constexpr double kNavelOfStature = 0.6180339887498949;
// Hip joint centres below the navel (Drillis & Contini's segment table puts the greater
// trochanter at 0.530 H; 0.618 - 0.09 = 0.528 H).
constexpr double kHipJointsBelowNavel = 0.09;
// The Vitruvian Man's shoulders are a quarter of the stature across the outside; each deltoid is
// H/40 thick, so the joint centres are H/4 - 2 H/40 = H/5 apart.
constexpr double kShoulderJointsOfStature = 0.25 - 2.0 / 40.0;
// §4.1's variations. Shoulders +-15%: about 5 cm between the joints of a 1.75 m man, two to
// three standard deviations of adult biacromial breadth, plainly different in a mirror and still
// a human body. Legs +-8%: about 7 cm of hip joint height, moving the navel from 0.618 H to 0.66 H
// or 0.58 H, the span of leg-to-stature ratios across adult populations.
constexpr double kNarrowShoulders = 0.85, kWideShoulders = 1.15;
constexpr double kLongLegs = 1.08, kShortLegs = 0.92;
constexpr double kMaleStature = 1.75, kFemaleStature = 1.63;

// The fractions of the stature that differ between the male and the female body (sources in
// standardProportions).
struct GenderedFraction {
    double AvatarProportions::*field;
    double male, female;
};
constexpr GenderedFraction kGenderedFractions[] = {
    {&AvatarProportions::headHeight, 0.130, 0.132},
    {&AvatarProportions::hipWidth, 0.100, 0.110},
    {&AvatarProportions::forearmLength, 0.146, 0.143},
    {&AvatarProportions::handLength, 0.108, 0.106},
    {&AvatarProportions::footLength, 0.152, 0.148},
    {&AvatarProportions::torsoDepth, 0.137, 0.150},
    {&AvatarProportions::waistWidth, 0.171, 0.160},
    {&AvatarProportions::pelvisWidth, 0.200, 0.230},
    {&AvatarProportions::neckGirth, 0.217, 0.200},
    {&AvatarProportions::upperArmGirth, 0.177, 0.172},
    {&AvatarProportions::forearmGirth, 0.154, 0.147},
    {&AvatarProportions::wristGirth, 0.097, 0.092},
    {&AvatarProportions::thighGirth, 0.314, 0.350},
    {&AvatarProportions::calfGirth, 0.211, 0.221},
    {&AvatarProportions::ankleGirth, 0.131, 0.129},
};

std::string genderName(BodyGender g) { return g == BodyGender::Male ? "male" : "female"; }

}  // namespace

AvatarProportions standardProportions(BodyGender gender, double H) {
    // Segment lengths as fractions of the stature after Drillis & Contini (1966) as tabulated by
    // Winter, Biomechanics and Motor Control of Human Movement; breadths and girths after adult
    // anthropometric means (ANSUR II) at 1.75 m and 1.63 m, as fractions of those statures. The
    // fractions the two bodies share are here; those that differ, in kGenderedFractions.
    AvatarProportions p;
    p.gender = gender;
    p.stature = H;
    p.eyeHeight = 0.936 * H;
    p.neckLength = 0.052 * H;
    p.shoulderWidth = kShoulderJointsOfStature * H;
    p.legLength = (kNavelOfStature - kHipJointsBelowNavel) * H;
    p.thighShinRatio = 1.0;  // thigh 0.245 H, shank 0.246 H
    p.upperArmLength = 0.186 * H;
    const bool male = gender == BodyGender::Male;
    for (const GenderedFraction& f : kGenderedFractions) p.*f.field = (male ? f.male : f.female) * H;
    return p;
}

const std::vector<std::string>& presetNames() {
    static const std::vector<std::string> names = {
        "SA_male",   "N_SA_male",   "W_SA_male",   "L_LA_male",   "S_LA_male",
        "SA_female", "N_SA_female", "W_SA_female", "L_LA_female", "S_LA_female",
    };
    return names;
}

std::optional<AvatarProportions> presetProportions(const std::string& name) {
    const size_t underscore = name.rfind('_');
    if (underscore == std::string::npos) return std::nullopt;
    const std::string type = name.substr(0, underscore), gender = name.substr(underscore + 1);
    if (gender != "male" && gender != "female") return std::nullopt;
    const BodyGender g = gender == "male" ? BodyGender::Male : BodyGender::Female;
    AvatarProportions p = standardProportions(g, g == BodyGender::Male ? kMaleStature : kFemaleStature);
    if (type == "SA") return p;
    if (type == "N_SA") p.shoulderWidth *= kNarrowShoulders;
    else if (type == "W_SA") p.shoulderWidth *= kWideShoulders;
    else if (type == "L_LA") p.legLength *= kLongLegs;  // the torso takes up the difference
    else if (type == "S_LA") p.legLength *= kShortLegs;
    else return std::nullopt;
    return p;
}

const std::vector<ProportionField>& proportionFields() {
    using P = AvatarProportions;
    static const std::vector<ProportionField> fields = {
        {"stature", &P::stature, "floor to the top of the head (HeadTop_End)", 0, 0},
        {"eye_height", &P::eyeHeight, "floor to the eye joints", 0.80, 0.97},
        {"head_height", &P::headHeight, "top of the head to the chin", 0.10, 0.18},
        {"neck_length", &P::neckLength, "Neck joint (base of the neck) to Head joint", 0.01, 0.12},
        {"shoulder_width", &P::shoulderWidth, "between the shoulder joints (LeftArm, RightArm)", 0.10, 0.35},
        {"hip_width", &P::hipWidth, "between the hip joints (LeftUpLeg, RightUpLeg)", 0.04, 0.20},
        {"leg_length", &P::legLength, "hip joint height above the floor", 0.30, 0.70},
        {"thigh_shin_ratio", &P::thighShinRatio, "hip-to-knee over knee-to-ankle (no unit)", 0, 0},
        {"upper_arm_length", &P::upperArmLength, "shoulder joint to elbow joint", 0.08, 0.30},
        {"forearm_length", &P::forearmLength, "elbow joint to wrist joint", 0.08, 0.30},
        {"hand_length", &P::handLength, "wrist joint to the tip of the middle finger", 0.05, 0.16},
        {"foot_length", &P::footLength, "heel to the tip of the toes", 0.08, 0.22},
        {"torso_depth", &P::torsoDepth, "chest, front to back", 0.07, 0.25},
        {"waist_width", &P::waistWidth, "across the waist", 0.08, 0.35},
        {"pelvis_width", &P::pelvisWidth, "across the hips at their widest", 0.10, 0.40},
        {"neck_girth", &P::neckGirth, "around the neck", 0.12, 0.35},
        {"upper_arm_girth", &P::upperArmGirth, "around the biceps", 0.08, 0.35},
        {"forearm_girth", &P::forearmGirth, "around the forearm at its widest", 0.07, 0.30},
        {"wrist_girth", &P::wristGirth, "around the wrist", 0.05, 0.20},
        {"thigh_girth", &P::thighGirth, "around the top of the thigh", 0.15, 0.50},
        {"calf_girth", &P::calfGirth, "around the calf at its widest", 0.10, 0.40},
        {"ankle_girth", &P::ankleGirth, "around the leg above the ankle bones", 0.07, 0.30},
    };
    return fields;
}

std::optional<std::string> proportionsFault(const AvatarProportions& p) {
    auto range = [](const char* key, double v, double lo, double hi, const std::string& unit)
        -> std::optional<std::string> {
        if (!std::isfinite(v) || v < lo || v > hi) {
            std::ostringstream s;
            s << key << ": " << v << " must be between " << lo << " and " << hi << unit;
            return s.str();
        }
        return std::nullopt;
    };
    if (auto f = range("stature", p.stature, 1.0, 2.5, " m")) return f;
    if (auto f = range("thigh_shin_ratio", p.thighShinRatio, 0.5, 2.0, "")) return f;
    for (const ProportionField& field : proportionFields()) {
        if (field.maxOfStature == 0) continue;  // stature and the ratio, checked above
        const double v = p.*field.member / p.stature;
        if (!std::isfinite(v) || v < field.minOfStature || v > field.maxOfStature) {
            std::ostringstream s;
            s << field.key << ": " << p.*field.member << " m must be between " << field.minOfStature << " and "
              << field.maxOfStature << " of the stature";
            return s.str();
        }
    }
    const double aboveEyes = p.stature - p.eyeHeight;
    if (aboveEyes < 0.3 * p.headHeight || aboveEyes > 0.7 * p.headHeight)
        return "eye_height: the eyes must be between 0.3 and 0.7 of head_height below the top of the head";
    const procedural::BodyLayout layout = procedural::layoutBody(p);
    if (layout.shoulderY - p.legLength < 0.15 * p.stature)
        return "leg_length: leaves less than 0.15 of the stature between the hip joints and the shoulder joints";
    if (p.pelvisWidth < p.hipWidth + 0.04 * p.stature)
        return "pelvis_width: must exceed hip_width by 0.04 of the stature";
    if (p.shoulderWidth < p.neckGirth / 3.14159265358979)
        return "shoulder_width: the shoulder joints would be inside the neck";
    return std::nullopt;
}

AvatarProportions parseProportions(const std::string& text, const std::string& source) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(source + ": not valid JSON: " + e.what());
    }
    auto fail = [&](const std::string& field, const std::string& why) {
        throw InputError(source + ": " + field + ": " + why);
    };
    if (!j.is_object()) fail("(top level)", "not a JSON object");
    for (const auto& item : j.items()) {
        bool known = item.key() == "gender";
        for (const ProportionField& f : proportionFields()) known = known || item.key() == f.key;
        if (!known) fail(item.key(), "not a proportions field (see fitted-avatars make-avatar --help)");
    }

    BodyGender gender = BodyGender::Male;
    if (j.contains("gender")) {
        const auto& g = j["gender"];
        if (!g.is_string() || (g != "male" && g != "female")) fail("gender", "must be \"male\" or \"female\"");
        gender = g == "male" ? BodyGender::Male : BodyGender::Female;
    }
    auto number = [&](const char* key) {
        const auto& v = j[key];
        if (!v.is_number()) fail(key, "not a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "not a finite number");
        return d;
    };
    // The fields left out keep SA's proportions for the gender at the given stature.
    AvatarProportions p = *presetProportions("SA_" + genderName(gender));
    if (j.contains("stature")) {
        const double stature = number("stature");
        if (!(stature >= 1.0 && stature <= 2.5)) fail("stature", "must be between 1.0 and 2.5 m");
        p = standardProportions(gender, stature);
    }
    for (const ProportionField& f : proportionFields())
        if (j.contains(f.key)) p.*f.member = number(f.key);
    if (auto fault = proportionsFault(p)) throw InputError(source + ": " + *fault);
    return p;
}

AvatarProportions readProportions(const std::filesystem::path& path) {
    return parseProportions(readWholeFile(path), path.string());
}

}  // namespace fa
