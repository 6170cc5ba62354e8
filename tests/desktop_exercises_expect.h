#pragma once
// What a desktop window run of the simulated user's exercises must show, wherever it began
// (calibrated in the window, or from a saved profile): every prompt met and every ball in on
// the default plan (6 prompts, 5 balls), the questionnaire saved, and its one row scored into
// DIR/questionnaire.csv under the simulated participant.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fa::testing_support {

inline void expectSimulatedUsersExercisesAndRow(const std::string& out, const std::filesystem::path& csvPath) {
    EXPECT_NE(out.find("touch prompts: 6 of 6 met"), std::string::npos) << out;
    EXPECT_NE(out.find("basketball: 5 in, 0 missed"), std::string::npos) << out;
    EXPECT_NE(out.find("questionnaire: saved to " + csvPath.string()), std::string::npos) << out;
    EXPECT_NE(out.find("the exercises are over"), std::string::npos) << out;
    std::ifstream csv(csvPath);
    std::string header, row, more;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_EQ(header.rfind("participant,order,condition,avatar_type,method,avatar,CH1,", 0), 0u) << header;
    EXPECT_EQ(row.rfind("simulated-1,1,SA_fitted,SA,fitted,SA_male,", 0), 0u) << row;
    EXPECT_FALSE(std::getline(csv, more));
}

}  // namespace fa::testing_support
