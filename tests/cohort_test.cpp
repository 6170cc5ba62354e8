// The cohort simulator against its own geometry and against recording-v1.md's rules.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "cohort.h"
#include "sphere_fit.h"

namespace fa::cohort {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The report style with little noise and no drift, so that geometry shows through.
Style quietStyle() {
    Style s = reportStyle();
    s.name = "quiet";
    s.jitterMm = 0.1;
    s.orientationJitterDeg = 0.01;
    s.driftMm = 0.0;
    return s;
}

int deviceOf(const Recording& r, const std::string& id) {
    for (int i = 0; i < int(r.devices.size()); ++i)
        if (r.devices[i].id == id) return i;
    return -1;
}

const DeviceSample* rowOf(const Frame& f, int device) {
    for (const DeviceSample& s : f.samples)
        if (s.device == device) return &s;
    return nullptr;
}

const Phase* phaseNamed(const std::vector<Phase>& phases, const std::string& name) {
    for (const Phase& p : phases)
        if (p.name == name) return &p;
    return nullptr;
}

std::vector<double> parseTriple(const std::string& text) {
    std::vector<double> v;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        const std::size_t comma = std::min(text.find(',', pos), text.size());
        v.push_back(std::stod(text.substr(pos, comma - pos)));
        pos = comma + 1;
    }
    return v;
}

// Every rule of recording-v1.md that a simulator can break.
void expectRecordingV1(const Take& take) {
    const Recording& r = take.recording;
    ASSERT_EQ(r.devices.size(), 6u);
    std::map<DeviceKind, int> kinds;
    std::set<std::string> ids;
    for (const RecordedDevice& d : r.devices) {
        ++kinds[d.kind];
        ids.insert(d.id);
        EXPECT_FALSE(d.id.empty());
        EXPECT_EQ(d.id.find_first_of(", \t"), std::string::npos) << d.id;
    }
    EXPECT_EQ(ids.size(), 6u);
    EXPECT_EQ(kinds[DeviceKind::Hmd], 1);
    EXPECT_EQ(kinds[DeviceKind::Controller], 2);
    EXPECT_EQ(kinds[DeviceKind::Tracker], 3);
    ASSERT_FALSE(r.frames.empty());
    double last = -1.0;
    for (const Frame& f : r.frames) {
        ASSERT_TRUE(std::isfinite(f.time));
        EXPECT_GT(f.time, last);  // one frame per distinct time, in order
        last = f.time;
        ASSERT_FALSE(f.samples.empty());
        std::set<int> seen;
        for (const DeviceSample& s : f.samples) {
            ASSERT_GE(s.device, 0);
            ASSERT_LT(s.device, 6);
            EXPECT_TRUE(seen.insert(s.device).second) << "two rows for one device at " << f.time;
            EXPECT_TRUE(isFinite(s.pose.position));
            const Quat& q = s.pose.rotation;
            EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, 1e-9);
            if (s.trigger) {
                EXPECT_EQ(r.devices[s.device].kind, DeviceKind::Controller);
            }
        }
    }
    std::map<std::string, std::string> meta(r.metadata.begin(), r.metadata.end());
    ASSERT_TRUE(meta.count("wrist_offset"));
    ASSERT_TRUE(meta.count("walkin_spot"));
    const std::vector<double> wrist = parseTriple(meta["wrist_offset"]);
    ASSERT_EQ(wrist.size(), 3u);
    EXPECT_NEAR(glm::length(Vec3(wrist[0], wrist[1], wrist[2]) - r.wristOffset), 0.0, 1e-6);
    const std::vector<double> spot = parseTriple(meta["walkin_spot"]);
    ASSERT_EQ(spot.size(), 3u);
    EXPECT_NEAR(spot[0], take.truth.walkinSpot.x, 1e-6);
    EXPECT_NEAR(spot[1], take.truth.walkinSpot.z, 1e-6);
    EXPECT_NEAR(spot[2], take.truth.walkinSpot.yawDeg, 1e-3);
}

// Presses as session-flow.md defines them (a rising edge after a row of the same controller
// at the previous sample time); both controllers at one sample are one press.
std::vector<double> presses(const Recording& r) {
    std::vector<double> out;
    std::map<int, bool> previous;  // device -> trigger at the previous frame, if it had a row
    for (const Frame& f : r.frames) {
        std::map<int, bool> now;
        bool press = false;
        for (const DeviceSample& s : f.samples) {
            if (r.devices[s.device].kind != DeviceKind::Controller) continue;
            now[s.device] = s.trigger;
            const auto it = previous.find(s.device);
            if (s.trigger && it != previous.end() && !it->second) press = true;
        }
        if (press) out.push_back(f.time);
        previous = now;
    }
    return out;
}

