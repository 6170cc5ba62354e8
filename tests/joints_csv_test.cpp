// JOINTS.csv read back: what simulate --truth writes reads back number for number, and every
// way a file can be wrong is refused naming the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "joints_csv.h"
#include "simulation.h"
#include "test_support.h"

namespace fa {
namespace {

using ::testing::HasSubstr;
using testing_support::inputErrorOf;

TEST(JointsCsv, TheSimulatorsTruthReadsBackExactly) {
    const Simulation sim = simulate(SimScript::Legs, SimulatedBody{}, 2);
    const JointsTable t = parseJointsCsv(formatTruthJoints(sim.truth), "truth");
    ASSERT_EQ(t.times.size(), sim.truth.size());
    const int knee = t.jointIndex("leftLowerLeg"), hips = t.jointIndex("hips");
    ASSERT_GE(knee, 0);
    ASSERT_GE(hips, 0);
    EXPECT_EQ(t.jointIndex("tail"), -1);
    for (size_t k = 0; k < sim.truth.size(); k += 97) {
        EXPECT_EQ(t.times[k], sim.truth[k].time);
        EXPECT_EQ(t.positions[k][knee], sim.truth[k].joints.lowerLeg[0]);  // bit for bit
        EXPECT_EQ(t.positions[k][hips], sim.truth[k].joints.hips);
        EXPECT_EQ(t.sampleAt(sim.truth[k].time), int(k));
    }
    EXPECT_EQ(t.sampleAt(-5.0), -1);
    EXPECT_EQ(t.sampleAt(t.times.back() + 1.0), -1);
}

TEST(JointsCsv, BadFilesNameTheLine) {
    const std::string ok = "time,joint,x,y,z\n0,hips,0,1,0\n0,head,0,1.6,0\n0.1,hips,0,1,0\n0.1,head,0,1.6,0\n";
    EXPECT_NO_THROW(parseJointsCsv(ok, "ok"));
    EXPECT_NO_THROW(parseJointsCsv("time,joint,x,y,z\r\n0,hips,0,1,0\r\n\r\n", "crlf"));
    struct Case {
        const char* text;
        const char* message;
    } cases[] = {
        {"", "f: empty"},
        {"time,joint,x,y\n", "f:1: expected the header"},
        {"time,joint,x,y,z\n", "no samples"},
        {"time,joint,x,y,z\n0,hips,0,1\n", "f:2: expected time,joint,x,y,z"},
        {"time,joint,x,y,z\n0,hips,0,nan,0\n", "f:2: y 'nan' is not a finite number"},
        {"time,joint,x,y,z\nlate,hips,0,1,0\n", "f:2: time 'late'"},
        {"time,joint,x,y,z\n0,,0,1,0\n", "f:2: joint '' is not a name"},
        {"time,joint,x,y,z\n0,hips,0,1,0\n0,hips,0,1,0\n", "f:3: joint 'hips' twice"},
        {"time,joint,x,y,z\n0,hips,0,1,0\n0,head,0,1,0\n0.1,hips,0,1,0\n0.2,hips,0,1,0\n", "f:5: sample at time 0.1 has no row for 'head'"},
        {"time,joint,x,y,z\n0,hips,0,1,0\n0.1,tail,0,1,0\n", "f:3: joint 'tail' is not in the first sample"},
        {"time,joint,x,y,z\n1,hips,0,1,0\n0.5,hips,0,1,0\n", "f:3: time 0.5 is before"},
        {"time,joint,x,y,z\n0,hips,0,1,0\n0,head,0,1,0\n0.1,hips,0,1,0\n", "sample at time 0.1 has no row for 'head'"},
    };
    for (const Case& c : cases) EXPECT_THAT(inputErrorOf([&] { parseJointsCsv(c.text, "f"); }), HasSubstr(c.message)) << c.text;
}

}  // namespace
}  // namespace fa
