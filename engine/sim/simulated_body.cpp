#include "simulated_body.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "error.h"

namespace fa {

SimulatedBody scaledStandardBody(double eyeHeight) {
    const SimulatedBody standard;
    const double s = eyeHeight / standard.eyeHeight;
    SimulatedBody b = standard;
    b.eyeHeight *= s; b.neckBelowEyes *= s; b.neckBehindEyes *= s; b.shoulderHeight *= s;
    b.shoulderWidth *= s; b.armLengthLeft *= s; b.armLengthRight *= s; b.hipHeight *= s;
    b.hipWidth *= s; b.kneeHeight *= s; b.ankleHeight *= s; b.footLength *= s;
    b.rootTracker *= s; b.footTracker *= s; b.shoulderRise *= s;
    // Devices keep their size: the wrist offset is the controller's, not the body's.
    return b;
}

namespace {

void check(bool ok, const std::string& source, const std::string& field, const std::string& why) {
    if (!ok) throw InputError(source + ": " + field + ": " + why);
}

}  // namespace

SimulatedBody parseSimulatedBody(const std::string& text, const std::string& source) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(source + ": not valid JSON: " + e.what());
    }
    check(j.is_object(), source, "(top level)", "not a JSON object");
    SimulatedBody b;
    auto number = [&](const char* key, double& out) {
        if (!j.contains(key)) return;
        check(j[key].is_number(), source, key, "not a number");
        out = j[key].get<double>();
        check(std::isfinite(out), source, key, "not a finite number");
    };
    auto vector = [&](const char* key, Vec3& out) {
        if (!j.contains(key)) return;
        const auto& a = j[key];
        check(a.is_array() && a.size() == 3, source, key, "not an array of 3 numbers");
        for (int i = 0; i < 3; ++i) {
            check(a[i].is_number(), source, key, "not an array of 3 numbers");
            out[i] = a[i].get<double>();
            check(std::isfinite(out[i]), source, key, "not a finite number");
        }
    };
    number("eye_height", b.eyeHeight);
    if (j.contains("eye_height")) b = scaledStandardBody(b.eyeHeight);  // other fields default to scale
    number("neck_below_eyes", b.neckBelowEyes);
    number("neck_behind_eyes", b.neckBehindEyes);
    number("shoulder_height", b.shoulderHeight);
    number("shoulder_width", b.shoulderWidth);
    number("arm_length_left", b.armLengthLeft);
    number("arm_length_right", b.armLengthRight);
    number("upper_arm_ratio", b.upperArmRatio);
    number("hip_height", b.hipHeight);
    number("hip_width", b.hipWidth);
    number("knee_height", b.kneeHeight);
    number("ankle_height", b.ankleHeight);
    number("foot_length", b.footLength);
    number("shoulder_rise", b.shoulderRise);
    vector("root_tracker", b.rootTracker);
    vector("foot_tracker", b.footTracker);
    vector("wrist_offset", b.wristOffset);

    // A body that cannot stand: refuse rather than simulate nonsense.
    check(b.eyeHeight > 0.5 && b.eyeHeight < 2.5, source, "eye_height", "must be between 0.5 and 2.5 m");
    check(b.ankleHeight > 0 && b.kneeHeight > b.ankleHeight && b.hipHeight > b.kneeHeight, source,
          "hip_height", "needs eye > shoulder > hip > knee > ankle > 0");
    check(b.shoulderHeight > b.hipHeight + 0.1 && b.shoulderHeight < b.eyeHeight - 0.05, source,
          "shoulder_height", "must be above the hips and below the eyes");
    check(b.eyeHeight - b.neckBelowEyes > b.shoulderHeight, source, "neck_below_eyes",
          "puts the neck below the shoulders");
    check(b.shoulderWidth > 0.05, source, "shoulder_width", "must be above 5 cm");
    check(b.hipWidth > 0.03, source, "hip_width", "must be above 3 cm");
    check(b.armLengthLeft > 0.1, source, "arm_length_left", "must be above 10 cm");
    check(b.armLengthRight > 0.1, source, "arm_length_right", "must be above 10 cm");
    check(b.upperArmRatio > 0.2 && b.upperArmRatio < 0.8, source, "upper_arm_ratio", "must be between 0.2 and 0.8");
    check(b.footLength > 0.05, source, "foot_length", "must be above 5 cm");
    check(b.shoulderRise >= 0 && b.shoulderRise < 0.1, source, "shoulder_rise", "must be between 0 and 10 cm");
    return b;
}

SimulatedBody readSimulatedBody(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read '" + path.string() + "'");
    std::stringstream text;
    text << in.rdbuf();
    return parseSimulatedBody(text.str(), path.string());
}

}  // namespace fa