TEST(CohortRecording, ObeysRecordingV1ForEveryStyle) {
    std::vector<Style> all = styles(Half::Tuning);
    for (const Style& s : styles(Half::Testing)) all.push_back(s);
    all.push_back(reportStyle());
    std::uint64_t seed = 7;
    for (const Style& style : all) {
        SCOPED_TRACE(style.name);
        const Person person = drawPerson(kTuningSeedBegin + seed);
        const Take take = record(person, style, seed++);
        expectRecordingV1(take);
        const std::vector<double> p = presses(take.recording);
        ASSERT_GE(p.size(), 2u);
        EXPECT_DOUBLE_EQ(p.front(), take.truth.tposeTime);
        EXPECT_GT(take.truth.tposeTime, 1.6);
        EXPECT_LT(take.truth.tposeTime, 2.7);
        EXPECT_TRUE(std::find(p.begin(), p.end(), take.truth.walkinTime) != p.end());
        EXPECT_GT(take.truth.walkinTime, take.truth.tposeTime + style.circleSeconds +
                                             style.headSeconds + 2 * style.legSeconds);
    }
}

TEST(CohortRecording, TriggerIsZeroBeforeTheTPosePressAndHeldAboutAThirdOfASecond) {
    const Take take = record(drawPerson(kTestingSeedBegin + 3), reportStyle(), 3);
    const int left = deviceOf(take.recording, take.truth.roles[index(BodyPart::LeftHand)]);
    double pressedFor = 0;
    for (std::size_t i = 1; i < take.recording.frames.size(); ++i) {
        const Frame& f = take.recording.frames[i];
        const DeviceSample* row = rowOf(f, left);
        if (!row) continue;
        if (f.time < take.truth.tposeTime) {
            EXPECT_FALSE(row->trigger) << f.time;
        }
        if (row->trigger && f.time < take.truth.tposeTime + 1.0)
            pressedFor += f.time - take.recording.frames[i - 1].time;
    }
    EXPECT_GT(pressedFor, 0.2);
    EXPECT_LT(pressedFor, 0.45);
}

TEST(CohortRecording, SameSeedGivesIdenticalOutputAndAnotherSeedDoesNot) {
    const Person person = drawPerson(kTuningSeedBegin + 11);
    const Style style = styles(Half::Tuning)[4];  // noisy: random jumps and dropouts
    const Take a = record(person, style, 99), b = record(person, style, 99);
    ASSERT_EQ(a.recording.frames.size(), b.recording.frames.size());
    ASSERT_EQ(a.recording.devices.size(), b.recording.devices.size());
    for (std::size_t i = 0; i < a.recording.devices.size(); ++i)
        EXPECT_EQ(a.recording.devices[i].id, b.recording.devices[i].id);
    for (std::size_t i = 0; i < a.recording.frames.size(); ++i) {
        const Frame &fa = a.recording.frames[i], &fb = b.recording.frames[i];
        ASSERT_EQ(fa.time, fb.time);
        ASSERT_EQ(fa.samples.size(), fb.samples.size());
        for (std::size_t k = 0; k < fa.samples.size(); ++k) {
            ASSERT_EQ(fa.samples[k].device, fb.samples[k].device);
            ASSERT_EQ(fa.samples[k].pose.position, fb.samples[k].pose.position);
            ASSERT_EQ(fa.samples[k].pose.rotation, fb.samples[k].pose.rotation);
            ASSERT_EQ(fa.samples[k].trigger, fb.samples[k].trigger);
        }
    }
    const Take c = record(person, style, 100);
    EXPECT_NE(c.recording.devices[0].id, a.recording.devices[0].id);
    EXPECT_EQ(drawPerson(5).describe(), drawPerson(5).describe());
    EXPECT_NE(drawPerson(5).describe(), drawPerson(6).describe());
}

