#pragma once
// The guide's words for each calibration step, one source for every surface that shows them:
// the desktop window's guide panel (desktop_session_state.cpp) and the headset's in-scene
// panel (xr_questionnaire.cpp).
#include <vector>

#include "calibration_flow.h"
#include "desktop_panel.h"

namespace fa {

enum class GuideSurface { Window, Headset };

// "Step 2 of 4: arm circles".
const char* titleFor(CalibrationStep step, GuideSurface surface = GuideSurface::Window);
// What to do, in a sentence or two. The walk-in's and the calibrated one's differ: the window
// shows the avatar's spot on its top-view screen and the exercises follow there; the headset
// has no top-view screen, and its questionnaire follows on the panel.
const char* instructionFor(CalibrationStep step, GuideSurface surface = GuideSurface::Window);
// The window's words in place of the calibrated one's when the session began from a saved
// profile (`session --profile`): the same exercises, nothing calibrated.
const char* instructionFromProfile();
// Step 2's captures, each with its label, how far it is and what is still missing.
std::vector<GuideProgress> calibrationProgress(const CalibrationFlow& flow, CalibrationStep step);

}  // namespace fa
