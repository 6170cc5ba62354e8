#pragma once
// A fresh folder for each test, removed afterwards: one way for every test that writes files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace fa::testing_support {

class ScratchDirTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = std::filesystem::temp_directory_path() /
              ("fa_test_" + std::to_string(getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    std::filesystem::path dir;
};

}  // namespace fa::testing_support