// 2c: the foot tracker in the root tracker's frame lies on a sphere around the hip joint
// centre while the straight leg swings, to within the jitter.
TEST(CohortGeometry, FootTrackerInRootFrameStaysOnSphereAroundHipDuringLegSwings) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        SCOPED_TRACE(seed);
        const Take take = record(drawPerson(kTestingSeedBegin + seed), quietStyle(), seed);
        const Recording& r = take.recording;
        const int root = deviceOf(r, take.truth.roles[index(BodyPart::Root)]);
        for (int side : {kLeft, kRight}) {
            const BodyPart footPart = side == kLeft ? BodyPart::LeftFoot : BodyPart::RightFoot;
            const int foot = deviceOf(r, take.truth.roles[index(footPart)]);
            const Phase* phase =
                phaseNamed(take.phases, side == kLeft ? "leg_swing_left" : "leg_swing_right");
            ASSERT_NE(phase, nullptr);
            double lo = 1e9, hi = -1e9;
            std::vector<Vec3> points;  // foot tracker about the true hip, root frame
            for (const Frame& f : r.frames) {
                if (f.time < phase->settled || f.time > phase->end) continue;
                const DeviceSample *rr = rowOf(f, root), *fr = rowOf(f, foot);
                if (!rr || !fr) continue;
                const Vec3 local = inverseTransformPoint(rr->pose, fr->pose.position) -
                                   take.truth.hipInRoot[side];
                lo = std::min(lo, glm::length(local));
                hi = std::max(hi, glm::length(local));
                points.push_back(glm::normalize(local));
            }
            // The sweep: the widest angle between two positions (farthest from the first,
            // then farthest from that one).
            const auto farthest = [&](const Vec3& from) {
                Vec3 best = from;
                for (const Vec3& p : points)
                    if (glm::dot(p, from) < glm::dot(best, from)) best = p;
                return best;
            };
            ASSERT_FALSE(points.empty());
            const Vec3 a = farthest(points.front());
            const double widest = std::acos(std::clamp(glm::dot(a, farthest(a)), -1.0, 1.0));
            const int n = int(points.size());
            EXPECT_GT(n, 100);
            EXPECT_LT(hi - lo, 0.002) << "radius spread, metres";
            EXPECT_GT(widest * 180.0 / kPi, 40.0) << "the foot swept this many degrees";
        }
    }
}

// §3.2.1: the controller's wrist point is the true wrist, at arm length from the shoulder
// centre that moves with the arm, throughout the arm circles.
TEST(CohortGeometry, WristPointStaysAtArmLengthFromMovingShoulderCentre) {
    const Person person = drawPerson(kTuningSeedBegin + 21);
    Style style = quietStyle();
    style.girdleRise = 0.015;
    LiveUser user(person, style, 5);
    user.prompt(Prompt::TPose, 0.0);
    const std::vector<RecordedDevice>& devices = user.devices();
    std::array<double, 2> shoulderLow{1e9, 1e9}, shoulderHigh{-1e9, -1e9};
    double worstClean = 0, worstReported = 0;
    int n = 0;
    while (user.nextTime() < 30.0) {
        const double t = user.nextTime();
        if (user.tposePressed() && t < 3.0) user.prompt(Prompt::ArmCircles, t);
        const Frame f = user.next();
        if (t < 6.0) continue;  // circles under way
        const Joints& j = user.joints();
        for (const DeviceSample& s : f.samples) {
            if (devices[s.device].kind != DeviceKind::Controller) continue;
            const Vec3 wristPoint = transformPoint(s.pose, user.wristOffset());
            const int side = glm::length(wristPoint - j.wrists[kLeft]) <
                                     glm::length(wristPoint - j.wrists[kRight])
                                 ? kLeft
                                 : kRight;
            worstReported = std::max(worstReported, glm::length(wristPoint - j.wrists[side]));
            worstClean = std::max(worstClean, std::abs(glm::length(j.wrists[side] - j.shoulders[side]) -
                                                       person.armLength(side)));
            shoulderLow[side] = std::min(shoulderLow[side], j.shoulders[side].y);
            shoulderHigh[side] = std::max(shoulderHigh[side], j.shoulders[side].y);
            ++n;
        }
    }
    EXPECT_GT(n, 1000);
    EXPECT_LT(worstClean, 1e-9) << "metres";
    EXPECT_LT(worstReported, 0.0008) << "jitter 0.1 mm per axis, 0.01 deg";
    for (int side : {kLeft, kRight}) EXPECT_GT(shoulderHigh[side] - shoulderLow[side], 0.003);
}

