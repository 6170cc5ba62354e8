// The live calibration core (app/live_calibration.h) on its own, fed by a device source that
// plays a simulated user's calibration recording frame by frame: a device that drops out pauses
// the session named by its role and resumes it, both as events in the recording; the recording
// kept or written as it goes is the same text, and calibrates to the session's profile; a drawn
// surface's walk-in spot is placed and recorded when step 4 begins; the prompts follow the flow.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "live_calibration.h"
#include "recording_io.h"
#include "scratch_dir.h"
#include "simulation.h"
#include "simulation_scripts.h"

namespace fa {
namespace {

using namespace testing_support;

// A recording's frames, one moment each, as a live source would give them; it notes the
// prompts it was shown and how often it was read.
class PlayedRecording final : public LiveDeviceSource {
public:
    explicit PlayedRecording(const Recording& r) : r_(r) {}
    const std::vector<RecordedDevice>& devices() const override { return r_.devices; }
    std::optional<double> nextMoment() override {
        ++reads;
        if (next_ >= r_.frames.size()) throw std::logic_error("read past the recording's end");
        return r_.frames[next_].time;
    }
    std::optional<Frame> devicesAt(SessionPrompt prompt) override {
        if (shown.empty() || shown.back() != prompt) shown.push_back(prompt);
        return r_.frames[next_++];
    }
    int reads = 0;
    std::vector<SessionPrompt> shown;  // each new prompt, in order

private:
    const Recording& r_;
    size_t next_ = 0;
};

Recording headerOf(const Recording& r) {
    Recording h = r;
    h.frames.clear();
    h.events.clear();
    return h;
}

int deviceOf(const Simulation& sim, BodyPart part) {
    for (size_t d = 0; d < sim.recording.devices.size(); ++d)
        if (sim.recording.devices[d].id == sim.calibration.roles[index(part)]) return static_cast<int>(d);
    return -1;
}

struct Run {
    std::vector<std::string> said;
    int steps = 0;
};

LiveCalibrationOptions options(double recordAfterDone, bool sayPrompts = false, bool placeSpot = false) {
    LiveCalibrationOptions o;
    o.recordAfterDoneSeconds = recordAfterDone;
    o.sayPrompts = sayPrompts;
    o.placeWalkinSpot = placeSpot;
    return o;
}

// Runs the core on the source until it says the recording ended.
Run runToEnd(LiveCalibration& core, PlayedRecording& source) {
    Run r;
    while (core.step(source)) ++r.steps;
    return r;
}

std::string fileText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

constexpr std::uint64_t kSeed = 5;
constexpr double kOutageStart = 0.5, kOutageSeconds = 1.0;  // after the T-pose press, in 2a

// The simulated user's calibration with the right controller lost for a second in the arm
// circles (its rows missing, as a runtime reports a device it cannot track).
Simulation droppingRightController() {
    const Simulation plain = simulate(SimScript::Calibration, SimulatedBody{}, kSeed);
    SimulationOptions o;
    o.outages = {{BodyPart::RightHand, plain.calibration.tposeTime + kOutageStart, kOutageSeconds}};
    return simulate(SimScript::Calibration, SimulatedBody{}, kSeed, o);
}

TEST(LiveCalibration, ADroppedDevicePausesNamedByItsRoleResumesAndIsInTheRecording) {
    const Simulation sim = droppingRightController();
    const double lostAt = sim.calibration.tposeTime + kOutageStart;
    std::vector<std::string> said;
    LiveCalibration core(headerOf(sim.recording), options(0),
                         [&](const std::string& line) { said.push_back(line); });
    PlayedRecording source(sim.recording);
    runToEnd(core, source);
    ASSERT_TRUE(core.done()) << core.flow().status();

    const Recording& rec = core.recording();
    ASSERT_EQ(rec.events.size(), 2u);
    const std::string id = sim.calibration.roles[index(BodyPart::RightHand)];
    EXPECT_EQ(rec.events[0].name, "pause");
    EXPECT_EQ(rec.events[0].args, "the right controller (" + id + ") not tracked");
    EXPECT_EQ(rec.events[1].name, "resume");
    // The pause comes once the controller has been missing for kDropoutSeconds (within a frame
    // at 90 Hz and the sampling's jitter), the resume with its first row back.
    const int right = deviceOf(sim, BodyPart::RightHand);
    ASSERT_GE(right, 0);
    double lastBefore = 0, firstBack = -1;
    for (const Frame& f : sim.recording.frames) {
        bool has = false;
        for (const DeviceSample& s : f.samples) has = has || s.device == right;
        if (has && f.time < lostAt + 0.01) lastBefore = f.time;
        if (has && f.time > lostAt + 0.01 && firstBack < 0) firstBack = f.time;
    }
    EXPECT_GT(rec.events[0].time, lastBefore + kDropoutSeconds);
    EXPECT_LT(rec.events[0].time, lastBefore + kDropoutSeconds + 0.03);
    EXPECT_DOUBLE_EQ(rec.events[1].time, firstBack);
    EXPECT_EQ(core.pauses(), 1);
    EXPECT_NEAR(core.pausedSeconds(), firstBack - rec.events[0].time, 1e-12);
    EXPECT_FALSE(core.paused());

    int pauseLines = 0, resumeLines = 0;
    for (const std::string& l : said) {
        if (l.rfind("session paused at", 0) == 0) {
            ++pauseLines;
            EXPECT_NE(l.find("the right controller (" + id + ") is not tracked"), std::string::npos) << l;
        }
        if (l.rfind("session resumed at", 0) == 0) ++resumeLines;
    }
    EXPECT_EQ(pauseLines, 1);
    EXPECT_EQ(resumeLines, 1);

    // `calibrate` on the session's recording leaves the paused frames out as the session did.
    const Profile offline = calibrateRecording(rec, CalibrationOptions{});
    const Profile& live = core.flow().profile();
    EXPECT_EQ(offline.roles, live.roles);
    EXPECT_NEAR(offline.measurements.armLengthRight, live.measurements.armLengthRight, 1e-12);
    EXPECT_NEAR(offline.measurements.neckLength, live.measurements.neckLength, 1e-12);
    EXPECT_LT(glm::distance(offline.joints.rightShoulder, live.joints.rightShoulder), 1e-12);
    // Against the truth: the right shoulder is found despite the gap (the paper's 1-2 cm).
    EXPECT_LT(glm::distance(live.joints.rightShoulder, sim.calibration.tposeJoints.upperArm[1]),
              0.03);
}

// With the recording ending at the done frame, the core reads no further moment, and every
// frame up to that one (with a sample) is in the recording, none after.
TEST(LiveCalibration, TheRecordingEndsWithTheFrameThatCompletedIt) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, kSeed);
    LiveCalibration core(headerOf(sim.recording), options(0), {});
    PlayedRecording source(sim.recording);
    runToEnd(core, source);
    ASSERT_TRUE(core.ended());
    const int reads = source.reads;
    EXPECT_FALSE(core.step(source));
    EXPECT_EQ(source.reads, reads) << "an ended core read the source";
    const Recording& rec = core.recording();
    ASSERT_FALSE(rec.frames.empty());
    EXPECT_DOUBLE_EQ(rec.frames.back().time, core.stepTimes().walkin);
    EXPECT_DOUBLE_EQ(rec.frames.back().time, sim.recording.frames[reads - 1].time);
    EXPECT_LT(static_cast<size_t>(reads), sim.recording.frames.size()) << "the script goes on after the press";
    EXPECT_TRUE(rec.events.empty());
}

