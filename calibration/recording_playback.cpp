#include "recording_playback.h"

#include <cstdio>

namespace fa {

RecordingPlayback::RecordingPlayback(const Recording& recording, CalibrationFlow& flow, StepEndView stepEnds)
    : recording_(recording), flow_(flow), stepEnds_(std::move(stepEnds)), reported_(flow.step()) {
    // The spot of the metadata holds until a `walkin_spot` event moves it (Recording::walkinSpot
    // is already the last event's, which would be wrong for a press before that event).
    WalkinSpot spot;
    for (const auto& [key, value] : recording.metadata)
        if (key == "walkin_spot") std::sscanf(value.c_str(), "%lf,%lf,%lf", &spot.x, &spot.z, &spot.yawDeg);
    flow_.setWalkinSpot(spot);
}

void RecordingPlayback::reportEnds(double time) {
    for (; reported_ < flow_.step(); reported_ = static_cast<CalibrationStep>(static_cast<int>(reported_) + 1))
        if (stepEnds_) stepEnds_(reported_, time, flow_);
}

void RecordingPlayback::feedEvent() {
    const RecordingEvent& e = recording_.events[nextEvent_++];
    flow_.addEvent(e);
    reportEnds(e.time);
}

bool RecordingPlayback::advanceTo(double time) {
    bool fed = false;
    while (!flow_.done() && nextFrame_ < recording_.frames.size() && recording_.frames[nextFrame_].time <= time) {
        const Frame& frame = recording_.frames[nextFrame_++];
        while (nextEvent_ < recording_.events.size() && recording_.events[nextEvent_].time < frame.time) feedEvent();
        flow_.addFrame(frame);
        time_ = frame.time;
        reportEnds(frame.time);
        fed = true;
    }
    return fed;
}

void RecordingPlayback::finish() {
    while (!flow_.done() && nextEvent_ < recording_.events.size()) feedEvent();
}

}  // namespace fa