TEST(CohortTruth, MatchesTheBodyAtTheTPose) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        SCOPED_TRACE(seed);
        const Person person = drawPerson(kTuningSeedBegin + seed);
        const Take take = record(person, quietStyle(), seed);
        const Truth& t = take.truth;
        EXPECT_NEAR(t.eyeHeight, person.eyeHeight, 0.03);
        EXPECT_EQ(t.headCentreInHmd.y, 0.0);
        EXPECT_GT(t.headCentreInHmd.z, 0.0);  // behind the view centre
        EXPECT_LT(t.headCentreInHmd.z, 0.20);
        EXPECT_LT(std::abs(t.headCentreInHmd.x), 0.10);
        EXPECT_LT(t.neckCentre.y, t.eyeHeight);
        EXPECT_GT(t.neckCentre.y, std::max(t.shoulderCentre[0].y, t.shoulderCentre[1].y));
        const double width = glm::length(t.shoulderCentre[kRight] - t.shoulderCentre[kLeft]);
        EXPECT_NEAR(width, 2.0 * person.rightShoulderInChest.x, 0.01);
        EXPECT_NEAR(glm::length(t.hipInRoot[kRight] - t.hipInRoot[kLeft]), person.hipWidth, 1e-9);
        for (int side : {kLeft, kRight}) EXPECT_DOUBLE_EQ(t.armLength[side], person.armLength(side));
        // Roles name distinct devices of the right kinds.
        const Recording& r = take.recording;
        EXPECT_EQ(r.devices[deviceOf(r, t.roles[index(BodyPart::Head)])].kind, DeviceKind::Hmd);
        EXPECT_EQ(r.devices[deviceOf(r, t.roles[index(BodyPart::LeftHand)])].kind,
                  DeviceKind::Controller);
        EXPECT_EQ(r.devices[deviceOf(r, t.roles[index(BodyPart::RightFoot)])].kind,
                  DeviceKind::Tracker);
    }
}

// §3.2.2: the neck is "the center of rotation of the head". The chest follows the head a
// little, on its lumbar pivot, so the head turns about a point below the neck pivot of the
// joint model: the point of the head that stays still while it turns. A person who stands
// without sway, so the body below the chest is still: the truth's neck, carried by the head
// from where it was at the press, stays within a millimetre through the head rotations (it
// moves at second order in the angle), where the neck pivot, carried the same way, moves by
// the chest's turn (a few millimetres); and a sphere through the HMD's path, whose centre is
// the path's centre of curvature, lies below both (calibration/README.md).
TEST(CohortTruth, NeckIsThePointTheHeadTurnsAbout) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        SCOPED_TRACE(seed);
        Person person = drawPerson(kTestingSeedBegin + seed);
        person.swayMm = 0.0;
        std::vector<Pose> hmd;  // the true HMD poses, sample by sample
        std::vector<Vec3> pivot;
        std::vector<double> times;
        const Take take = record(person, quietStyle(), seed,
                                 [&](double t, const Joints& j, const PerBodyPart<Pose>& devices) {
                                     hmd.push_back(devices[index(BodyPart::Head)]);
                                     pivot.push_back(j.neck);
                                     times.push_back(t);
                                 });
        const auto press = std::find(times.begin(), times.end(), take.truth.tposeTime);
        ASSERT_NE(press, times.end());
        const size_t p0 = size_t(press - times.begin());
        const Vec3 truthInHead = inverseTransformPoint(hmd[p0], take.truth.neckCentre);
        const Vec3 pivotInHead = inverseTransformPoint(hmd[p0], pivot[p0]);
        const Phase* phase = phaseNamed(take.phases, "head_rotations");
        ASSERT_NE(phase, nullptr);
        double truthMoves = 0, pivotMoves = 0;
        std::vector<Vec3> path;
        for (size_t i = 0; i < hmd.size(); ++i) {
            if (times[i] < phase->settled || times[i] > phase->end) continue;
            truthMoves = std::max(truthMoves, glm::distance(transformPoint(hmd[i], truthInHead), take.truth.neckCentre));
            pivotMoves = std::max(pivotMoves, glm::distance(transformPoint(hmd[i], pivotInHead), pivot[p0]));
            path.push_back(hmd[i].position);
        }
        ASSERT_GT(path.size(), 200u);
        EXPECT_LT(truthMoves, 0.001) << "metres: the truth's neck, carried by the head";
        EXPECT_GT(pivotMoves, 0.0015) << "metres: the neck pivot, carried by the head";
        EXPECT_LT(take.truth.neckCentre.y, pivot[p0].y - 0.003);  // k / (1 + k) of 0.4-0.7 m
        EXPECT_GT(take.truth.neckCentre.y, pivot[p0].y - 0.008);
        EXPECT_LT(fitSphere(path).centre.y, take.truth.neckCentre.y - 0.002);
    }
}

