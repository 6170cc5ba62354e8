#pragma once
// Running the real fitted-avatars executable from a test, and a scratch folder per test: one
// way for every command-line test (scratch_dir.h). FA_EXECUTABLE is set by tests/CMakeLists.txt.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scratch_dir.h"

namespace fa::testing_support {

struct CommandResult {
    int status = -1;  // exit status, -1 when the program did not exit normally
    std::string out, err;
};

// Runs `fitted-avatars ARGS`, capturing stdout and stderr in files under captureDir named by tag.
// envPrefix goes before the executable on the shell's line: "NAME=value " or "env -u NAME ".
inline CommandResult runFittedAvatars(const std::string& args, const std::filesystem::path& captureDir,
                                      const std::string& tag = "command", const std::string& envPrefix = "") {
    const std::filesystem::path out = captureDir / (tag + ".stdout"), err = captureDir / (tag + ".stderr");
    const std::string command =
        envPrefix + std::string(FA_EXECUTABLE) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    auto slurp = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

}  // namespace fa::testing_support
