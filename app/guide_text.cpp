#include "guide_text.h"

namespace fa {

const char* instructionFor(CalibrationStep step, GuideSurface surface) {
    switch (step) {
    case CalibrationStep::TPose:
        return "Face the mirror and stand straight, arms out to the sides, feet a little apart: a T-pose. "
               "Then press a trigger.";
    case CalibrationStep::ArmCircles:
        return "Circle both arms, straight, in big circles: forward, then backward. Keep your body still.";
    case CalibrationStep::HeadRotations:
        return "Keep your body still and turn your head: left and right, up and down, then in circles.";
    case CalibrationStep::LegSwings:
        return "Stand on one leg and swing the other, straight: forward and back, out and in, in circles. "
               "Then the other leg.";
    case CalibrationStep::WalkIn:
        if (surface == GuideSurface::Headset)
            return "Your fitted avatar stands beside you, to your right. Walk into it, stand in its T-pose, and "
                   "press a trigger.";
        return "Your fitted avatar stands at the spot on the top-view screen. Walk into it, stand in its "
               "T-pose, and press a trigger.";
    case CalibrationStep::Done:
        if (surface == GuideSurface::Headset)
            return "Calibrated: this is your body in the mirror. The questionnaire follows on this panel: point a "
                   "controller at an answer and pull the trigger.";
        return "Calibrated: this is your body. Move freely in front of the mirror, then follow the prompts: "
               "touch where they say, then play the basketball game. Close the window to end.";
    }
    return "";
}

const char* instructionFromProfile() {
    return "Your saved profile, no calibration this time: this is your body. Move freely in front of the mirror, "
           "then follow the prompts: touch where they say, then play the basketball game. Close the window to end.";
}

const char* titleFor(CalibrationStep step, GuideSurface surface) {
    // The headset has no exercises yet: calibrated, the questionnaire comes next.
    if (step == CalibrationStep::Done && surface == GuideSurface::Headset) return "Calibrated";
    switch (step) {
    case CalibrationStep::TPose: return "Step 1 of 4: T-pose";
    case CalibrationStep::ArmCircles: return "Step 2 of 4: arm circles";
    case CalibrationStep::HeadRotations: return "Step 2 of 4: head rotations";
    case CalibrationStep::LegSwings: return "Step 2 of 4: leg swings";
    case CalibrationStep::WalkIn: return "Steps 3 and 4: the fitted avatar, walk in";
    case CalibrationStep::Done: return "Embodiment exercises";
    }
    return "";
}

std::vector<GuideProgress> calibrationProgress(const CalibrationFlow& flow, CalibrationStep step) {
    auto progressOf = [](const std::string& label, const SphereCapture& c) {
        return GuideProgress{label, c.progress(), c.missing()};
    };
    std::vector<GuideProgress> out;
    if (step == CalibrationStep::ArmCircles) {
        out.push_back(progressOf("left shoulder", flow.shoulderCapture(true)));
        out.push_back(progressOf("right shoulder", flow.shoulderCapture(false)));
    } else if (step == CalibrationStep::HeadRotations) {
        out.push_back(progressOf("neck", flow.neckCapture()));
    } else if (step == CalibrationStep::LegSwings) {
        out.push_back(progressOf("left hip", flow.hipCapture(true)));
        out.push_back(progressOf("right hip", flow.hipCapture(false)));
    }
    return out;
}

}  // namespace fa
