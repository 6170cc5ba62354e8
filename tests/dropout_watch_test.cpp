// The session's dropout rule (app/dropout_watch.h) on its own: when it pauses, whom it names
// and how, when it resumes, and the events it hands the session.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "dropout_watch.h"

namespace fa {
namespace {

const std::vector<RecordedDevice> kDevices = {{"hmd-1", DeviceKind::Hmd},
                                              {"wand-L", DeviceKind::Controller},
                                              {"wand-R", DeviceKind::Controller},
                                              {"puck-A", DeviceKind::Tracker},
                                              {"puck-B", DeviceKind::Tracker},
                                              {"puck-C", DeviceKind::Tracker}};

// Step 1's roles: the devices in kDevices' order are head, left hand, right hand, root, feet.
TrackerIdentification rolesInOrder() {
    TrackerIdentification id;
    for (int part = 0; part < kBodyPartCount; ++part) id.device[part] = part;
    return id;
}

// Every device but `missing` reports at 90 Hz from 0 to `until`; returns the events and lines.
struct Played {
    std::vector<RecordingEvent> events;
    std::vector<std::string> said;
};
Played play(DropoutWatch& watch, double from, double until, const std::vector<int>& missing,
         const std::optional<TrackerIdentification>& roles) {
    Played r;
    for (int k = 0; from + k / 90.0 <= until; ++k) {
        const double t = from + k / 90.0;
        for (int d = 0; d < 6; ++d)
            if (std::find(missing.begin(), missing.end(), d) == missing.end()) watch.seen(d, t);
        if (auto e = watch.check(t, kDevices, roles, [&](const std::string& line) { r.said.push_back(line); }))
            r.events.push_back(*e);
    }
    return r;
}

TEST(DropoutWatch, ShortDropoutsDoNotPause) {
    DropoutWatch watch(6, kDropoutSeconds);
    // Five samples (55 ms) missing, the simulated user's longest, then back.
    Played r = play(watch, 0.0, 1.0, {}, std::nullopt);
    Played gap = play(watch, 1.0 + 1 / 90.0, 1.0 + 5 / 90.0, {2}, std::nullopt);
    Played after = play(watch, 1.0 + 6 / 90.0, 2.0, {}, std::nullopt);
    EXPECT_TRUE(r.events.empty() && gap.events.empty() && after.events.empty());
    EXPECT_FALSE(watch.paused());
    EXPECT_EQ(watch.pauses(), 0);
}

TEST(DropoutWatch, ADeviceGoneLongerThanTheRulePausesOnceAndResumesWhenBack) {
    DropoutWatch watch(6, kDropoutSeconds);
    play(watch, 0.0, 1.0, {}, rolesInOrder());
    Played gone = play(watch, 1.0 + 1 / 90.0, 2.5, {1}, rolesInOrder());
    ASSERT_EQ(gone.events.size(), 1u) << "one pause, however long the device is gone";
    EXPECT_EQ(gone.events[0].name, "pause");
    EXPECT_EQ(gone.events[0].args, "the left controller (wand-L) not tracked");
    // The first sample more than 0.25 s after the last one seen at 1.0 s.
    EXPECT_NEAR(gone.events[0].time, 1.0 + 23 / 90.0, 1e-9);
    ASSERT_EQ(gone.said.size(), 1u);
    EXPECT_EQ(gone.said[0].rfind("session paused at 1.26 s: the left controller (wand-L) is not tracked; waiting for it", 0),
              0u)
        << gone.said[0];
    EXPECT_TRUE(watch.paused());
    EXPECT_EQ(watch.pausedFor(), "the left controller (wand-L)");

    Played back = play(watch, 2.5 + 1 / 90.0, 3.0, {}, rolesInOrder());
    ASSERT_EQ(back.events.size(), 1u);
    EXPECT_EQ(back.events[0].name, "resume");
    EXPECT_NEAR(back.events[0].time, 2.5 + 1 / 90.0, 1e-9);
    EXPECT_FALSE(watch.paused());
    EXPECT_EQ(watch.pauses(), 1);
    EXPECT_NEAR(watch.pausedSeconds(), (2.5 + 1 / 90.0) - (1.0 + 23 / 90.0), 1e-9);
}

// Before step 1 there are no roles: devices are named by kind; two at once are both named.
TEST(DropoutWatch, BeforeRolesDevicesAreNamedByKindAndTogether) {
    DropoutWatch watch(6, kDropoutSeconds);
    play(watch, 0.0, 0.5, {}, std::nullopt);
    Played gone = play(watch, 0.5 + 1 / 90.0, 1.5, {0, 4}, std::nullopt);
    ASSERT_EQ(gone.events.size(), 1u);
    EXPECT_EQ(gone.events[0].args, "the headset (hmd-1), a tracker (puck-B) not tracked");
    ASSERT_EQ(gone.said.size(), 1u);
    EXPECT_NE(gone.said[0].find("are not tracked; waiting for them"), std::string::npos) << gone.said[0];
    // One of the two back is not enough.
    Played half = play(watch, 1.5 + 1 / 90.0, 2.0, {4}, std::nullopt);
    EXPECT_TRUE(half.events.empty());
    EXPECT_TRUE(watch.paused());
}

// A device that never reports counts as seen at the start, so it pauses the session too.
TEST(DropoutWatch, ADeviceNeverSeenPausesAfterTheRule) {
    DropoutWatch watch(6, kDropoutSeconds);
    Played r = play(watch, 0.0, 1.0, {5}, std::nullopt);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].args, "a tracker (puck-C) not tracked");
    EXPECT_NEAR(r.events[0].time, 23 / 90.0, 1e-9);
}

}  // namespace
}  // namespace fa