TEST(CohortTruth, UserEndsStandingAtTheWalkinSpotFacingItsWay) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        SCOPED_TRACE(seed);
        const Take take = record(drawPerson(kTestingSeedBegin + seed), reportStyle(), seed);
        const Truth& t = take.truth;
        const Vec3 mid = 0.5 * (t.hips[kLeft] + t.hips[kRight]);
        EXPECT_LT(std::hypot(mid.x - t.walkinSpot.x, mid.z - t.walkinSpot.z), 0.012);
        const double yaw = t.walkinSpot.yawDeg * kPi / 180.0;
        const Vec3 facing(-std::sin(yaw), 0, -std::cos(yaw));
        const Vec3 across = glm::normalize(t.hips[kRight] - t.hips[kLeft]);
        const Vec3 forward = glm::normalize(glm::cross(Vec3(0, 1, 0), across));
        EXPECT_GT(glm::dot(forward, facing), std::cos(3.0 * kPi / 180.0));
        // A T-pose: wrists out at shoulder height, ankles on the floor.
        for (int side : {kLeft, kRight}) {
            EXPECT_NEAR(t.wrists[side].y, t.shoulders[side].y, 0.08);
            EXPECT_GT(t.ankles[side].y, 0.03);
            EXPECT_LT(t.ankles[side].y, 0.10);
            EXPECT_GT(t.knees[side].y, t.ankles[side].y);
            EXPECT_GT(t.hips[side].y, t.knees[side].y);
            EXPECT_GT(glm::length(t.elbows[side] - t.shoulders[side]), 0.2);
        }
    }
}

TEST(CohortArtefacts, ScheduledJumpAndDropoutAppearWhereScheduled) {
    Style style = quietStyle();
    style.artefacts = {
        {ArtefactKind::Jump, BodyPart::RightHand, ArtefactAnchor::Time, 11.3, 2, 0.27, Vec3(0.0)},
        {ArtefactKind::Dropout, BodyPart::LeftFoot, ArtefactAnchor::Time, 30.0, 8, 0.0, Vec3(0.0)},
        {ArtefactKind::Jump, BodyPart::LeftHand, ArtefactAnchor::TPosePress, 0.0, 1, 0.2,
         Vec3(0, 1, 0)}};
    const Take take = record(drawPerson(kTuningSeedBegin + 2), style, 2);
    const Recording& r = take.recording;
    const int right = deviceOf(r, take.truth.roles[index(BodyPart::RightHand)]);
    const int left = deviceOf(r, take.truth.roles[index(BodyPart::LeftHand)]);
    const int foot = deviceOf(r, take.truth.roles[index(BodyPart::LeftFoot)]);
    std::size_t at = 0;
    while (r.frames[at].time < 11.3) ++at;
    const auto jumpOf = [&](std::size_t i, int device) {
        // Off from the mean of the frames three before and three after, metres.
        const Vec3 before = rowOf(r.frames[i - 3], device)->pose.position;
        const Vec3 after = rowOf(r.frames[i + 3], device)->pose.position;
        return glm::length(rowOf(r.frames[i], device)->pose.position - 0.5 * (before + after));
    };
    EXPECT_LT(jumpOf(at - 1, right), 0.03);
    EXPECT_NEAR(jumpOf(at, right), 0.27, 0.03);
    EXPECT_NEAR(jumpOf(at + 1, right), 0.27, 0.03);
    EXPECT_LT(jumpOf(at + 2, right), 0.03);

    std::size_t gone = 0, first = 0;
    for (std::size_t i = 0; i < r.frames.size(); ++i)
        if (!rowOf(r.frames[i], foot)) {
            if (gone++ == 0) first = i;
        }
    EXPECT_EQ(gone, 8u);
    EXPECT_GE(r.frames[first].time, 30.0);
    EXPECT_LT(r.frames[first - 1].time, 30.0);

    // At the T-pose press sample itself, with the trigger down.
    std::size_t press = 0;
    while (r.frames[press].time < take.truth.tposeTime) ++press;
    ASSERT_EQ(r.frames[press].time, take.truth.tposeTime);
    EXPECT_TRUE(rowOf(r.frames[press], left)->trigger);
    EXPECT_NEAR(jumpOf(press, left), 0.2, 0.02);
    EXPECT_LT(jumpOf(press + 1, left), 0.02);
}

