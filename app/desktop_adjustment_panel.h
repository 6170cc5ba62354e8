#pragma once
// The guide panel's "Fine adjustment" section once calibrated (profile_adjustment.h): a slider
// for each length step 3 fits the avatar to and for the head centre, each within its bound,
// Reset and Save. The section knows nothing of the session: it shows a FineAdjustmentView and
// says what the mouse changed; the session refits the avatar and saves.
#include <optional>
#include <string>

#include "profile.h"

namespace fa {

struct FineAdjustmentView {
    AdjustmentChange change;  // now, from what calibration measured
    Measurements measured;    // what calibration measured: the sliders' bounds and the values shown
    std::string note;         // the last save's words ("saved to ..."), or a refusal
};

struct FineAdjustmentInput {
    std::optional<AdjustmentChange> changed;  // a slider moved or Reset pressed: the new change
    bool save = false;                        // Save pressed
};

// Inside an ImGui window (the guide panel), at the cursor. Slider values are in centimetres;
// the change given back is in metres, within lengthChangeBound of each length.
FineAdjustmentInput drawFineAdjustment(const FineAdjustmentView& view);

}  // namespace fa