// Kept in memory and written as it goes, the recording is the same text; the flow's prompts
// go to the source in the flow's order, each said as a line where asked.
class LiveCalibrationFile : public ScratchDirTest {};

TEST_F(LiveCalibrationFile, WrittenAsItGoesIsTheKeptRecordingAndThePromptsFollowTheFlow) {
    const Simulation sim = droppingRightController();
    LiveCalibration kept(headerOf(sim.recording), options(0), {});
    PlayedRecording a(sim.recording);
    runToEnd(kept, a);
    std::vector<std::string> said;
    LiveCalibrationOptions o = options(0, true);
    o.writeTo = dir / "rec.csv";
    LiveCalibration written(headerOf(sim.recording), o, [&](const std::string& l) { said.push_back(l); });
    PlayedRecording b(sim.recording);
    runToEnd(written, b);
    written.close();
    EXPECT_TRUE(written.recording().frames.empty()) << "written as it goes, nothing kept";
    // Compared whole, not by EXPECT_EQ, whose diff of two long texts takes minutes.
    const std::string file = fileText(dir / "rec.csv"), text = formatRecording(kept.recording());
    EXPECT_TRUE(file == text) << "written " << file.size() << " bytes, kept " << text.size();

    const std::vector<SessionPrompt> expected = {SessionPrompt::TPose,         SessionPrompt::ArmCircles,
                                                 SessionPrompt::HeadRotations, SessionPrompt::LeftLegSwings,
                                                 SessionPrompt::RightLegSwings, SessionPrompt::WalkIn};
    EXPECT_EQ(b.shown, expected);
    // The recording ended with the walk-in press, before a Done prompt could be shown.
    ASSERT_EQ(written.prompts().size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(written.prompts()[i].second, expected[i]) << i;
    std::vector<std::string> promptLines;
    for (const std::string& l : said)
        if (l.rfind("prompt at ", 0) == 0) promptLines.push_back(l);
    ASSERT_EQ(promptLines.size(), expected.size());
    EXPECT_NE(promptLines[0].find(sessionPromptText(SessionPrompt::TPose)), std::string::npos) << promptLines[0];
    // The exercises' times: from the step before's end (the prompt comes with the next frame)
    // to the step's own, the pause left out of 2a.
    ASSERT_EQ(written.exercises().size(), 3u);
    const StepTimes& at = written.stepTimes();
    EXPECT_NEAR(written.exercises()[0].seconds, (at.armCircles - at.tpose) - written.pausedSeconds(), 1e-9);
    EXPECT_NEAR(written.exercises()[1].seconds, at.headRotations - at.armCircles, 1e-9);
    EXPECT_GT(written.pausedSeconds(), kOutageSeconds - 2 * kDropoutSeconds);
}

// A drawn surface: when step 4 begins the spot beside the user is placed, recorded as a
// `walkin_spot` event at that moment, and the walk-in is measured there.
TEST(LiveCalibration, ADrawnSurfacesWalkinSpotIsPlacedBesideTheUserAndRecorded) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, kSeed);
    LiveCalibration core(headerOf(sim.recording), options(0, false, true), {});
    PlayedRecording source(sim.recording);
    // Up to step 4's first moment: the spot is placed from the devices then.
    while (core.flow().step() != CalibrationStep::WalkIn) ASSERT_TRUE(core.step(source));
    ASSERT_TRUE(core.placedSpot());
    const TrackerIdentification& id = *core.flow().identification();
    const WalkinSpot expected = walkinSpotBeside(*core.latest()[id.device[index(BodyPart::Root)]],
                                                 *core.latest()[id.device[index(BodyPart::Head)]]);
    EXPECT_DOUBLE_EQ(core.placedSpot()->x, expected.x);
    EXPECT_DOUBLE_EQ(core.placedSpot()->z, expected.z);
    // Beside the root tracker, kWalkinBesideMetres away on the floor.
    const Vec3 root = core.latest()[id.device[index(BodyPart::Root)]]->position;
    EXPECT_NEAR(std::hypot(expected.x - root.x, expected.z - root.z), kWalkinBesideMetres, 1e-9);
    ASSERT_EQ(core.recording().events.size(), 1u);
    const RecordingEvent& e = core.recording().events[0];
    EXPECT_EQ(e.name, "walkin_spot");
    EXPECT_DOUBLE_EQ(e.time, core.stepTimes().legSwings);
    runToEnd(core, source);
    ASSERT_TRUE(core.done());
    ASSERT_TRUE(core.flow().profile().walkin);
    // The recording, read back, carries the placed spot.
    const Recording back = parseRecording(formatRecording(core.recording()), "kept");
    EXPECT_DOUBLE_EQ(back.walkinSpot.x, expected.x);
    EXPECT_DOUBLE_EQ(back.walkinSpot.yawDeg, expected.yawDeg);
}

}  // namespace
}  // namespace fa