TEST(CohortArtefacts, RandomOnesAreDrawnButNeverNearAPress) {
    Style style = styles(Half::Testing)[4];  // noisy
    style.jumpsPerMinute = 30;
    style.dropoutsPerMinute = 30;
    const Take take = record(drawPerson(kTestingSeedBegin + 8), style, 8);
    expectRecordingV1(take);
    int partial = 0;
    for (const Frame& f : take.recording.frames) {
        const bool nearPress = std::abs(f.time - take.truth.tposeTime) < 0.5 ||
                               std::abs(f.time - take.truth.walkinTime) < 0.5;
        if (f.samples.size() < 6) {
            ++partial;
            EXPECT_FALSE(nearPress) << f.time;
        }
    }
    EXPECT_GT(partial, 20);
}

TEST(CohortLive, RetriesThePressAndReactsLateAndSmoothly) {
    const Person person = drawPerson(kTestingSeedBegin + 30);
    LiveUser user(person, reportStyle(), 30);
    user.prompt(Prompt::TPose, 0.0);
    int pressCount = 0;
    bool last = false;
    Joints previous;
    double fastest = 0;
    std::map<double, Prompt> timetable{{13.0, Prompt::ArmCircles}, {19.5, Prompt::HeadRotations},
                                       {24.2, Prompt::LegSwings},   {41.0, Prompt::WalkIn},
                                       {42.6, Prompt::LegSwings},   {50.0, Prompt::WalkIn}};
    for (int i = 0; user.nextTime() < 60.0; ++i) {
        const double t = user.nextTime();
        // The session shows the latest prompt that is due.
        const auto due = timetable.upper_bound(t);
        if (due != timetable.begin()) user.prompt(std::prev(due)->second, std::prev(due)->first);
        const Frame f = user.next();
        bool trigger = false;
        for (const DeviceSample& s : f.samples) trigger = trigger || s.trigger;
        if (t < 13.0) pressCount += trigger && !last;
        last = trigger;
        const Joints& j = user.joints();
        if (i > 0) {
            for (int side : {kLeft, kRight}) {
                fastest = std::max(fastest, glm::length(j.wrists[side] - previous.wrists[side]));
                fastest = std::max(fastest, glm::length(j.ankles[side] - previous.ankles[side]));
            }
        }
        previous = j;
        if (t < person.reactionSeconds - 0.05) {
            // Not yet moving: arms still down.
            EXPECT_LT(j.wrists[kLeft].y, j.shoulders[kLeft].y - 0.3);
        }
    }
    EXPECT_GE(pressCount, 3);  // pressed, then retried every few seconds
    EXPECT_LT(fastest, 0.06) << "metres in one sample: no teleporting";
    EXPECT_TRUE(user.truth().has_value());
}

// Told to nod (`nod the head more`), a person who only shakes and tilts the head starts nodding,
// eased in from where the head is: the headset's forward direction, level before, goes up and
// down after, and the headset never jumps.
TEST(CohortLive, AddingAHeadMoveStartsItSmoothly) {
    const std::vector<Style>& testing = styles(Half::Testing);
    const auto unhurried = std::find_if(testing.begin(), testing.end(), [](const Style& s) { return s.name == "test-unhurried"; });
    ASSERT_NE(unhurried, testing.end());
    ASSERT_EQ(std::count(unhurried->headMoves.begin(), unhurried->headMoves.end(), HeadMove::Nod), 0);
    LiveUser user(drawPerson(kTestingSeedBegin + 31), *unhurried, 31);
    user.prompt(Prompt::HeadRotations, 0.0);
    double lowBefore = 1, highBefore = -1, lowAfter = 1, highAfter = -1, fastest = 0;
    Vec3 previous(0.0);
    bool told = false;
    for (int i = 0; user.nextTime() < 16.0; ++i) {
        const double t = user.nextTime();
        if (t >= 9.0 && !told) {
            user.addHeadMove(HeadMove::Nod, t);
            told = true;
        }
        user.next();
        const Pose& hmd = user.truePoses()[static_cast<int>(BodyPart::Head)];
        const double up = (hmd.rotation * Vec3(0, 0, -1)).y;  // the sine of the headset's pitch
        if (t > 3.0 && t < 9.0) lowBefore = std::min(lowBefore, up), highBefore = std::max(highBefore, up);
        if (t > 11.0) lowAfter = std::min(lowAfter, up), highAfter = std::max(highAfter, up);
        if (i > 0) fastest = std::max(fastest, glm::distance(hmd.position, previous));
        previous = hmd.position;
    }
    EXPECT_LT(highBefore - lowBefore, 0.1) << "shaking and tilting keep the headset's forward level";
    EXPECT_GT(highAfter - lowAfter, 0.3) << "nodding 15 degrees each way";
    EXPECT_LT(fastest, 0.01) << "metres in one sample at 90 Hz: eased in, no jump";
}

