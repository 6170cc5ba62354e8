#include "plausibility.h"

#include <algorithm>
#include <cmath>

#include "text.h"

namespace fa {

namespace {

constexpr const char* kTPose = "1, T-pose";
constexpr const char* kArmCircles = "2a, arm circles";
constexpr const char* kHeadRotations = "2b, head rotations";
constexpr const char* kLegSwings = "2c, leg swings";

constexpr double kFootTrackerLowest = 0.02, kFootTrackerHighest = 0.30, kFeetDiffer = 0.06;

// The warnings found so far, each with its step's label and number.
struct Warnings {
    std::vector<PlausibilityWarning> out;
    void operator()(const char* field, std::string message, const char* step) {
        const std::string label = step;
        out.push_back({field, std::move(message), label, label.substr(0, label.find(','))});
    }
};

void checkFloor(const Measurements& m, Warnings& warn) {
    // The floor (users' complaint 3 in PRIOR-ART.md): every height is measured from the
    // runtime's floor, so a floor set a few centimetres wrong in the room setup makes the eye
    // height, the scale and the legs wrong with it. The foot trackers show it: strapped on a
    // foot or an ankle their origins sit 3 to 20 cm above the ground when the user stands, never
    // below it. A small error hides inside that range; a large one does not.
    const double feet[2] = {m.leftFootHeight, m.rightFootHeight};
    const double lowest = std::min(feet[0], feet[1]), highest = std::max(feet[0], feet[1]);
    const char* lowField = feet[0] <= feet[1] ? "measurements.left_foot_height" : "measurements.right_foot_height";
    const char* highField = feet[0] >= feet[1] ? "measurements.left_foot_height" : "measurements.right_foot_height";
    if (lowest < kFootTrackerLowest)
        warn(lowField, formatText("a foot tracker is %s above the floor in the T-pose (a tracker on a foot sits at "
                                  "least %s up): the runtime's floor is probably too high; set the floor in its "
                                  "room setup first",
                                  centimetres(lowest).c_str(), centimetres(kFootTrackerLowest).c_str()),
             kTPose);
    else if (highest > kFootTrackerHighest)
        warn(highField, formatText("a foot tracker is %s above the floor in the T-pose (over %s): the runtime's floor "
                                   "is probably too low (set it in its room setup first), or the tracker is strapped "
                                   "above the ankle",
                                   centimetres(highest).c_str(), centimetres(kFootTrackerHighest).c_str()),
             kTPose);
    if (highest - lowest > kFeetDiffer)
        warn(highField, formatText("the foot trackers' heights differ by %s in the T-pose (more than %s): a foot was "
                                   "lifted, or the straps sit differently",
                                   centimetres(highest - lowest).c_str(), centimetres(kFeetDiffer).c_str()),
             kTPose);
}

// The arms' lengths and the shoulders' fits and width, from the arm circles.
void checkArms(const Profile& p, double stature, Warnings& warn) {
    const Measurements& m = p.measurements;
    const double arms[2] = {m.armLengthLeft, m.armLengthRight};
    const char* armFields[2] = {"measurements.arm_length_left", "measurements.arm_length_right"};
    for (int s = 0; s < 2; ++s) {
        const char* side = s ? "right" : "left";
        if (arms[s] > stature)
            warn(armFields[s], formatText("%s arm %s is longer than the user is tall (about %s)", side,
                                          centimetres(arms[s]).c_str(), centimetres(stature).c_str()),
                 kArmCircles);
        else if (arms[s] < 0.2 * stature)
            warn(armFields[s], formatText("%s arm %s is shorter than a fifth of the user's height", side,
                                          centimetres(arms[s]).c_str()),
                 kArmCircles);
    }
    for (FitName shoulder : {FitName::LeftShoulder, FitName::RightShoulder}) {
        const auto& fit = p.fit[static_cast<int>(shoulder)];
        if (fit && fit->unfinished)
            warn(shoulder == FitName::LeftShoulder ? "fit.left_shoulder" : "fit.right_shoulder",
                 formatText("the arm circles stopped before the %s shoulder converged (%s): its centre may be "
                            "centimetres off along the arm",
                            shoulder == FitName::LeftShoulder ? "left" : "right", fit->unfinished->c_str()),
                 kArmCircles);
    }
    if (std::abs(m.armLengthLeft - m.armLengthRight) > 0.08)
        warn("measurements.arm_length_left",
             "the arms differ by " + centimetres(std::abs(m.armLengthLeft - m.armLengthRight)) +
                 " (more than 8 cm): one arm was probably bent while circling",
             kArmCircles);
    if (m.shoulderWidth > m.armLengthLeft + m.armLengthRight)
        warn("measurements.shoulder_width",
             "shoulders " + centimetres(m.shoulderWidth) + " apart are wider than both arms together (" +
                 centimetres(m.armLengthLeft + m.armLengthRight) + ")",
             kArmCircles);
    else if (m.shoulderWidth < 0.08 * stature || m.shoulderWidth > 0.35 * stature)
        warn("measurements.shoulder_width",
             "shoulders " + centimetres(m.shoulderWidth) + " apart are outside 8-35 % of the user's height", kArmCircles);
}

// The neck's fit and length, from the head rotations.
void checkNeck(const Profile& p, Warnings& warn) {
    const Measurements& m = p.measurements;
    // The neck sphere's radius is the HMD's distance from the neck's centre of rotation: about
    // 14 cm on an adult. A head that did not turn leaves a tiny cap and a wild radius.
    if (const auto& neck = p.fit[static_cast<int>(FitName::Neck)]) {
        if (neck->radius < 0.05 || neck->radius > 0.35)
            warn("fit.neck", "the head's centre of rotation is " + centimetres(neck->radius) +
                                 " from the headset (expected 5-35 cm): the head did not turn enough",
                 kHeadRotations);
    } else {
        warn("fit.neck", "head rotations were skipped: the neck and head centre are the documented defaults",
             kHeadRotations);
    }
    if (!(m.neckLength > 0.0 && m.neckLength < 0.3))
        warn("measurements.neck_length", "neck length " + centimetres(m.neckLength) + " is outside 0-30 cm",
             kHeadRotations);
}

}  // namespace

std::vector<PlausibilityWarning> checkPlausibility(const Profile& p) {
    Warnings warn;
    const Measurements& m = p.measurements;
    const double stature = m.eyeHeight / 0.936;
    if (!(m.eyeHeight > 0.8 && m.eyeHeight < 2.4))
        warn("measurements.eye_height", "eye height " + centimetres(m.eyeHeight) + " is outside 80-240 cm", kTPose);

    checkFloor(m, warn);
    checkArms(p, stature, warn);
    checkNeck(p, warn);
    if (!(m.torsoLength > 0.1 * stature && m.torsoLength < 0.5 * stature))
        warn("measurements.torso_length",
             "torso length " + centimetres(m.torsoLength) + " is outside 10-50 % of the user's height", kArmCircles);
    if (p.hips && std::abs(p.hips->leftLegLength - p.hips->rightLegLength) > 0.05)
        warn("hips", "the legs differ by " + centimetres(std::abs(p.hips->leftLegLength - p.hips->rightLegLength)) +
                         " (more than 5 cm): a knee was probably bent while swinging",
             kLegSwings);
    for (FitName hip : {FitName::LeftHip, FitName::RightHip}) {
        const auto& fit = p.fit[static_cast<int>(hip)];
        if (fit && fit->unfinished)
            warn(hip == FitName::LeftHip ? "fit.left_hip" : "fit.right_hip",
                 formatText("the leg swings ended before the %s hip converged (%s): its best fit was taken instead "
                            "of L_leg or the other hip mirrored, its centre known to +-%s",
                            hip == FitName::LeftHip ? "left" : "right", fit->unfinished->c_str(),
                            fit->centreUncertainty ? centimetres(*fit->centreUncertainty).c_str() : "an unknown error"),
                 kLegSwings);
    }
    return warn.out;
}

std::string warningLine(const PlausibilityWarning& w, const std::string& profilePath) {
    // A path with blanks is quoted so the command can be pasted as it is.
    const bool quote = profilePath.find_first_of(" \t'\"") != std::string::npos;
    const std::string path = quote ? "'" + profilePath + "'" : profilePath;
    return formatText("warning: %s (%s); repeat step %s: fitted-avatars session --profile %s --redo %s",
                      w.message.c_str(), w.measurement.c_str(), w.repeatStep.c_str(), path.c_str(), w.redoStep.c_str());
}

}  // namespace fa
