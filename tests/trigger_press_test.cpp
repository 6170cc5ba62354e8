// trigger_press (session-flow.md): a press is a controller's trigger going from 0 on its
// previous row (the previous frame) to 1; first rows, rows after lost tracking, held triggers
// and trackers are not presses.
#include "trigger_press.h"

#include <gtest/gtest.h>

#include <vector>

namespace fa {
namespace {

// Devices 0: hmd, 1 and 2: controllers, 3 to 5: trackers.
const std::vector<RecordedDevice> kDevices{{"hmd", DeviceKind::Hmd},         {"ctrl-l", DeviceKind::Controller},
                                           {"ctrl-r", DeviceKind::Controller}, {"trk-1", DeviceKind::Tracker},
                                           {"trk-2", DeviceKind::Tracker},     {"trk-3", DeviceKind::Tracker}};

struct Row {
    int device;
    bool trigger;
};

Frame frameOf(double time, const std::vector<Row>& rows) {
    Frame f;
    f.time = time;
    for (const Row& r : rows) f.samples.push_back({r.device, Pose{}, r.trigger});
    return f;
}

// Every device present, the controllers' triggers as given.
Frame everyDevice(double time, bool left, bool right) {
    return frameOf(time, {{0, false}, {1, left}, {2, right}, {3, false}, {4, false}, {5, false}});
}

// Feeds the frames in order; the frames at which a press was reported.
std::vector<int> pressesIn(const std::vector<Frame>& frames) {
    TriggerPressDetector detector(static_cast<int>(kDevices.size()));
    std::vector<int> out;
    for (size_t i = 0; i < frames.size(); ++i)
        if (detector.pressedAt(frames[i], kDevices)) out.push_back(static_cast<int>(i));
    return out;
}

using Presses = std::vector<int>;

TEST(TriggerPress, ZeroThenOneOnTheNextFrameIsAPress) {
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), everyDevice(0.011, true, false)}), Presses{1});
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), everyDevice(0.011, false, true)}), Presses{1});
}

TEST(TriggerPress, HeldTriggerIsOnePressAndAReleaseAllowsTheNext) {
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), everyDevice(0.1, true, false), everyDevice(0.2, true, false),
                         everyDevice(0.3, true, false), everyDevice(0.4, false, false), everyDevice(0.5, true, false)}),
              (Presses{1, 5}));
}

TEST(TriggerPress, FirstRowWithTriggerOneIsNoPress) {
    EXPECT_EQ(pressesIn({everyDevice(0.0, true, false), everyDevice(0.1, true, false)}), Presses{});
    // The controller's first row comes later than the others'.
    EXPECT_EQ(pressesIn({frameOf(0.0, {{0, false}, {2, false}}), frameOf(0.1, {{0, false}, {1, true}, {2, false}})}),
              Presses{});
}

TEST(TriggerPress, PressRightAfterLostTrackingIsNoPress) {
    // Frame 1: the left controller has no row. Frame 2: it is back with the trigger down.
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), frameOf(0.1, {{0, false}, {2, false}}),
                         everyDevice(0.2, true, false)}),
              Presses{});
    // Back with the trigger up, then pressed: a press again.
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), frameOf(0.1, {{0, false}, {2, false}}),
                         everyDevice(0.2, false, false), everyDevice(0.3, true, false)}),
              Presses{3});
}

TEST(TriggerPress, OtherControllerLosingTrackingDoesNotHideAPress) {
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), frameOf(0.1, {{0, false}, {1, true}})}), Presses{1});
}

TEST(TriggerPress, BothControllersInTheSameFrameIsOnePress) {
    EXPECT_EQ(pressesIn({everyDevice(0.0, false, false), everyDevice(0.1, true, true)}), Presses{1});
}

TEST(TriggerPress, TrackerAndHmdRowsAreIgnored) {
    // Trackers and the HMD have no trigger; a file that sets one anyway makes no press.
    EXPECT_EQ(pressesIn({frameOf(0.0, {{0, false}, {3, false}, {4, false}, {5, false}}),
                         frameOf(0.1, {{0, true}, {3, true}, {4, true}, {5, true}})}),
              Presses{});
}

TEST(TriggerPress, RowOrderWithinAFrameDoesNotMatter) {
    EXPECT_EQ(pressesIn({frameOf(0.0, {{5, false}, {2, false}, {1, false}, {0, false}}),
                         frameOf(0.1, {{2, true}, {5, false}, {0, false}, {1, false}})}),
              Presses{1});
}

}  // namespace
}  // namespace fa