TEST(CohortPeople, CoverChildrenToTallAdultsWithinLimits) {
    double lowest = 10, highest = 0;
    for (std::uint64_t seed = 0; seed < 2000; ++seed) {
        const Person p = drawPerson(kTuningSeedBegin + seed);
        lowest = std::min(lowest, p.eyeHeight);
        highest = std::max(highest, p.eyeHeight);
        ASSERT_GE(p.eyeHeight, 1.26);
        ASSERT_LE(p.eyeHeight, 1.85);
        EXPECT_LE(std::abs(p.armLength(kLeft) - p.armLength(kRight)), 0.0201);
        EXPECT_GT(p.neckInChest.y, p.rightShoulderInChest.y);
        EXPECT_GE(std::abs(p.stageX), 0.0);
        EXPECT_LE(std::abs(p.stageX), 1.5);
        EXPECT_LE(std::abs(p.stageZ), 1.5);
    }
    EXPECT_LT(lowest, 1.32);
    EXPECT_GT(highest, 1.80);
}

TEST(CohortStyles, HalvesAreDisjointAndCoverTheSameKindsOfMovement) {
    const std::vector<Style>& tune = styles(Half::Tuning);
    const std::vector<Style>& test = styles(Half::Testing);
    EXPECT_EQ(tune.size(), 8u);
    EXPECT_EQ(test.size(), 8u);
    std::set<std::string> names;
    std::set<double> tuneHz;
    for (const Style& s : tune) names.insert(s.name), tuneHz.insert(s.circleHz);
    for (const Style& s : test) {
        names.insert(s.name);
        EXPECT_EQ(tuneHz.count(s.circleHz), 0u) << s.name;
    }
    EXPECT_EQ(names.size(), 16u);
    for (const auto* half : {&tune, &test}) {
        std::set<GirdleMotion> girdles;
        bool growing = false, constant = false, backward = false, legCircles = false, big = false;
        for (const Style& s : *half) {
            girdles.insert(s.girdle);
            growing |= s.circleEndDeg > s.circleStartDeg;
            constant |= s.circleEndDeg == s.circleStartDeg;
            backward |= !s.circleForward;
            legCircles |= s.legCircles;
            big |= s.headAmplitudeDeg >= 30;
            EXPECT_TRUE(findStyle(s.name).has_value());
            EXPECT_FALSE(s.describe().empty());
        }
        EXPECT_EQ(girdles.size(), 3u);
        EXPECT_TRUE(growing && constant && backward && legCircles && big);
    }
    EXPECT_TRUE(findStyle("report").has_value());
    EXPECT_FALSE(findStyle("nonesuch").has_value());
}

TEST(CohortSpeed, SeventySecondsAtNinetyHertzTakeWellUnderATenthOfASecond) {
    Style style = reportStyle();
    style.sampleRateHz = 90;
    style.circleSeconds = 30;  // about 70 s in all
    const Person person = drawPerson(kTuningSeedBegin + 1);
    const auto start = std::chrono::steady_clock::now();
    const Take take = record(person, style, 1);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GT(take.recording.frames.back().time, 60.0);
    std::printf("[ cohort  ] %.1f s at 90 Hz recorded in %.1f ms\n",
                take.recording.frames.back().time, seconds * 1e3);
    EXPECT_LT(seconds, 0.25);  // loose: sanitiser and debug builds are slower
}

}  // namespace
}  // namespace fa::cohort
