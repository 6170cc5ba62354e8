// `fitted-avatars evaluate` as a researcher runs it: simulated recordings in, Table 1 on
// stdout, evaluation.json as cli.md specifies and the figures out; bad input refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include "atomic_file.h"
#include "command_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

class Evaluate : public ScratchDirTest {
protected:
    CommandResult run(const std::string& args) { return runFittedAvatars(args, dir, std::to_string(counter_++)); }
    void simulateUser(int seed) {
        for (const char* script : {"calibration", "arms", "legs"})
            ASSERT_EQ(run(std::string("simulate ") + script + " --seed " + std::to_string(seed) + " --out " +
                          path(std::string(script) + ".csv") + " --truth " + path(std::string(script) + ".truth.csv"))
                          .status,
                      0);
    }
    std::string inputs() const {
        return "--calibration " + path("calibration.csv") + " --arms " + path("arms.csv") + " --legs " + path("legs.csv");
    }

private:
    int counter_ = 0;
};

TEST_F(Evaluate, WritesTableOneTheJsonOfCliMdAndTheFigures) {
    simulateUser(6);
    const CommandResult r = run("evaluate " + inputs() + " --truth-arms " + path("arms.truth.csv") + " --truth-legs " +
                                path("legs.truth.csv") + " --out " + path("ev"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Table 1 (left side)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Hand_Dist"), std::string::npos);
    EXPECT_NE(r.out.find("Error against the true joints"), std::string::npos);

    const auto json = nlohmann::json::parse(readWholeFile(path("ev/evaluation.json")));
    ASSERT_EQ(json["conditions"].size(), 20u);
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& c : json["conditions"]) {
        seen.insert({c["avatar"].get<std::string>(), c["method"].get<std::string>()});
        for (const char* field : {"hand_dist_left", "hand_dist_right", "leg_dist_left", "leg_dist_right",
                                  "knee_angle_left", "knee_angle_right"}) {
            ASSERT_TRUE(c.contains(field)) << field;
            EXPECT_TRUE(c[field]["mean"].is_number()) << field;
            EXPECT_GE(c[field]["sd"].get<double>(), 0.0) << field;
        }
        // Metres and degrees, as cli.md says: a knee angle between folded and straight, a hand
        // within a few centimetres of its controller.
        EXPECT_GT(c["knee_angle_left"]["mean"].get<double>(), 60.0);
        EXPECT_LT(c["knee_angle_left"]["mean"].get<double>(), 180.0);
        EXPECT_LT(c["hand_dist_left"]["mean"].get<double>(), 0.2);
        if (c["method"] == "fitted") {
            EXPECT_LT(c["hand_dist_left"]["mean"].get<double>(), 0.005) << c["avatar"];
        }
        EXPECT_LT(c["truth_error"]["arms"]["leftUpperArm"]["mean"].get<double>(), 0.15);
    }
    EXPECT_EQ(seen.size(), 20u);
    for (const char* figure : {"hand_dist.svg", "leg_dist.svg", "knee_angle.svg"}) {
        const std::string svg = readWholeFile(path(std::string("ev/") + figure));
        EXPECT_EQ(svg.rfind("<svg", 0), 0u) << figure;
        EXPECT_NE(svg.find("</svg>"), std::string::npos) << figure;
    }
    EXPECT_NE(readWholeFile(path("ev/knee_angle.svg")).find("user (truth)"), std::string::npos);
}

TEST_F(Evaluate, BadInputIsExitTwoAndWritesNothing) {
    simulateUser(8);
    const CommandResult help = run("evaluate --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("usage:"), std::string::npos);
    EXPECT_EQ(run("evaluate " + inputs()).status, 2);  // no --out
    EXPECT_EQ(run("evaluate " + inputs() + " --truth-arms " + path("arms.truth.csv") + " --out " + path("a")).status, 2);
    EXPECT_EQ(run("evaluate --arms " + path("arms.csv") + " --legs " + path("legs.csv") + " --out " + path("b")).status, 2);
    // Truth that is not JOINTS.csv: the recording itself.
    const CommandResult notTruth = run("evaluate " + inputs() + " --truth-arms " + path("arms.csv") + " --truth-legs " +
                                       path("legs.truth.csv") + " --out " + path("c"));
    EXPECT_EQ(notTruth.status, 2);
    EXPECT_NE(notTruth.err.find("arms.csv:1"), std::string::npos) << notTruth.err;
    // Exercises of another person's devices.
    ASSERT_EQ(run("simulate arms --seed 9 --out " + path("other.csv")).status, 0);
    const CommandResult other = run("evaluate --calibration " + path("calibration.csv") + " --arms " + path("other.csv") +
                                    " --legs " + path("legs.csv") + " --out " + path("d"));
    EXPECT_EQ(other.status, 2);
    EXPECT_NE(other.err.find("roles."), std::string::npos) << other.err;
    for (const char* out : {"a", "b", "c", "d"}) EXPECT_FALSE(fs::exists(path(out))) << out;
}

}  // namespace
}  // namespace fa
