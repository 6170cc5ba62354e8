#pragma once
// A recording fed to the calibration flow as time passes, in the order session-flow.md fixes:
// the events stamped before a frame come before that frame. `calibrate` plays a whole recording
// at once; a live window plays the same recording up to the clock's time each frame, and both
// reach the same profile because both go through here.
#include <cstddef>

#include "calibration_flow.h"

namespace fa {

class RecordingPlayback {
public:
    // The recording must outlive the playback. The walk-in spot of the metadata is set on the
    // flow (a `walkin_spot` event moves it later).
    RecordingPlayback(const Recording& recording, CalibrationFlow& flow, StepEndView stepEnds = {});

    // Feeds every frame (and the events before it) with time <= `time`, stopping once the flow
    // is done. Returns whether anything was fed.
    bool advanceTo(double time);
    // Past the last frame: the events left over (a `skip` after the last sample).
    void finish();

    bool atEnd() const { return nextFrame_ >= recording_.frames.size(); }
    // The time of the last frame fed (0 before any).
    double time() const { return time_; }
    // How many frames have been fed.
    size_t framesFed() const { return nextFrame_; }

private:
    void feedEvent();
    void reportEnds(double time);

    const Recording& recording_;
    CalibrationFlow& flow_;
    StepEndView stepEnds_;
    CalibrationStep reported_;
    size_t nextFrame_ = 0, nextEvent_ = 0;
    double time_ = 0;
};

}  // namespace fa
